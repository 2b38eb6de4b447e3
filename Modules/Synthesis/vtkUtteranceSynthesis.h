/**
 * @class   vtkUtteranceSynthesis
 * @brief   A new utterance's face from a corpus (thesis chapter 11): what `articulate synthesize` runs.
 *
 * For C++ and Python users alike. The targets are a phoneme segment file
 * (PhonemeFile: any format Core reads) or a text spoken by espeak-ng (Text,
 * vtkSpeechSynthesizer: its audio is kept). The corpus gives the model folder
 * (default `CORPUS/model`: `model.vtp`, `coefficients.tsv`) and, for the
 * triphone method, the analysis folder (default `CORPUS/analysis`:
 * `visemes.tsv`). Where the model folder holds a stored triphone database
 * (`triphone-database.tsv`, `articulate triphones`), its triphones are the
 * candidates, checked against the coefficient table; otherwise they are
 * built from the table. vtkTriphoneSynthesizer makes the trajectory;
 * vtkModelReconstruction and vtkMeshSequenceWriter the faces. The output
 * folder is written under a temporary name and replaced only when complete
 * (ArticulateAtomicFile.h); it may not be or hold an input, and a folder
 * the toolkit did not write is refused unless Force is on:
 * `trajectory.tsv` (`Time`, `a1`...), `triphones.tsv` (the chosen triphone
 * per target, its costs), `phonemes.tsv` (the targets), `report.json`
 * (vtkTriphoneSynthesizer::WriteReport), `frames.pvd` + `frames/`, and
 * `audio.wav` for a text or a recording, `expressions.tsv` where expression
 * keyframes are given, `eyes.tsv` (ArticulateEyeSchedule.h) where the eyes
 * move.
 *
 * The eyes (thesis 12.2's eye candies): where the model holds the eyelid
 * motion of its corpus's recorded blinks (vtkEyelidMotion), the faces blink
 * and look where AddBlink and AddGazeKeyframe say, or, with none given and
 * EyeMotion on (the default), on a schedule of their own: blinks about
 * BlinksPerMinute (15) a minute and saccades within GazeRange (10) degrees,
 * drawn from Seed. Blinks or gaze asked of a model without eyelid motion are
 * refused; without any asked, its eyes stay still.
 *
 * FramesPerSecond below 100 that divides 100 (25, 50, 20) is the 100 Hz
 * synthesis with that many sub-frames combined into each frame (thesis 8.6's
 * motion blur); other rates are synthesized directly.
 */
#ifndef vtkUtteranceSynthesis_h
#define vtkUtteranceSynthesis_h

#include "ArticulateEyeSchedule.h"      // For articulate::EyeKeyframes
#include "ArticulateSynthesisModule.h" // For export macro
#include "vtkObject.h"
#include "vtkSmartPointer.h" // For vtkSmartPointer

#include <string> // For std::string
#include <vector> // For std::vector

class vtkTable;
class vtkMorphableModelReader;
class vtkSpeechSynthesizer;
class vtkTriphoneSynthesizer;

