/**
 * @class   vtkAnimationExport
 * @brief   An animation, or a registered sequence, in the formats other tools read: what `articulate export` runs.
 *
 * For C++ and Python users alike. The Source is an animation folder
 * (vtkUtteranceSynthesis), a registered sequence (`CORPUS/registered/<id>`)
 * or a corpus (its Sequence),
 * resolved by vtkAnimationSource into its model, faces, phonemes and audio.
 *
 * Each output that is set is written, every one starting at the
 * animation's first frame (time 0) and lasting Duration: the audio's length
 * for an animation with audio, the frames' otherwise:
 *
 * - GLBFile: vtkGLTFAnimationWriter (NumberOfComponents morph targets);
 * - VideoFile: vtkAnimationVideoWriter with the audio (FramesPerSecond,
 *   Width, Height);
 * - CuesFile: vtkMouthCueWriter (`.json` Rhubarb's JSON, else its TSV);
 * - CurvesFile: vtkBlendshapeCurves at FramesPerSecond and
 *   vtkBlendshapeCurveWriter (`.csv` Live Link Face's CSV, else JSON);
 * - MeshDirectory: vtkMeshSequenceWriter (`frames.pvd` + `frames/`, or
 *   per-frame `.ply`/`.obj` with `frames.tsv`: MeshFormat);
 * - HTMLFile: vtkAnimationPageWriter, the .glb and the audio in one page
 *   that plays in a browser (the .glb is made for it when GLBFile is not set).
 *
 * With Subdivisions > 0 the model is smoothed first
 * (vtkSubdivisionSurfaceFilter: its mean and components refined alike), so
 * every output shows the smooth face. The folders of the output files are
 * made as needed. No output may be, or lie inside, an input. Run() returns
 * false with
 * ErrorMessage (the first output that failed, the ones before it are kept:
 * each is whole). Progress events over all outputs.
 */
#ifndef vtkAnimationExport_h
#define vtkAnimationExport_h

#include "ArticulateExportModule.h" // For export macro
#include "vtkObject.h"

#include <string> // For std::string

class ARTICULATEEXPORT_EXPORT vtkAnimationExport : public vtkObject
{
public:
  static vtkAnimationExport* New();
  vtkTypeMacro(vtkAnimationExport, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The animation folder or registered sequence folder, and the model folder (default: see above).
  vtkSetStdStringFromCharMacro(Source);
  vtkGetCharFromStdStringMacro(Source);
  vtkSetStdStringFromCharMacro(ModelDirectory);
  vtkGetCharFromStdStringMacro(ModelDirectory);
  /// For a corpus or model folder: the sequence (default: the first).
  vtkSetStdStringFromCharMacro(Sequence);
  vtkGetCharFromStdStringMacro(Sequence);
  ///@}

  ///@{
  /// The outputs (each default empty: not written).
  vtkSetStdStringFromCharMacro(GLBFile);
  vtkGetCharFromStdStringMacro(GLBFile);
  vtkSetStdStringFromCharMacro(VideoFile);
  vtkGetCharFromStdStringMacro(VideoFile);
  vtkSetStdStringFromCharMacro(CuesFile);
  vtkGetCharFromStdStringMacro(CuesFile);
  vtkSetStdStringFromCharMacro(MeshDirectory);
  vtkGetCharFromStdStringMacro(MeshDirectory);
  vtkSetStdStringFromCharMacro(HTMLFile);
  vtkGetCharFromStdStringMacro(HTMLFile);
  vtkSetStdStringFromCharMacro(CurvesFile);
  vtkGetCharFromStdStringMacro(CurvesFile);
  ///@}

  ///@{
  /// Morph targets of the .glb (default 0: all the model's components).
  vtkSetClampMacro(NumberOfComponents, int, 0, 1000);
  vtkGetMacro(NumberOfComponents, int);
  /// The video's frames per second (default 25) and size (default 640 x 480).
  vtkSetClampMacro(FramesPerSecond, double, 1.0, 240.0);
  vtkGetMacro(FramesPerSecond, double);
  vtkSetClampMacro(Width, int, 16, 7680);
  vtkGetMacro(Width, int);
  vtkSetClampMacro(Height, int, 16, 4320);
  vtkGetMacro(Height, int);
  /// Levels of subdivision of the model (default 0: its own mesh).
  vtkSetClampMacro(Subdivisions, int, 0, 4);
  vtkGetMacro(Subdivisions, int);
  /// vtkMeshSequenceWriter::VTP (default), PLY or OBJ.
  vtkSetClampMacro(MeshFormat, int, 0, 2);
  vtkGetMacro(MeshFormat, int);
  /// Replace a mesh folder the toolkit did not write (default off).
  vtkSetMacro(Force, bool);
  vtkGetMacro(Force, bool);
  vtkBooleanMacro(Force, bool);
  ///@}

  /// Writes the outputs that are set; false with ErrorMessage.
  bool Run();
  vtkGetCharFromStdStringMacro(ErrorMessage);

  ///@{
  /// After Run: "animation" or "recording", the length (s), and what was written.
  vtkGetCharFromStdStringMacro(SourceKind);
  vtkGetMacro(Duration, double);
  vtkGetMacro(NumberOfKeyframes, int);
  vtkGetMacro(NumberOfTargets, int);
  vtkGetMacro(NumberOfVideoFrames, int);
  vtkGetMacro(NumberOfCues, int);
  vtkGetMacro(NumberOfMeshes, int);
  vtkGetMacro(PageSize, long long);
  vtkGetMacro(NumberOfCurveFrames, int);
  vtkGetMacro(HasAudio, bool);
  /// Whether the animation's eyes move (its eyes.tsv): the meshes, the video
  /// and the curves play its blinks and gaze; the .glb and the page its
  /// blinks only (morph targets cannot move a texture).
  vtkGetMacro(HasEyes, bool);
  ///@}

protected:
  vtkAnimationExport() = default;
  ~vtkAnimationExport() override = default;

  std::string Source;
  std::string ModelDirectory;
  std::string Sequence;
  std::string GLBFile;
  std::string VideoFile;
  std::string CuesFile;
  std::string MeshDirectory;
  std::string HTMLFile;
  std::string CurvesFile;
  int NumberOfComponents = 0;
  double FramesPerSecond = 25.0;
  int Width = 640;
  int Height = 480;
  int Subdivisions = 0;
  int MeshFormat = 0;
  bool Force = false;
  std::string ErrorMessage;
  std::string SourceKind;
  double Duration = 0.0;
  int NumberOfKeyframes = 0;
  int NumberOfTargets = 0;
  int NumberOfVideoFrames = 0;
  int NumberOfCues = 0;
  int NumberOfMeshes = 0;
  long long PageSize = 0;
  int NumberOfCurveFrames = 0;
  bool HasAudio = false;
  bool HasEyes = false;

private:
  vtkAnimationExport(const vtkAnimationExport&) = delete;
  void operator=(const vtkAnimationExport&) = delete;
};

#endif
