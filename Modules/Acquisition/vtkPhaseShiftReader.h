/**
 * @class   vtkPhaseShiftReader
 * @brief   Decodes a structured-light image stack into projector coordinates.
 *
 * Reads the camera images (PNG, 8 or 16 bits; colour images are averaged to
 * grey) that a pattern description (StructuredLightDecoding.h) lists, from
 * Directory (default: the description's folder), and decodes Gray code + N-step
 * phase shifting. Output, one pixel per camera pixel, upright as the images
 * show: `Texture`, `ProjectorX`/`ProjectorY` (projector pixels), `ValidX`/
 * `ValidY`, `Valid` (every coded axis valid), `Phase` (the finest fringe's
 * wrapped phase, first coded axis) and `Modulation` (lowest fringe amplitude).
 *
 * With a CalibrationFileName (calibration.json), each valid pixel is
 * triangulated (TriangulatePixel, with the camera's lens distortion) into
 * `Coordinates` (mm, camera frame); pixels that do not triangulate become
 * invalid.
 *
 * A description whose images carry several `frame` numbers is a sequence: the
 * output has TIME_STEPS f / FrameRate (40 Hz) and decodes one frame per
 * request (UPDATE_TIME_STEP), streaming. A frame with code (the still start's
 * Gray patterns) is decoded alone; a frame of fringes only is tracked from the
 * frame before (thesis 3.2, TrackStack), which the reader keeps, so asking
 * for the frames in order decodes each once; a first frame of fringes alone
 * is unwrapped spatially (KnownPointPixel). A frame whose images cannot be
 * read (missing, another size or depth) or decoded is dropped: its output has
 * no valid pixel and a field-data string `DropReason`, GetDroppedFrames lists
 * it, and the next frame is tracked from the last good one.
 */
#ifndef vtkPhaseShiftReader_h
#define vtkPhaseShiftReader_h

#include "ArticulateAcquisitionModule.h" // For export macro
#include "vtkImageAlgorithm.h"

#include <memory> // For std::unique_ptr
#include <string> // For std::string
#include <utility> // For std::pair
#include <vector> // For std::vector

namespace articulate
{
struct DecodedStack;
struct PatternDescription;
struct TriangulationGeometry;
}

