/**
 * @class   vtkFrameLabeler
 * @brief   Phoneme segments to labelled scan frames and triphones (thesis 8.4.2, 8.6).
 *
 * Input: a segment table (Start, End, Phoneme), in the time of FirstFrameTime.
 * Frame i stands for the middle of its capture, FirstFrameTime + (i + 0.5) /
 * FrameRate, and takes the phoneme of the segment holding that time (SIL
 * outside every segment). The first frame of each phoneme span is its viseme.
 *
 * Output port 0, one row per frame: Frame, Time, Phoneme, IsViseme.
 * Output port 1, one row per span (the unit of the synthesis database):
 * Previous, Phoneme, Next, FirstFrame, LastFrame, Start, End (times of the
 * first and last frame).
 */
#ifndef vtkFrameLabeler_h
#define vtkFrameLabeler_h

#include "ArticulateSpeechModule.h" // For export macro
#include "vtkTableAlgorithm.h"

class ARTICULATESPEECH_EXPORT vtkFrameLabeler : public vtkTableAlgorithm
{
public:
  static vtkFrameLabeler* New();
  vtkTypeMacro(vtkFrameLabeler, vtkTableAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Frames per second (default 40, the thesis's scanner).
  vtkSetClampMacro(FrameRate, double, 1e-3, 1e6);
  vtkGetMacro(FrameRate, double);
  ///@}

  ///@{
  /// Number of frames; 0 (default): as many as the segments cover.
  vtkSetClampMacro(NumberOfFrames, int, 0, VTK_INT_MAX);
  vtkGetMacro(NumberOfFrames, int);
  ///@}

  ///@{
  /// Time, in the segments' clock, at which frame 0 starts (default 0; the
  /// start beep's onset for a session's audio).
  vtkSetMacro(FirstFrameTime, double);
  vtkGetMacro(FirstFrameTime, double);
  ///@}

  vtkTable* GetFrames() { return this->GetOutput(0); }
  vtkTable* GetTriphones() { return this->GetOutput(1); }

protected:
  vtkFrameLabeler();
  ~vtkFrameLabeler() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double FrameRate = 40.0;
  int NumberOfFrames = 0;
  double FirstFrameTime = 0.0;

private:
  vtkFrameLabeler(const vtkFrameLabeler&) = delete;
  void operator=(const vtkFrameLabeler&) = delete;
};

#endif
