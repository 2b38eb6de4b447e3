/**
 * @class   vtkCaptureRecorder
 * @brief   Records a structured-light session from a camera into a corpus sequence: what `articulate capture` runs.
 *
 * For C++ and Python users alike. The camera is a vtkAravisCameraSource
 * (GetCamera(): set its id, pixel format, region, exposure, rate, trigger and
 * timeout there). Run() grabs NumberOfFrames images, hands each to a
 * background writer (FrameWriter.h: uncompressed PNG, 8 or 16 bits, each file
 * whole on disk) as `CORPUS/sequences/<SequenceId>/patterns/image_NNNNN.png`,
 * and writes beside them:
 * - `patterns.json`: the projector's schedule the images follow (Schedule
 *   THESIS, thesis 3.2: 7 Gray-code/phase images, then 5-image tracking
 *   cycles), which `articulate decode` reads; none with Schedule NONE;
 * - `capture.json` (CaptureSessionFile.h): every image's pattern, frame id
 *   and times, the beeps, the stream's counts, and where and why a recording
 *   stopped;
 * and enters the sequence in `corpus.json` (and copies CalibrationFileName
 * to `calibration.json` when given).
 *
 * A recording cannot be redone: an existing sequence is refused unless Force,
 * and even then replaced only once the new one is on disk. The images go to
 * a hidden folder beside it first. A camera that stops answering ends the
 * recording: what was recorded is kept as the sequence, capture.json says
 * where it stopped, and Run() returns false with the reason. Any other
 * failure leaves the hidden folder in place, frames and all.
 *
 * The start and end beeps (thesis 7.1, the audio's synchronization) are
 * played through ALSA's aplay where there is a sound device (PlayBeeps);
 * their times are recorded either way.
 *
 * Events: vtkCommand::UpdateDataEvent after each image (call data: the
 * image's index, int*; the image is GetCamera()->GetOutput()), and with
 * LiveDecoding DecodedFrameEvent after each complete 3D frame was decoded
 * and tracked from the one before (call data: the 3D frame's index, int*;
 * the picture is GetDecodedPreview()). A live view observes these. Progress
 * every 20 images.
 */
#ifndef vtkCaptureRecorder_h
#define vtkCaptureRecorder_h

#include "ArticulateCameraModule.h" // For export macro
#include "vtkCommand.h"             // For vtkCommand::UserEvent
#include "vtkObject.h"
#include "vtkSmartPointer.h" // For vtkSmartPointer

#include <string> // For std::string

class vtkAravisCameraSource;
class vtkImageData;

class ARTICULATECAMERA_EXPORT vtkCaptureRecorder : public vtkObject
{
public:
  static vtkCaptureRecorder* New();
  vtkTypeMacro(vtkCaptureRecorder, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Fired after each live-decoded 3D frame (see above).
  enum
  {
    DecodedFrameEvent = vtkCommand::UserEvent + 1
  };

  /// The camera to record from (never null).
  vtkAravisCameraSource* GetCamera();

  /// The corpus folder (made when absent).
  vtkSetStdStringFromCharMacro(Corpus);
  vtkGetCharFromStdStringMacro(Corpus);

  /// The sequence to record (default "capture").
  vtkSetStdStringFromCharMacro(SequenceId);
  vtkGetCharFromStdStringMacro(SequenceId);

  /// Images to record (default 100).
  vtkSetClampMacro(NumberOfFrames, int, 1, 1 << 30);
  vtkGetMacro(NumberOfFrames, int);

  /// The projector's schedule the images follow.
  enum Schedules
  {
    THESIS = 0, ///< thesis 3.2 (default)
    NONE = 1    ///< no patterns.json (plain camera images)
  };
  vtkSetClampMacro(Schedule, int, THESIS, NONE);
  vtkGetMacro(Schedule, int);
  void SetScheduleToThesis() { this->SetSchedule(THESIS); }
  void SetScheduleToNone() { this->SetSchedule(NONE); }

  /// The projector's size in pixels for the thesis schedule (default 1024 x 768).
  vtkSetVector2Macro(ProjectorSize, int);
  vtkGetVector2Macro(ProjectorSize, int);

  /// calibration.json to copy into the corpus; empty (default): none.
  vtkSetStdStringFromCharMacro(CalibrationFileName);
  vtkGetCharFromStdStringMacro(CalibrationFileName);

  /// Replace an existing sequence once the new one is complete (default off).
  vtkSetMacro(Force, bool);
  vtkGetMacro(Force, bool);
  vtkBooleanMacro(Force, bool);

  /// Decode each complete 3D frame while recording (default off; needs the thesis schedule).
  vtkSetMacro(LiveDecoding, bool);
  vtkGetMacro(LiveDecoding, bool);
  vtkBooleanMacro(LiveDecoding, bool);

  /// Play the start and end beeps where there is a sound device (default on).
  vtkSetMacro(PlayBeeps, bool);
  vtkGetMacro(PlayBeeps, bool);
  vtkBooleanMacro(PlayBeeps, bool);

  /// Records; false with ErrorMessage (see above for what is kept).
  bool Run();

  ///@{
  /// After Run: the sequence folder, the images recorded, the 3D frames
  /// decoded live, the stream's counts.
  vtkGetCharFromStdStringMacro(SequenceFolder);
  vtkGetMacro(NumberOfRecordedFrames, int);
  vtkGetMacro(NumberOfDecodedFrames, int);
  vtkTypeUInt64 GetNumberOfDroppedBuffers();
  vtkTypeUInt64 GetNumberOfFailedBuffers();
  ///@}

  /// The last live-decoded frame: projector columns mod 256 as grey, black
  /// where not decoded, upright, the camera's size.
  vtkImageData* GetDecodedPreview();

  vtkGetCharFromStdStringMacro(ErrorMessage);

protected:
  vtkCaptureRecorder();
  ~vtkCaptureRecorder() override;

  void Record();

  vtkSmartPointer<vtkAravisCameraSource> Camera;
  vtkSmartPointer<vtkImageData> DecodedPreview;
  std::string Corpus;
  std::string SequenceId = "capture";
  int NumberOfFrames = 100;
  int Schedule = THESIS;
  int ProjectorSize[2] = { 1024, 768 };
  std::string CalibrationFileName;
  bool Force = false;
  bool LiveDecoding = false;
  bool PlayBeeps = true;
  std::string SequenceFolder;
  int NumberOfRecordedFrames = 0;
  int NumberOfDecodedFrames = 0;
  std::string ErrorMessage;

private:
  vtkCaptureRecorder(const vtkCaptureRecorder&) = delete;
  void operator=(const vtkCaptureRecorder&) = delete;
};

#endif
