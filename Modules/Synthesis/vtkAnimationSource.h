/**
 * @class   vtkAnimationSource
 * @brief   An animation folder or a registered sequence, resolved into its model, faces, phonemes and audio.
 *
 * What Export writes and Views shows start from one of two things:
 *
 * - an animation folder written by vtkUtteranceSynthesis (`trajectory.tsv`,
 *   `phonemes.tsv`, `audio.wav` for a spoken text); its model is
 *   ModelDirectory, by default the `model` folder beside it (a synthesis
 *   inside its corpus);
 * - a registered sequence, `CORPUS/registered/<id>`: played through the
 *   model (by default `CORPUS/model`) by its rows of `coefficients.tsv`; its
 *   audio and phonemes those of `CORPUS/sequences/<id>`, put beside the
 *   frames by the label stage's `sync.json`;
 * - a corpus, or its model folder: one of its registered sequences
 *   (Sequence, default the manifest's first), as above (a model folder is
 *   then the model played through).
 *
 * Resolve() reads the model and the coefficients and builds the pipeline:
 * the model (smoothed by Subdivisions levels of vtkSubdivisionSurfaceFilter
 * when asked), the coefficient table, and the faces (vtkModelReconstruction
 * of the rows). Everything is given in the animation's time, 0 at its first
 * frame: Duration (the frames', or the audio's when longer for an
 * animation), AudioOffset (the audio's time at the first frame: 0 for an
 * animation, from `sync.json` for a recording) and the phoneme segments
 * shifted to it (GetSegments). An animation's expression keyframes
 * (`expressions.tsv`) and eyes (`eyes.tsv`: blinks and gaze) are played by
 * the faces. Resolve() returns false with ErrorMessage
 * naming what is missing.
 */
#ifndef vtkAnimationSource_h
#define vtkAnimationSource_h

#include "ArticulateSynthesisModule.h" // For export macro
#include "vtkObject.h"
#include "vtkSmartPointer.h" // For vtkSmartPointer

#include <string> // For std::string
#include <vector> // For std::vector

class vtkAlgorithm;
class vtkAlgorithmOutput;
class vtkModelReconstruction;
class vtkSubdivisionSurfaceFilter;
class vtkTable;
class vtkTableAlgorithm;
class vtkMorphableModelReader;