class ARTICULATESYNTHESIS_EXPORT vtkUtteranceSynthesis : public vtkObject
{
public:
  static vtkUtteranceSynthesis* New();
  vtkTypeMacro(vtkUtteranceSynthesis, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The corpus, and its model and analysis folders (default empty: CORPUS/model, CORPUS/analysis).
  vtkSetStdStringFromCharMacro(Corpus);
  vtkGetCharFromStdStringMacro(Corpus);
  vtkSetStdStringFromCharMacro(ModelDirectory);
  vtkGetCharFromStdStringMacro(ModelDirectory);
  vtkSetStdStringFromCharMacro(AnalysisDirectory);
  vtkGetCharFromStdStringMacro(AnalysisDirectory);
  vtkSetStdStringFromCharMacro(OutputDirectory);
  vtkGetCharFromStdStringMacro(OutputDirectory);
  ///@}

  ///@{
  /// A new recording to animate (WAV, FLAC, OGG): aligned to Text, its
  /// transcript, by vtkForcedAligner (thesis 8.4.2), or without a Text its
  /// phones recognized; the recording is the output's `audio.wav`. With an
  /// AudioFile no PhonemeFile is given.
  vtkSetStdStringFromCharMacro(AudioFile);
  vtkGetCharFromStdStringMacro(AudioFile);
  ///@}

  ///@{
  /**
   * Expressions over the speech (thesis 12.2, 8.5): keyframes of the
   * model's expression vectors (`Expression_<name>`, vtkExpressionVectors),
   * linear between keyframes, 1 the recorded expression's peak. They are
   * written to `expressions.tsv` (Time, Expression, Weight) and added to
   * the faces; vtkAnimationSource adds them again where Export plays the
   * animation. A name the model has no vector of is refused.
   */
  void AddExpressionKeyframe(const char* expression, double time, double weight);
  void RemoveAllExpressionKeyframes();
  ///@}

  ///@{
  /// The eyes: blinks starting at these times (s), gaze keyframes (degrees,
  /// x along the eyes' horizontal axis, y up; linear between keyframes).
  void AddBlink(double start);
  void AddGazeKeyframe(double time, double x, double y);
  void RemoveAllEyeKeyframes();
  ///@}

  ///@{
  /// Without blinks or gaze given, a schedule of the eyes' own (default on):
  /// blinks a minute (15), saccades within this many degrees of straight
  /// ahead (10), and the seed they are drawn from (1).
  vtkSetMacro(EyeMotion, bool);
  vtkGetMacro(EyeMotion, bool);
  vtkBooleanMacro(EyeMotion, bool);
  vtkSetClampMacro(BlinksPerMinute, double, 0.0, 120.0);
  vtkGetMacro(BlinksPerMinute, double);
  vtkSetClampMacro(GazeRange, double, 0.0, 45.0);
  vtkGetMacro(GazeRange, double);
  vtkSetMacro(Seed, int);
  vtkGetMacro(Seed, int);
  ///@}

  ///@{
  /// The targets: a segment file, or a text to speak (one of the two).
  vtkSetStdStringFromCharMacro(PhonemeFile);
  vtkGetCharFromStdStringMacro(PhonemeFile);
  vtkSetStdStringFromCharMacro(Text);
  vtkGetCharFromStdStringMacro(Text);
  ///@}

  ///@{
  /// The espeak-ng voice and speed a Text is spoken with (default "en-us", 175 words a minute).
  vtkSetStdStringFromCharMacro(Voice);
  vtkGetCharFromStdStringMacro(Voice);
  vtkSetClampMacro(WordsPerMinute, int, 80, 450);
  vtkGetMacro(WordsPerMinute, int);
  ///@}

  ///@{
  /// vtkTriphoneSynthesizer::TRIPHONE (default), AVERAGE or PCA.
  vtkSetClampMacro(Method, int, 0, 2);
  vtkGetMacro(Method, int);
  /// vtkTriphoneSynthesizer::TANGENT (default), DISTANCE, CONTINUITY or SIGNED_CONTINUITY.
  vtkSetClampMacro(ConcatenationCost, int, 0, 3);
  vtkGetMacro(ConcatenationCost, int);
  ///@}

  ///@{
  /// Frames per second (default 100), low-pass cut-off (default 12 Hz), long
  /// pause (default 0.3 s), candidates per triphone (default 50).
  vtkSetClampMacro(FramesPerSecond, double, 1.0, 10000.0);
  vtkGetMacro(FramesPerSecond, double);
  vtkSetClampMacro(CutOff, double, 0.0, 1000.0);
  vtkGetMacro(CutOff, double);
  vtkSetClampMacro(LongPause, double, 0.0, 1e6);
  vtkGetMacro(LongPause, double);
  vtkSetClampMacro(MaximumCandidates, int, 1, 100000);
  vtkGetMacro(MaximumCandidates, int);
  ///@}

  ///@{
  /// Write the faces (default on), replace a folder the toolkit did not write (default off).
  vtkSetMacro(Meshes, bool);
  vtkGetMacro(Meshes, bool);
  vtkBooleanMacro(Meshes, bool);
  vtkSetMacro(Force, bool);
  vtkGetMacro(Force, bool);
  vtkBooleanMacro(Force, bool);
  ///@}

  ///@{
  /// What ran the synthesis, kept in report.json.
  vtkSetStdStringFromCharMacro(CommandLine);
  vtkGetCharFromStdStringMacro(CommandLine);
  ///@}

  /// Synthesizes and writes; false with ErrorMessage. Progress events (the faces).
  bool Run();

  ///@{
  /// After Run: the synthesizer (its counts and cost), the trajectory, the faces written.
  vtkTriphoneSynthesizer* GetSynthesizer();
  vtkTable* GetTrajectory();
  vtkGetMacro(NumberOfFrames, int);
  vtkGetCharFromStdStringMacro(WrittenDirectory);
  /// After Run: the blinks and gaze keyframes the faces were given (0 where the eyes stayed still).
  int GetNumberOfBlinks() const { return static_cast<int>(this->ScheduledEyes.Blinks.size()); }
  int GetNumberOfGazeKeyframes() const { return static_cast<int>(this->ScheduledEyes.Gaze.size()); }
  /// After Run: the stored triphone database used, or empty where the triphones were built from the coefficient table.
  vtkGetCharFromStdStringMacro(DatabaseFile);
  ///@}

  vtkGetCharFromStdStringMacro(ErrorMessage);

protected:
  vtkUtteranceSynthesis();
  ~vtkUtteranceSynthesis() override;

  /// Run's steps: the options and input files checked, the target phonemes
  /// (a segment file, a recording aligned, or the text spoken), the
  /// keyframes against the model's expressions, and two of the outputs.
  void CheckInputs(const std::string& modelFolder, const std::string& analysisFolder);
  void ReadTargets(vtkTable* targets, vtkSpeechSynthesizer* speech);
  void CheckKeyframes(vtkMorphableModelReader* model);
  void WriteExpressionKeyframes(const std::string& file);
  /// The eyes' keyframes for an animation of that length: those given, or
  /// the default schedule; none where the model has no eyelid motion.
  void ScheduleEyes(vtkMorphableModelReader* model, double duration);
  void WriteFaces(const std::string& folder, vtkMorphableModelReader* model);

  std::string Corpus;
  std::string ModelDirectory;
  std::string AnalysisDirectory;
  std::string OutputDirectory;
  std::string PhonemeFile;
  std::string Text;
  std::string Voice = "en-us";
  int WordsPerMinute = 175;
  int Method = 0;
  int ConcatenationCost = 0;
  double FramesPerSecond = 100.0;
  double CutOff = 12.0;
  double LongPause = 0.3;
  int MaximumCandidates = 50;
  bool Meshes = true;
  bool Force = false;
  std::string CommandLine;
  vtkSmartPointer<vtkTriphoneSynthesizer> Synthesizer;
  int NumberOfFrames = 0;
  std::string WrittenDirectory;
  std::string DatabaseFile;
  std::string AudioFile;
  struct Keyframe
  {
    std::string Expression;
    double Time, Weight;
  };
  std::vector<Keyframe> Keyframes;
  articulate::EyeKeyframes Eyes; // given
  bool EyeMotion = true;
  double BlinksPerMinute = 15.0;
  double GazeRange = 10.0;
  int Seed = 1;
  // The eyes' keyframes of the last Run.
  articulate::EyeKeyframes ScheduledEyes;
  std::string ErrorMessage;

private:
  vtkUtteranceSynthesis(const vtkUtteranceSynthesis&) = delete;
  void operator=(const vtkUtteranceSynthesis&) = delete;
};

#endif
