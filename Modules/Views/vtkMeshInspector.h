/**
 * @class   vtkMeshInspector
 * @brief   A window that plays an animated face (or two side by side) above its audio waveform and phoneme labels (thesis Fig. 8.9).
 *
 * Input: a mesh time series (SetMeshConnection: vtkAnimationSource's faces,
 * vtkModelReconstruction, any polydata source publishing TIME_STEPS), in the
 * corpus's camera frame (seen as the scanner's camera saw it, grey from its
 * `Texture` where it has one); optionally a second one beside it
 * (SetComparisonConnection: e.g. a synthesis against its recording). Time 0
 * is each input's first time step. Below the faces, a strip: the audio's
 * waveform (SetAudioFile, its second AudioOffset at time 0, as
 * vtkAnimationSource gives it), the phoneme segments (SetSegments, in the
 * animation's time) as bars coloured by class (vowel red, consonant blue,
 * silence grey) with their labels, and a cursor at the current time with the
 * time and phoneme written beside it.
 *
 * For scripts and tests: SetTime() and Screenshot() (off screen). For people:
 * Start() opens the window: space plays and pauses (silently: the sound is in
 * the video and the HTML page Export writes), Left/Right step one frame,
 * Home goes to 0, a click on the strip goes to that time; the faces turn with
 * the mouse. An embeddable class (Python: articulate.vtkMeshInspector).
 */
#ifndef vtkMeshInspector_h
#define vtkMeshInspector_h

#include "ArticulateViewsModule.h" // For export macro
#include "vtkObject.h"
#include "vtkSmartPointer.h" // For vtkSmartPointer

#include <memory> // For std::unique_ptr
#include <string> // For std::string

class vtkAlgorithmOutput;
class vtkRenderWindow;
class vtkTable;

class ARTICULATEVIEWS_EXPORT vtkMeshInspector : public vtkObject
{
public:
  static vtkMeshInspector* New();
  vtkTypeMacro(vtkMeshInspector, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The faces, and optionally a second series shown beside them, with their titles.
  void SetMeshConnection(vtkAlgorithmOutput* port);
  void SetComparisonConnection(vtkAlgorithmOutput* port);
  vtkSetStdStringFromCharMacro(Title);
  vtkGetCharFromStdStringMacro(Title);
  vtkSetStdStringFromCharMacro(ComparisonTitle);
  vtkGetCharFromStdStringMacro(ComparisonTitle);
  ///@}

  ///@{
  /// The phoneme segments (Start, End, Phoneme; the animation's time) and the audio.
  void SetSegments(vtkTable* segments);
  vtkSetStdStringFromCharMacro(AudioFile);
  vtkGetCharFromStdStringMacro(AudioFile);
  vtkSetMacro(AudioOffset, double);
  vtkGetMacro(AudioOffset, double);
  ///@}

  ///@{
  /// The window's size in pixels (default 960 x 640).
  vtkSetVector2Macro(Size, int);
  vtkGetVector2Macro(Size, int);
  ///@}

  /// Shows the faces at time t (s, clamped to [0, duration]); false with ErrorMessage.
  bool SetTime(double t);
  vtkGetMacro(Time, double);
  /// The length shown: the faces', or the segments' or audio's when longer.
  double GetDuration();

  /// The window as it is now, to a PNG (off screen); false with ErrorMessage.
  bool Screenshot(const char* fileName);
  /// Opens the window and runs its interaction until it is closed (needs a display).
  void Start();

  /// The window (made on first use).
  vtkRenderWindow* GetRenderWindow();
  vtkGetCharFromStdStringMacro(ErrorMessage);

protected:
  vtkMeshInspector();
  ~vtkMeshInspector() override;

  std::string Title;
  std::string ComparisonTitle;
  std::string AudioFile;
  double AudioOffset = 0.0;
  int Size[2] = { 960, 640 };
  double Time = 0.0;
  std::string ErrorMessage;

private:
  vtkMeshInspector(const vtkMeshInspector&) = delete;
  void operator=(const vtkMeshInspector&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Scene;
};

#endif
