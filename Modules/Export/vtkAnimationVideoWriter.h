/**
 * @class   vtkAnimationVideoWriter
 * @brief   Renders an animated face off screen and muxes it with its audio into an MP4 (H.264 + AAC) with ffmpeg.
 *
 * The input is a mesh time series (vtkModelReconstruction of a trajectory,
 * or any polydata source that publishes TIME_STEPS), in the corpus's camera
 * frame: the face is seen as the scanner's camera saw it (from the origin,
 * image rows downwards), lit, grey from its `Texture` array where it has one.
 * Frame i shows the input at time t0 + i / FramesPerSecond (t0 the first
 * time step), for Duration seconds (default 0: to the last time step plus
 * one of the input's sample periods). AudioFile, when set, is muxed in
 * with its second AudioOffset (default 0) at the animation's t0, so that sound and mouth agree: for a
 * recorded sequence, the time of its first frame in the recording (the
 * label stage's `sync.json`); for a synthesis, 0.
 *
 * Frames go to ffmpeg (the Debian package; FFmpegExecutable) through a pipe
 * as raw RGB, no image files; H.264 with yuv420p (what every player
 * plays; Width and Height are rounded down to even numbers), AAC audio,
 * the index at the front of the file for streaming. Rendering needs an X
 * display (Xvfb where there is none). The file appears whole or not at all;
 * Write() returns false with ErrorMessage (ffmpeg's own message when it
 * fails). Progress events per frame.
 */
#ifndef vtkAnimationVideoWriter_h
#define vtkAnimationVideoWriter_h

#include "ArticulateExportModule.h" // For export macro
#include "vtkAlgorithm.h"

#include <string> // For std::string

class ARTICULATEEXPORT_EXPORT vtkAnimationVideoWriter : public vtkAlgorithm
{
public:
  static vtkAnimationVideoWriter* New();
  vtkTypeMacro(vtkAnimationVideoWriter, vtkAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The .mp4 file to write.
  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);
  ///@}

  ///@{
  /// The audio to mux in (any file ffmpeg reads; default empty: a silent video).
  vtkSetStdStringFromCharMacro(AudioFile);
  vtkGetCharFromStdStringMacro(AudioFile);
  /// The audio's time (s) at the animation's first time step (default 0; negative: the audio starts later).
  vtkSetClampMacro(AudioOffset, double, -1e6, 1e6);
  vtkGetMacro(AudioOffset, double);
  ///@}

  ///@{
  /// Frames per second (default 25) and the video's length (default 0: the animation's).
  vtkSetClampMacro(FramesPerSecond, double, 1.0, 240.0);
  vtkGetMacro(FramesPerSecond, double);
  vtkSetClampMacro(Duration, double, 0.0, 1e5);
  vtkGetMacro(Duration, double);
  ///@}

  ///@{
  /// Picture size in pixels (default 640 x 480).
  vtkSetClampMacro(Width, int, 16, 7680);
  vtkGetMacro(Width, int);
  vtkSetClampMacro(Height, int, 16, 4320);
  vtkGetMacro(Height, int);
  ///@}

  ///@{
  /// H.264 constant-rate factor (default 18: visually lossless; 0 lossless, 51 worst).
  vtkSetClampMacro(Quality, int, 0, 51);
  vtkGetMacro(Quality, int);
  ///@}

  ///@{
  /// The ffmpeg program (default "ffmpeg", looked up on PATH).
  vtkSetStdStringFromCharMacro(FFmpegExecutable);
  vtkGetCharFromStdStringMacro(FFmpegExecutable);
  ///@}

  /// Writes the video; false with ErrorMessage.
  bool Write();
  vtkGetCharFromStdStringMacro(ErrorMessage);
  /// The number of frames last written.
  vtkGetMacro(NumberOfFrames, int);

protected:
  vtkAnimationVideoWriter();
  ~vtkAnimationVideoWriter() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;

  std::string FileName;
  std::string AudioFile;
  double AudioOffset = 0.0;
  double FramesPerSecond = 25.0;
  double Duration = 0.0;
  int Width = 640;
  int Height = 480;
  int Quality = 18;
  std::string FFmpegExecutable = "ffmpeg";
  std::string ErrorMessage;
  int NumberOfFrames = 0;

private:
  vtkAnimationVideoWriter(const vtkAnimationVideoWriter&) = delete;
  void operator=(const vtkAnimationVideoWriter&) = delete;
};

#endif
