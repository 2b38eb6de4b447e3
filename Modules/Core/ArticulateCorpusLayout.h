/**
 * @file ArticulateCorpusLayout.h
 * @brief Where each stage's files lie in a corpus folder (DESIGN.md section 4), in one place.
 *
 * ```
 * corpus.json, calibration.json
 * sequences/<id>/      scans.pvd, audio.wav, transcript.txt, labels.tsv, triphones.tsv, sync.json
 * preprocessed/<id>/   scans.pvd
 * registered/          registration.json, common_mask.vti, <id>/frames.pvd
 * model/               model.vtp, model.json, coefficients.tsv
 * analysis/            analysis.json, embedding.tsv, reduction.tsv, branches.tsv,
 *                      visemes.tsv, comparison.tsv, substitution.dot, substitution.json
 * synthesis/           (any folder `articulate synthesize` writes) trajectory.tsv,
 *                      triphones.tsv, phonemes.tsv, report.json, audio.wav, frames.pvd
 * ```
 * Not wrapped: a plain C++ helper of Core.
 */
#ifndef ArticulateCorpusLayout_h
#define ArticulateCorpusLayout_h

#include <string> // For std::string

namespace articulate
{
namespace layout
{
inline std::string Manifest(const std::string& corpus)
{
  return corpus + "/corpus.json";
}
/// The scanner's geometry (vtkScannerCalibration).
inline std::string Calibration(const std::string& corpus)
{
  return corpus + "/calibration.json";
}
inline std::string SequenceFolder(const std::string& corpus, const std::string& id)
{
  return corpus + "/sequences/" + id;
}
/// A sequence's camera images and their description (format articulate-patterns).
inline std::string SequencePatterns(const std::string& corpus, const std::string& id)
{
  return SequenceFolder(corpus, id) + "/patterns/patterns.json";
}
inline std::string Labels(const std::string& corpus, const std::string& id)
{
  return SequenceFolder(corpus, id) + "/labels.tsv";
}
/// What label made a sequence's labels, triphones and sync from (ArticulateProvenance.h).
inline const char* LabelsProvenanceName()
{
  return "labels.provenance.json";
}
inline std::string Triphones(const std::string& corpus, const std::string& id)
{
  return SequenceFolder(corpus, id) + "/triphones.tsv";
}
inline std::string SequenceScans(const std::string& corpus, const std::string& id)
{
  return SequenceFolder(corpus, id) + "/scans.pvd";
}
/// A simulated corpus's truth of a sequence's scans (TrueCoordinates, TrueRegion, Shadow).
inline std::string TruthScans(const std::string& corpus, const std::string& id)
{
  return corpus + "/truth/" + id + "/scans.pvd";
}
inline std::string SequenceAudio(const std::string& corpus, const std::string& id)
{
  return SequenceFolder(corpus, id) + "/audio.wav";
}
inline std::string SequencePhonemes(const std::string& corpus, const std::string& id)
{
  return SequenceFolder(corpus, id) + "/phonemes.tsv";
}
inline std::string SequenceSync(const std::string& corpus, const std::string& id)
{
  return SequenceFolder(corpus, id) + "/sync.json";
}
inline std::string PreprocessedFolder(const std::string& corpus, const std::string& id)
{
  return corpus + "/preprocessed/" + id;
}
inline std::string PreprocessedScans(const std::string& corpus, const std::string& id)
{
  return PreprocessedFolder(corpus, id) + "/scans.pvd";
}
inline std::string RegisteredFolder(const std::string& corpus)
{
  return corpus + "/registered";
}
inline std::string RegistrationSummary(const std::string& corpus)
{
  return RegisteredFolder(corpus) + "/registration.json";
}
inline std::string RegisteredSequenceFolder(const std::string& corpus, const std::string& id)
{
  return RegisteredFolder(corpus) + "/" + id;
}
inline std::string RegisteredFrames(const std::string& corpus, const std::string& id)
{
  return RegisteredSequenceFolder(corpus, id) + "/frames.pvd";
}
/// The map cells of the reference grid every frame of every sequence has (thesis 8.2).
inline std::string CommonMask(const std::string& corpus)
{
  return RegisteredFolder(corpus) + "/common_mask.vti";
}
/// The acoustic model adapted to the corpus's speaker (vtkSpeakerAdaptation).
inline std::string AcousticModelFolder(const std::string& corpus)
{
  return corpus + "/acoustic-model";
}
inline std::string ModelFolder(const std::string& corpus)
{
  return corpus + "/model";
}
/// The model's mean mesh and components; its JSON side file is ModelSideFile().
inline std::string ModelMesh(const std::string& folder)
{
  return folder + "/model.vtp";
}
inline std::string ModelSideFile(const std::string& meshFile)
{
  const std::size_t dot = meshFile.rfind('.');
  return (dot == std::string::npos ? meshFile : meshFile.substr(0, dot)) + ".json";
}
inline std::string Coefficients(const std::string& folder)
{
  return folder + "/coefficients.tsv";
}
/// The triphone database stored beside the model (`articulate triphones`, vtkTriphoneDatabase).
inline std::string TriphoneDatabase(const std::string& folder)
{
  return folder + "/triphone-database.tsv";
}
inline std::string AnalysisFolder(const std::string& corpus)
{
  return corpus + "/analysis";
}
/// Files of an analysis folder (vtkCorpusAnalysis).
inline std::string AnalysisSummary(const std::string& folder)
{
  return folder + "/analysis.json";
}
inline std::string Embedding(const std::string& folder)
{
  return folder + "/embedding.tsv";
}
inline std::string ReductionCurve(const std::string& folder)
{
  return folder + "/reduction.tsv";
}
inline std::string Branches(const std::string& folder)
{
  return folder + "/branches.tsv";
}
inline std::string VisemeTable(const std::string& folder)
{
  return folder + "/visemes.tsv";
}
inline std::string GroupingComparison(const std::string& folder)
{
  return folder + "/comparison.tsv";
}
inline std::string SubstitutionGraph(const std::string& folder, const std::string& extension)
{
  return folder + "/substitution." + extension;
}
/// A synthesized animation's folder (vtkUtteranceSynthesis), read by Export.
inline std::string AnimationTrajectory(const std::string& folder)
{
  return folder + "/trajectory.tsv";
}
inline std::string AnimationTriphones(const std::string& folder)
{
  return folder + "/triphones.tsv";
}
inline std::string AnimationPhonemes(const std::string& folder)
{
  return folder + "/phonemes.tsv";
}
inline std::string AnimationAudio(const std::string& folder)
{
  return folder + "/audio.wav";
}
inline std::string AnimationReport(const std::string& folder)
{
  return folder + "/report.json";
}
/// The expression keyframes of an animation (Time, Expression, Weight), where it has any.
inline std::string AnimationExpressions(const std::string& folder)
{
  return folder + "/expressions.tsv";
}
/// The eyes of an animation (Kind blink or gaze, Time, X, Y: ArticulateEyeSchedule.h), where they move.
inline std::string AnimationEyes(const std::string& folder)
{
  return folder + "/eyes.tsv";
}
} // namespace layout
} // namespace articulate

#endif
