/**
 * @class   vtkScanAccuracy
 * @brief   How far decoded scan frames are from the simulator's truth: RMS, gross errors, coverage.
 *
 * Compares a scan sequence (`sequences/<id>/scans.pvd` as `articulate decode`
 * wrote it, or any scans with `Coordinates` and `Valid`) with the truth of a
 * simulated corpus (`truth/<id>/scans.pvd`: `TrueCoordinates`, `TrueRegion`,
 * `Shadow`), frame by frame. Counted are the pixels the projector lit on the
 * skin, lips, rigid parts and eyes (not the teeth, tongue or mouth cavity,
 * which the preprocessing removes, nor shadow): Coverage is the share of them
 * decoded; a decoded pixel more than GrossError mm (default 5) from its true
 * point is a gross error (GrossShare); RMS is over the others (the
 * measurement noise), RMSAll over all decoded (BENCHMARKS.md's figures).
 * With Corpus set instead of the two files, every sequence of the corpus
 * (`sequences/<id>/scans.pvd` against `truth/<id>/scans.pvd`, or the scans
 * themselves for a corpus simulated as scans) is counted together.
 */
#ifndef vtkScanAccuracy_h
#define vtkScanAccuracy_h

#include "ArticulateSimulationModule.h" // For export macro
#include "vtkObject.h"

#include <string> // For std::string

class vtkImageData;

namespace articulate
{
/// The tallies of vtkScanAccuracy, frame by frame (also for benchmarks that decode on the fly).
struct ARTICULATESIMULATION_EXPORT ScanErrors
{
  double Squares = 0.0; ///< of the decoded points within the gross error
  double AllSquares = 0.0;
  long long Good = 0, Gross = 0, Lit = 0;
  /// Adds a decoded frame (Coordinates, Valid) against its truth (TrueCoordinates, TrueRegion, Shadow);
  /// std::runtime_error naming what is missing.
  void Add(vtkImageData* decoded, vtkImageData* truth, double grossError);
  double RMS() const;
  double RMSAll() const;
  double GrossShare() const;
  double Coverage() const;
};
} // namespace articulate

class ARTICULATESIMULATION_EXPORT vtkScanAccuracy : public vtkObject
{
public:
  static vtkScanAccuracy* New();
  vtkTypeMacro(vtkScanAccuracy, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The decoded sequence and its truth (.pvd files).
  vtkSetStdStringFromCharMacro(ScanFileName);
  vtkGetCharFromStdStringMacro(ScanFileName);
  vtkSetStdStringFromCharMacro(TruthFileName);
  vtkGetCharFromStdStringMacro(TruthFileName);
  /// A simulated corpus: all its sequences (default empty: the two files).
  vtkSetStdStringFromCharMacro(Corpus);
  vtkGetCharFromStdStringMacro(Corpus);
  ///@}

  ///@{
  /// The distance (mm) above which a decoded point is a gross error (default 5).
  vtkSetClampMacro(GrossError, double, 0.0, 1e6);
  vtkGetMacro(GrossError, double);
  ///@}

  /// Compares every frame; false with ErrorMessage.
  bool Run();
  vtkGetCharFromStdStringMacro(ErrorMessage);

  ///@{
  /// After Run (mm and shares in [0, 1]).
  vtkGetMacro(RMS, double);
  vtkGetMacro(RMSAll, double);
  vtkGetMacro(GrossShare, double);
  vtkGetMacro(Coverage, double);
  vtkGetMacro(NumberOfFrames, int);
  ///@}

protected:
  vtkScanAccuracy() = default;
  ~vtkScanAccuracy() override = default;

  std::string ScanFileName;
  std::string TruthFileName;
  std::string Corpus;
  double GrossError = 5.0;
  std::string ErrorMessage;
  double RMS = 0.0;
  double RMSAll = 0.0;
  double GrossShare = 0.0;
  double Coverage = 0.0;
  int NumberOfFrames = 0;

private:
  vtkScanAccuracy(const vtkScanAccuracy&) = delete;
  void operator=(const vtkScanAccuracy&) = delete;
};

#endif