class ARTICULATEACQUISITION_EXPORT vtkPhaseShiftReader : public vtkImageAlgorithm
{
public:
  static vtkPhaseShiftReader* New();
  vtkTypeMacro(vtkPhaseShiftReader, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The pattern description (JSON, format "articulate-patterns").
  vtkSetStdStringFromCharMacro(DescriptionFileName);
  vtkGetCharFromStdStringMacro(DescriptionFileName);
  ///@}

  ///@{
  /// Folder of the images; empty (default): the description's folder.
  vtkSetStdStringFromCharMacro(Directory);
  vtkGetCharFromStdStringMacro(Directory);
  ///@}

  ///@{
  /// calibration.json of the scanner; empty (default): no triangulation.
  vtkSetStdStringFromCharMacro(CalibrationFileName);
  vtkGetCharFromStdStringMacro(CalibrationFileName);
  ///@}

  ///@{
  /// Thresholds: fringe amplitude and Gray contrast, in grey levels of an
  /// 8-bit image: scaled to the images' depth (x 257 for 16 bits, whose full
  /// scale is 65535), so that a 16-bit stack decodes the pixels its 8-bit
  /// version does. Below 0 (default -1): the description's own
  /// (`thresholds.min_modulation`, `thresholds.gray_contrast`: a scanner's
  /// stack can carry them), else GetDefaultMinimumModulation() (3) and
  /// GetDefaultMinimumGrayContrast() (5).
  vtkSetClampMacro(MinimumModulation, double, -1.0, 255.0);
  vtkGetMacro(MinimumModulation, double);
  vtkSetClampMacro(MinimumGrayContrast, double, -1.0, 255.0);
  vtkGetMacro(MinimumGrayContrast, double);
  static double GetDefaultMinimumModulation();
  static double GetDefaultMinimumGrayContrast();
  ///@}

  ///@{
  /// Grey value at which an image saturates (its pixel is invalid), in grey
  /// levels of an 8-bit image as the thresholds; 0: no check; below 0
  /// (default -1): the description's `thresholds.saturation`, else the
  /// images' full scale (255, 65535 for 16 bits).
  vtkSetClampMacro(SaturationLevel, double, -1.0, 255.0);
  vtkGetMacro(SaturationLevel, double);
  ///@}

  ///@{
  /// Raise the modulation threshold, per frame and axis, to the noise of the
  /// pixels the projector does not light, where the modulation histogram
  /// shows them apart from the lit ones (NoiseModulationThreshold in
  /// StructuredLightDecoding.h; the threshold above is the floor). Default off.
  vtkSetMacro(AutomaticModulation, bool);
  vtkGetMacro(AutomaticModulation, bool);
  vtkBooleanMacro(AutomaticModulation, bool);
  ///@}

  ///@{
  /// After an update: the thresholds the frame was decoded with (8-bit grey
  /// levels; saturation -1 for the full scale), whichever gave them (the
  /// modulation's the larger of the axes' where it was automatic).
  double GetUsedMinimumModulation() const { return this->UsedThresholds[0]; }
  double GetUsedMinimumGrayContrast() const { return this->UsedThresholds[1]; }
  double GetUsedSaturationLevel() const { return this->UsedThresholds[2]; }
  ///@}

  ///@{
  /// What of a colour image is the grey value the decoder sees: LUMINANCE
  /// (default: 0.299 R + 0.587 G + 0.114 B, ITU-R BT.601, as OpenCV's and
  /// Pillow's grey conversions), or one channel (RED, GREEN, BLUE) for
  /// colour-multiplexed patterns. An alpha channel is never counted; a grey
  /// image is itself whatever this says.
  enum Channels
  {
    LUMINANCE = 0,
    RED = 1,
    GREEN = 2,
    BLUE = 3
  };
  vtkSetClampMacro(Channel, int, LUMINANCE, BLUE);
  vtkGetMacro(Channel, int);
  /// The channel of a name ("luminance", "red", "green", "blue"), -1 for any other.
  static int GetChannelFromName(const std::string& name);
  ///@}

  ///@{
  /// Tracking: the largest change between frames, in fringe periods (default 0.25).
  vtkSetClampMacro(MaximumTrackingStep, double, 0.0, 0.5);
  vtkGetMacro(MaximumTrackingStep, double);
  ///@}

  ///@{
  /**
   * Tracking: the share of the previous frame's coordinate a pixel takes
   * where the two agree within the fringes' noise (DecodeOptions::
   * TemporalBlend; default 0.5, 0 decodes every frame alone, at most 0.9):
   * the still parts of a face average their cycles.
   */
  vtkSetClampMacro(TemporalBlend, double, 0.0, 0.9);
  vtkGetMacro(TemporalBlend, double);
  ///@}

  ///@{
  /**
   * A known point, the cue that makes a stack without code absolute: the
   * camera pixel KnownPointPixel (column, row; row 0 at the image's top, as
   * image viewers count) shows projector coordinate KnownPointProjector (x,
   * y; the axes the stack codes). A frame of fringes without code and
   * nothing to track from is unwrapped spatially (reliability-guided, the
   * regions labelled largest first); its coordinates are relative, each
   * region up to a whole number of periods, until the known point resolves
   * the offset of its region, whose pixels are then absolute (the other
   * regions' become invalid). Without one (default: pixel -1, -1) the output
   * stays relative: field data `RelativeAxes` ("x", "y" or "x y"), point data
   * `RegionX`/`RegionY` (1 the largest region, 0 invalid), a warning, and no
   * `Coordinates` triangulated from them.
   */
  vtkSetVector2Macro(KnownPointPixel, double);
  vtkGetVector2Macro(KnownPointPixel, double);
  vtkSetVector2Macro(KnownPointProjector, double);
  vtkGetVector2Macro(KnownPointProjector, double);
  ///@}

  ///@{
  /// After an update: whether the frame's coordinate along axis (0 x, 1 y)
  /// is relative, and the share of its valid pixels in the largest region (1
  /// where it is absolute).
  bool GetRelative(int axis) const;
  double GetLargestRegionShare(int axis) const;
  /// The share of the axis's pixels whose fringe sets disagreed and became
  /// invalid (DecodeOptions::MaximumSetDisagreement), and the share above
  /// which that is warned of (a wrong description rather than noise).
  double GetDisagreeingShare(int axis) const;
  static double GetDisagreementWarningShare();
  /// The warnings of the last update, one line each (also sent as VTK
  /// warnings with the frame's number): fringe sets that disagree beyond
  /// that share, coordinates left relative, a known point that leaves
  /// regions out.
  int GetNumberOfWarnings() const { return static_cast<int>(this->Warnings.size()); }
  std::string GetWarning(int i) const { return this->Warnings.at(static_cast<std::size_t>(i)); }
  ///@}

  ///@{
  /// 3D frames per second of a sequence (default 40, the thesis's scanner).
  vtkSetClampMacro(FrameRate, double, 1e-3, 1e6);
  vtkGetMacro(FrameRate, double);
  ///@}

  /// Frames of the description (after UpdateInformation).
  int GetNumberOfFrames() const;

  /// The frames dropped so far, with their reasons ("FILE: reason").
  const std::vector<std::pair<int, std::string>>& GetDroppedFrames() const { return this->DroppedFrames; }
  ///@{
  /// The same for Python and other wrapped languages: how many, and the i-th's
  /// frame index and reason.
  int GetNumberOfDroppedFrames() const { return static_cast<int>(this->DroppedFrames.size()); }
  int GetDroppedFrameIndex(int i) const { return this->DroppedFrames.at(static_cast<std::size_t>(i)).first; }
  std::string GetDroppedFrameReason(int i) const { return this->DroppedFrames.at(static_cast<std::size_t>(i)).second; }
  ///@}

  /// After UpdateInformation: "FOLDER: N images named like the stack's but
  /// not in its description (...); decoding the M it lists", or empty. The
  /// description may list a subset of a folder (the fringes of a coded
  /// capture without its code); it is said, not refused.
  vtkGetCharFromStdStringMacro(UnlistedImages);
  /// "FILE: reason" of the last failure, empty after a success.
  vtkGetCharFromStdStringMacro(ErrorMessage);

protected:
  vtkPhaseShiftReader();
  ~vtkPhaseShiftReader() override;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  /// Decodes frame f, tracking from the kept frame where it must.
  void DecodeFrame(int f);
  /// A spatially unwrapped frame's offsets from the known point, or the warning that it is relative.
  void ResolveRelative(articulate::DecodedStack& decoded, int frame);
  /// One of the last update's Warnings.
  void Warn(int frame, const std::string& message);

  std::string DescriptionFileName;
  std::string Directory;
  std::string CalibrationFileName;
  double MinimumModulation = -1.0;
  double MinimumGrayContrast = -1.0;
  double SaturationLevel = -1.0;
  bool AutomaticModulation = false;
  double UsedThresholds[3] = { -1.0, -1.0, -1.0 };
  int Channel = LUMINANCE;
  double MaximumTrackingStep = 0.25;
  double TemporalBlend = 0.5;
  double FrameRate = 40.0;
  double KnownPointPixel[2] = { -1.0, -1.0 };
  double KnownPointProjector[2] = { 0.0, 0.0 };
  std::string UnlistedImages;
  std::string ErrorMessage;
  std::vector<std::pair<int, std::string>> DroppedFrames;
  std::vector<std::string> Warnings;

  // What RequestInformation read; the last frame decoded (kept for tracking).
  std::unique_ptr<articulate::PatternDescription> Description;
  std::unique_ptr<articulate::TriangulationGeometry> Geometry;
  std::unique_ptr<articulate::DecodedStack> Last;
  int LastFrame = -1;     ///< the frame Last holds
  int LastRequested = -1; ///< the frame last decoded or dropped
  std::string LastDropReason;
  int Width = 0, Height = 0;

private:
  vtkPhaseShiftReader(const vtkPhaseShiftReader&) = delete;
  void operator=(const vtkPhaseShiftReader&) = delete;
};

#endif