class ARTICULATESYNTHESIS_EXPORT vtkAnimationSource : public vtkObject
{
public:
  static vtkAnimationSource* New();
  vtkTypeMacro(vtkAnimationSource, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The animation folder or CORPUS/registered/<id>, and the model folder (default: see above).
  vtkSetStdStringFromCharMacro(Source);
  vtkGetCharFromStdStringMacro(Source);
  vtkSetStdStringFromCharMacro(ModelDirectory);
  vtkGetCharFromStdStringMacro(ModelDirectory);
  ///@}

  ///@{
  /// For a corpus or model folder: the sequence to play (default empty: the first).
  vtkSetStdStringFromCharMacro(Sequence);
  vtkGetCharFromStdStringMacro(Sequence);
  ///@}

  ///@{
  /// Levels of subdivision of the model (default 0: its own mesh).
  vtkSetClampMacro(Subdivisions, int, 0, 4);
  vtkGetMacro(Subdivisions, int);
  ///@}

  /// Reads and builds; false with ErrorMessage.
  bool Resolve();
  vtkGetCharFromStdStringMacro(ErrorMessage);

  ///@{
  /// After Resolve: "animation" or "recording", the folder played
  /// (CORPUS/registered/<id> for a corpus), and the files it read (the
  /// phonemes and audio empty when there are none).
  vtkGetCharFromStdStringMacro(SourceKind);
  vtkGetCharFromStdStringMacro(PlayedFolder);
  vtkGetCharFromStdStringMacro(ModelFolder);
  vtkGetCharFromStdStringMacro(CoefficientsFile);
  vtkGetCharFromStdStringMacro(SequenceId);
  vtkGetCharFromStdStringMacro(PhonemesFile);
  vtkGetCharFromStdStringMacro(AudioFile);
  /// The animation's eyes (eyes.tsv: blinks and gaze), empty where its eyes do not move.
  vtkGetCharFromStdStringMacro(EyesFile);
  ///@}

  ///@{
  /// After Resolve: the first frame's time in the coefficients, the frames'
  /// sample period, the length (s) and the audio's time at the first frame.
  vtkGetMacro(FirstTime, double);
  vtkGetMacro(SamplePeriod, double);
  vtkGetMacro(Duration, double);
  vtkGetMacro(AudioOffset, double);
  ///@}

  ///@{
  /// After Resolve: the pipeline's outputs. The faces publish the rows'
  /// times (FirstTime + t) as TIME_STEPS.
  vtkAlgorithmOutput* GetModelPort();
  vtkAlgorithmOutput* GetCoefficientsPort();
  vtkAlgorithmOutput* GetFacesPort();
  vtkAlgorithm* GetFaces();
  ///@}

  /// After Resolve: the phoneme segments in the animation's time (0 at the
  /// first frame), or nullptr when the source has none.
  vtkTable* GetSegments();

  ///@{
  /// After Resolve: the expression keyframes the animation holds (its
  /// expressions.tsv: thesis 12.2), on the coefficient table's clock; the
  /// faces play them, and vtkAnimationExport passes them to the .glb.
  int GetNumberOfExpressionKeyframes() const { return static_cast<int>(this->Keyframes.size()); }
  std::string GetExpressionKeyframeName(int i) const { return this->Keyframes.at(static_cast<std::size_t>(i)).Name; }
  double GetExpressionKeyframeTime(int i) const { return this->Keyframes.at(static_cast<std::size_t>(i)).Time; }
  double GetExpressionKeyframeWeight(int i) const { return this->Keyframes.at(static_cast<std::size_t>(i)).Weight; }
  ///@}

  ///@{
  /// After Resolve: the blinks the animation holds (its eyes.tsv), on the
  /// coefficient table's clock; the faces play them and its gaze,
  /// vtkAnimationExport passes the blinks to the .glb.
  int GetNumberOfBlinks() const { return static_cast<int>(this->Blinks.size()); }
  double GetBlink(int i) const { return this->Blinks.at(static_cast<std::size_t>(i)); }
  ///@}

  /// The list of files Resolve read, to check outputs against (empty ones left out).
  std::string GetInputs(int i) const;
  int GetNumberOfInputs() const;

protected:
  vtkAnimationSource();
  ~vtkAnimationSource() override;

  std::string Source;
  std::string ModelDirectory;
  std::string Sequence;
  int Subdivisions = 0;
  std::string ErrorMessage;
  std::string SourceKind;
  std::string PlayedFolder;
  std::string ModelFolder;
  std::string CoefficientsFile;
  std::string SequenceId;
  std::string PhonemesFile;
  std::string AudioFile;
  std::string ExpressionsFile; ///< an animation's expression keyframes, where it has any
  std::string EyesFile;        ///< an animation's blinks and gaze (eyes.tsv), where its eyes move
  std::vector<double> Blinks;  ///< its blinks' starts
  struct ExpressionKeyframe
  {
    std::string Name;
    double Time, Weight;
  };
  std::vector<ExpressionKeyframe> Keyframes;
  double FirstTime = 0.0;
  double SamplePeriod = 0.0;
  double Duration = 0.0;
  double AudioOffset = 0.0;
  vtkSmartPointer<vtkMorphableModelReader> Model;
  vtkSmartPointer<vtkSubdivisionSurfaceFilter> Smooth;
  vtkSmartPointer<vtkTableAlgorithm> Coefficients;
  vtkSmartPointer<vtkModelReconstruction> Faces;
  vtkSmartPointer<vtkTable> Segments;

private:
  vtkAnimationSource(const vtkAnimationSource&) = delete;
  void operator=(const vtkAnimationSource&) = delete;
};

#endif
