/**
 * @class   vtkSessionSimulator
 * @brief   A recording session of the virtual actor, in the corpus format, with truth.
 *
 * Thesis section 7.1: for each sentence the scanner starts with a beep, the
 * face stays still for a second, the sentence is read, and the scanner stops
 * with a second beep after a whole number of 40 Hz frames. The audio is
 * "recorded on a separate system": it starts LeadTime earlier (random per
 * sequence, 0.2-0.8 s), which nothing but the beeps tells the pipeline.
 * Speech and its phoneme timing come from espeak-ng; articulation from the
 * phonemes by coarticulation (CoarticulationModel.h) with per-utterance
 * speaking rate, strength and jitter; the head moves a little within a
 * sequence and sits differently in each (thesis 8.3). Everything is seeded.
 *
 * Writes, in OutputDirectory (DESIGN.md section 4): `corpus.json`,
 * `calibration.json`, and per sequence `sequences/<id>/` with `audio.wav`,
 * `transcript.txt` and `scans.pvd` + `scans/frame_NNNNN.vti` (scan frames:
 * Texture, Valid, Coordinates, and the truth arrays TrueCoordinates,
 * TrueCorrespondence, TrueRegion, Shadow); and `truth/<id>/` with
 * `phonemes.tsv` (audio time), `words.tsv`, `articulation.tsv` (per frame),
 * `pose.tsv` (per frame: head to camera, 12 numbers), `markers.tsv` (per frame
 * and marker: its centre in camera coordinates), `eyelids.tsv` (per frame: lid
 * closure; blinks come about 15 times a minute) and `session.json` (audio lead,
 * beep times, style). A sequence is written to a temporary folder and
 * renamed when complete.
 *
 * Level SCANS (default) writes decoded-equivalent scan frames. Level PATTERNS
 * writes instead what the camera saw: `sequences/<id>/patterns/` with the
 * camera images (PNG, 8 bits) of the thesis schedule at 200 Hz (the 7 still
 * patterns, then cycles of 4 sinusoids and a texture frame, from
 * vtkStructuredLightPatternSource; projector 1024 x 768, fringes of 128
 * columns) and their description `patterns.json`; the face keeps moving
 * between the images; `articulate decode` turns them into `scans.pvd`. The
 * truth frames then go to `truth/<id>/scans.pvd` (Texture and the truth
 * arrays at the middle of each frame's fringe images, the time its geometry
 * shows).
 */
#ifndef vtkSessionSimulator_h
#define vtkSessionSimulator_h

#include "ArticulateSimulationModule.h" // For export macro
#include "vtkObject.h"

#include <string> // For std::string
#include <vector> // For std::vector

class ARTICULATESIMULATION_EXPORT vtkSessionSimulator : public vtkObject
{
public:
  static vtkSessionSimulator* New();
  vtkTypeMacro(vtkSessionSimulator, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The corpus folder to write.
  vtkSetStdStringFromCharMacro(OutputDirectory);
  vtkGetCharFromStdStringMacro(OutputDirectory);
  ///@}

  /// The sentences to record; each becomes a sequence.
  void AddSentence(const std::string& id, const std::string& text);
  /**
   * An expression sequence (thesis 8.5): a neutral second, a second to reach
   * the expression ("happiness", "sadness", "fear", "disgust"), a second held;
   * silent but for the beeps; kind "expression" in corpus.json, its weight per
   * frame in truth/<id>/expression.tsv.
   */
  void AddExpression(const std::string& id, const std::string& expression);
  void RemoveAllSentences();
  int GetNumberOfSentences() const { return static_cast<int>(this->Ids.size()); }

  ///@{
  /// Camera image size (default 640 x 480; even, at least 32 x 24).
  vtkSetVector2Macro(ImageSize, int);
  vtkGetVector2Macro(ImageSize, int);
  ///@}

  ///@{
  /// A user's face mesh and its landmark map instead of the built-in head
  /// (see vtkParametricHeadSource; both empty by default).
  vtkSetStdStringFromCharMacro(FaceFileName);
  vtkGetCharFromStdStringMacro(FaceFileName);
  vtkSetStdStringFromCharMacro(LandmarksFileName);
  vtkGetCharFromStdStringMacro(LandmarksFileName);
  ///@}

  ///@{
  /// Who the actor is (see vtkParametricHeadSource::SetFaceShape: empty,
  /// the default, for the built-in actor; a seed; or a JSON file). The
  /// parameters are written to `truth/face-shape.json`.
  vtkSetStdStringFromCharMacro(FaceShape);
  vtkGetCharFromStdStringMacro(FaceShape);
  ///@}
  ///@{
  /// Seed of everything random (default 1).
  vtkSetMacro(Seed, unsigned int);
  vtkGetMacro(Seed, unsigned int);
  ///@}

  ///@{
  /// Depth noise in mm (default 0.1).
  vtkSetClampMacro(DepthNoise, double, 0.0, 100.0);
  vtkGetMacro(DepthNoise, double);
  ///@}

  ///@{
  /// Camera noise in grey levels of the pattern level's images (default 1.5).
  vtkSetClampMacro(CameraNoise, double, 0.0, 100.0);
  vtkGetMacro(CameraNoise, double);
  ///@}

  enum Levels
  {
    SCANS = 0,
    PATTERNS = 1
  };
  ///@{
  /// What is written per sequence: SCANS (default) or PATTERNS (see above).
  vtkSetClampMacro(Level, int, SCANS, PATTERNS);
  vtkGetMacro(Level, int);
  void SetLevelToScans() { this->SetLevel(SCANS); }
  void SetLevelToPatterns() { this->SetLevel(PATTERNS); }
  ///@}

  /// Writes the session; false with ErrorMessage. Progress events per frame.
  bool Write();

  vtkGetCharFromStdStringMacro(ErrorMessage);

protected:
  vtkSessionSimulator() = default;
  ~vtkSessionSimulator() override = default;

  std::string OutputDirectory;
  std::vector<std::string> Ids, Texts, Expressions;
  int ImageSize[2] = { 640, 480 };
  unsigned int Seed = 1;
  std::string FaceFileName;
  std::string LandmarksFileName;
  std::string FaceShape;
  double DepthNoise = 0.1;
  int Level = SCANS;
  double CameraNoise = 1.5;
  std::string ErrorMessage;

private:
  vtkSessionSimulator(const vtkSessionSimulator&) = delete;
  void operator=(const vtkSessionSimulator&) = delete;
};

#endif
