/**
 * @class   vtkBeepSynchronizer
 * @brief   Finds a session's start and end beeps and the frames to keep.
 *
 * Thesis sections 7.1 and 8.4.2 (Fig 8.9): the beeps map audio time to scan
 * frames (frame i starts at StartBeepTime + i / FrameRate); beep to beep must
 * last NumberOfFrames / FrameRate (the mismatch is reported); the frames kept
 * run from Lead seconds before the speech is heard to Lag after it ends. See
 * BeepSynchronization.h for the method.
 */
#ifndef vtkBeepSynchronizer_h
#define vtkBeepSynchronizer_h

#include "ArticulateSpeechModule.h" // For export macro
#include "vtkObject.h"

#include <string> // For std::string

class ARTICULATESPEECH_EXPORT vtkBeepSynchronizer : public vtkObject
{
public:
  static vtkBeepSynchronizer* New();
  vtkTypeMacro(vtkBeepSynchronizer, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The session's audio file.
  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);
  ///@}
  ///@{
  /// Scan frames recorded between the beeps.
  vtkSetClampMacro(NumberOfFrames, int, 1, VTK_INT_MAX);
  vtkGetMacro(NumberOfFrames, int);
  ///@}
  ///@{
  /// Scan frames per second (default 40).
  vtkSetClampMacro(FrameRate, double, 1e-3, 1e6);
  vtkGetMacro(FrameRate, double);
  ///@}
  ///@{
  /// Beep frequency in Hz (default 2000, the toolkit's scanner beep).
  vtkSetClampMacro(BeepFrequency, double, 20.0, 20000.0);
  vtkGetMacro(BeepFrequency, double);
  ///@}
  ///@{
  /// Seconds kept before the speech is heard (default 0.15: the mouth moves first) and after it.
  vtkSetClampMacro(Lead, double, 0.0, 10.0);
  vtkGetMacro(Lead, double);
  vtkSetClampMacro(Lag, double, 0.0, 10.0);
  vtkGetMacro(Lag, double);
  ///@}

  /// Runs the synchronization; false with ErrorMessage (no beep, one beep, unreadable audio).
  bool Update();

  vtkGetMacro(StartBeepTime, double);
  vtkGetMacro(EndBeepTime, double);
  /// Beep-to-beep time minus the frames' time, in seconds and frames.
  vtkGetMacro(Mismatch, double);
  vtkGetMacro(MismatchFrames, double);
  /// False when no speech was heard between the beeps (then no crop).
  vtkGetMacro(HasSpeech, bool);
  vtkGetMacro(SpeechStart, double);
  vtkGetMacro(SpeechEnd, double);
  /// The frames to keep (inclusive).
  vtkGetMacro(FirstFrame, int);
  vtkGetMacro(LastFrame, int);
  vtkGetCharFromStdStringMacro(Warnings);
  vtkGetCharFromStdStringMacro(ErrorMessage);

protected:
  vtkBeepSynchronizer() = default;
  ~vtkBeepSynchronizer() override = default;

  std::string FileName;
  int NumberOfFrames = 1;
  double FrameRate = 40.0;
  double BeepFrequency = 2000.0;
  double Lead = 0.15;
  double Lag = 0.15;
  double StartBeepTime = 0.0;
  double EndBeepTime = 0.0;
  double Mismatch = 0.0;
  double MismatchFrames = 0.0;
  bool HasSpeech = false;
  double SpeechStart = 0.0;
  double SpeechEnd = 0.0;
  int FirstFrame = 0;
  int LastFrame = 0;
  std::string Warnings;
  std::string ErrorMessage;

private:
  vtkBeepSynchronizer(const vtkBeepSynchronizer&) = delete;
  void operator=(const vtkBeepSynchronizer&) = delete;
};

#endif
