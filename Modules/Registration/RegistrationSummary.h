/**
 * @file RegistrationSummary.h
 * @brief `registered/registration.json`, what `articulate register` says of a corpus's registration.
 *
 * `reference` {sequence, frame}, `map` [cells phi, cells h], `mode`,
 * `common_mask_vertices`, and per sequence `id`, `frames`,
 * `mean_valid_fraction`, `mean_alignment_residual_mm`, `flagged`
 * [{frame, reason}]: the frames whose registration is not to be trusted
 * (too few valid cells, closed eyes of thesis Fig. 8.5), and what the
 * closed-eye decision measured: `eye_coverage` (per frame, the reference's
 * eye vertices' mean covered share, EyeCoverage; null where no eye
 * was seen) against `closed_eye_threshold`. Written by
 * vtkCorpusRegistration. Not wrapped: a plain C++ helper of Registration.
 */
#ifndef RegistrationSummary_h
#define RegistrationSummary_h

#include "ArticulateRegistrationModule.h" // For export macro

#include <map>    // For std::map
#include <string> // For std::string
#include <vector> // For std::vector

namespace articulate
{
struct ARTICULATEREGISTRATION_EXPORT RegisteredSequenceSummary
{
  std::string Id;
  int Frames = 0;
  double MeanValidFraction = 0.0;
  double MeanAlignmentResidual = 0.0; ///< mm
  std::map<int, std::string> Flagged; ///< frame -> reason
  /// frame -> the share of the reference's eye vertices covered (EyeCoverage
  /// of RegistrationQuality.h; -1: no eye seen), flagged above ClosedEyeShare.
  std::map<int, double> EyeCoverage;
  double ClosedEyeShare = 0.0;
};

struct ARTICULATEREGISTRATION_EXPORT RegistrationSummary
{
  std::string ReferenceSequence;
  int ReferenceFrame = 0;
  int MapSize[2] = { 0, 0 };
  std::string Mode;
  long CommonMaskVertices = 0;
  std::vector<RegisteredSequenceSummary> Sequences;

  /// The sequence of that id, nullptr when the registration has none.
  const RegisteredSequenceSummary* Find(const std::string& id) const;
};

/// Reads registration.json; std::runtime_error "FILE: reason" (the key that
/// is missing or of the wrong type) when it cannot.
ARTICULATEREGISTRATION_EXPORT RegistrationSummary ReadRegistrationSummary(const std::string& fileName);
/// Writes registration.json atomically (Core's JSON: reasons are escaped); std::runtime_error when it cannot.
ARTICULATEREGISTRATION_EXPORT void WriteRegistrationSummary(const RegistrationSummary& summary, const std::string& fileName);
} // namespace articulate

#endif
