/**
 * @file StructuredLightDecoding.h
 * @brief Pattern descriptions and the decoding of structured-light image stacks.
 *
 * Plain C++ kernel of the Acquisition module (thesis 3.1-3.2). A pattern
 * description (JSON, format "articulate-patterns") says what each camera image
 * of a stack is:
 * - `sinusoid`: a phase-shifted fringe along `axis` ("x" or "y") of `period`
 *   projector pixels; the projector shows A + B cos(2 pi c / period + shift)
 *   at projector coordinate c, `shift` in degrees. Images of one period form
 *   an N-step set, any N >= 3 (the thesis's scanner uses 4).
 * - `gray`: bit `bit` (0 = most significant) of the Gray code of the cell
 *   index along `axis`, cells of `gray_cell[axis]` projector pixels; with
 *   `inverse: true` its inverse, which the decoder compares it with (a bit
 *   without an inverse is compared with the middle of the stack's white and
 *   black images where it has both, else with the fringes' mean brightness).
 *   An axis of Gray code alone decodes to the middle of each pixel's cell.
 * - `white`, `black`, `texture`: unpatterned frames.
 * Every image may carry `frame` (default 0): the 3D frame of a sequence it
 * belongs to (the thesis's schedule: 7 images for frame 0, then 5 per frame).
 *
 * Decoding an axis: the wrapped phase and modulation of each N-step set
 * (phi = atan2(-sum I_k sin d_k, sum I_k cos d_k) for shifts spaced evenly
 * around the circle; for any other known shifts, such as 0/90/180 degrees,
 * the least-squares fit of I_k = A + B cos(phi + d_k), the general N-step
 * formula; fewer than 3 distinct shifts are refused); the Gray cell index; the
 * coordinate from the set whose period is the cell (c = cell * (k + phi/2pi)),
 * refined by each finer set (the fringe order that lands nearest; a pixel
 * whose sets disagree by more than MaximumSetDisagreement of the finer
 * period becomes invalid, and DecodedStack::Disagreeing says how many).
 *
 * Every fringe order a code or a coarser set decides is confirmed. It is in
 * doubt near a cell's edge (the camera's blur mixes the two cells and the
 * bits may name the wrong one, or the phase's noise wraps past the edge: a
 * whole period off; the outer 15 % of a cell each side, or, where Gray bits
 * with inverses tell the camera's noise, the pixel's own reach of the blur
 * and the noise), where the pixel mixes two surfaces (a Gray bit much
 * fainter than the others, or fringe contrast well below the neighbours':
 * the lips' rim over the teeth), where a bit lies within the noise of
 * flipping, and where a coarser set's noise may reach the finer set's next
 * order (its noise from the sets' own differences). A doubtful pixel takes
 * the order of its confirmed neighbours, grown by modulation from those of
 * about its brightness first (its own surface), a quarter period at most
 * and within what its code allows; unreached, it keeps its order if only a
 * cell's edge put it in doubt, and is invalid otherwise; and a doubtful
 * pixel that neither lies between its neighbours nor continues one of them
 * is invalid. (On the virtual face at 640x480: 0.03-0.12 % of the face's
 * pixels a period off before, none since: BENCHMARKS.md.) A pixel is valid
 * where every set's modulation and every Gray bit's contrast clear their
 * thresholds, no image saturates, and the coordinate lies on the projector.
 *
 * Without Gray code the phase is made absolute by the coarsest set when its
 * period spans the projector, else by the heterodyne beat of the two coarsest
 * periods P1 > P2 (period P1 P2 / (P1 - P2)) when that spans it, else
 * spatially: reliability-guided unwrapping, highest modulation first, each
 * pixel taking the fringe order nearest its unwrapped neighbour; then the
 * coordinate is relative (fringe order 0 at each region's most reliable
 * pixel; the regions are labelled, largest first) until a known point
 * resolves its region's offset (ResolveRelativeAxis).
 *
 * Temporal tracking (thesis 3.2, 7.1; TrackStack): a frame with fringes but
 * no code takes, at each pixel, the fringe order nearest the previous frame's
 * coordinate; where that moves by more than MaximumTrackingStep periods (a
 * depth jump: lips to teeth) the pixel becomes invalid rather than wrong.
 * Pixels that were invalid before (uncovered, out of shadow) are grown into
 * from tracked neighbours, with the same step bound. Where a pixel's
 * coordinate agrees with the previous frame's within the noise, the two are
 * blended (DecodeOptions::TemporalBlend): the still parts of a face average
 * their cycles, the moving ones keep their own.
 */
#ifndef StructuredLightDecoding_h
#define StructuredLightDecoding_h

#include "ArticulateAcquisitionModule.h" // For export macro

#include <cstdint> // For uint8_t
#include <string>  // For std::string
#include <vector>  // For std::vector

namespace articulate
{
struct ARTICULATEACQUISITION_EXPORT PatternImage
{
  enum Kinds
  {
    Sinusoid,
    Gray,
    White,
    Black,
    Texture
  };
  std::string File;
  Kinds Kind = Texture;
  int Axis = -1; ///< 0 x, 1 y, -1 none
  double Period = 0.0;
  double Shift = 0.0; ///< radians
  int Bit = 0;
  bool Inverse = false;
  int Frame = 0; ///< the 3D frame of a sequence the image belongs to
};

struct ARTICULATEACQUISITION_EXPORT PatternDescription
{
  int ProjectorSize[2] = { 0, 0 };
  double GrayCell[2] = { 0.0, 0.0 };
  std::vector<PatternImage> Images;
  /// The capture's own thresholds (`thresholds` of the description), in
  /// grey levels of an 8-bit image; below 0 (default -1): not given. The
  /// least fringe amplitude of a valid pixel, the least contrast of a
  /// readable Gray bit, the grey level at which an image saturates (0: no check).
  double MinimumModulation = -1.0;
  double MinimumGrayContrast = -1.0;
  double SaturationLevel = -1.0;

  /// 1 + the largest Frame of the images.
  int GetNumberOfFrames() const;
  /// The description of one frame's images; `indices` gets their positions in Images.
  PatternDescription SelectFrame(int frame, std::vector<std::size_t>* indices = nullptr) const;
  /// How long after the middle of frame `frame`'s fringe images (when its
  /// geometry was seen) its texture image was taken, in frames (the frame's
  /// images one frame's time, taken evenly): 0.5 for the thesis schedule's
  /// frames after the first (4 fringe images, then the texture); 0 where the
  /// frame has no white or texture image (its texture is the fringes') or no
  /// fringes.
  double TextureDelay(int frame) const;
  /// True where the images of `axis` give an absolute coordinate by themselves
  /// (Gray code, a period spanning the projector, or a spanning beat).
  bool IsAbsolute(int axis) const;
  /// True where some image codes `axis`.
  bool Codes(int axis) const;
};

/// Writes a description (JSON) atomically; std::runtime_error on failure.
ARTICULATEACQUISITION_EXPORT void WritePatternDescription(const PatternDescription& d, const std::string& fileName);

/**
 * The projector image of a pattern (ProjectorSize, row 0 at the top), grey
 * values in [0, 255]: a sinusoid is 127.5 + 127.5 cos(2 pi c / period + shift)
 * at the pixel of coordinate c; a Gray bit is 255 where that bit of the Gray
 * code of the pixel's cell is 1 (0 for the inverse); white and texture
 * frames 255 (the projector lights the face evenly), black 0.
 */
ARTICULATEACQUISITION_EXPORT std::vector<float> RenderPattern(const PatternDescription& d, const PatternImage& p);

/**
 * The thesis scanner's schedule (3.2): 3 Gray bits and 4 phase-shifted
 * sinusoids of one period along the coded axis for the still start, then
 * repeating cycles of 4 shifted sinusoids and an unpatterned texture frame.
 * `cycles` such cycles follow the first 7 patterns. Gray cells are the period.
 * The first 7 images are frame 0, cycle c is frame c + 1.
 */
ARTICULATEACQUISITION_EXPORT PatternDescription MakeThesisSchedule(
  int projectorWidth, int projectorHeight, int codedAxis, double period, int cycles);

/**
 * Appends an N-step set of fringes along `axis` (0 x, 1 y) of `period`
 * projector pixels, one image per shift (radians), to frame `frame`; the
 * files are left unnamed (RenderPattern and the decoder do not need them).
 */
ARTICULATEACQUISITION_EXPORT void AppendFringeSet(
  PatternDescription& d, int axis, double period, const std::vector<double>& shifts, int frame = 0);
/// The same with N shifts spaced evenly around the circle (0, 2 pi/N, ...).
ARTICULATEACQUISITION_EXPORT void AppendFringeSet(PatternDescription& d, int axis, double period, int steps, int frame = 0);
/**
 * Appends `bits` Gray bits along `axis`, most significant first, of cells of
 * `cell` projector pixels (sets the description's GrayCell), each followed by
 * its inverse where `inverses`, to frame `frame`.
 */
ARTICULATEACQUISITION_EXPORT void AppendGrayCode(
  PatternDescription& d, int axis, int bits, double cell, bool inverses, int frame = 0);

/// Reads a description; std::runtime_error "FILE: key reason" when it is wrong.
ARTICULATEACQUISITION_EXPORT PatternDescription ReadPatternDescription(const std::string& fileName);

struct ARTICULATEACQUISITION_EXPORT DecodeOptions
{
  /// Fringe amplitude B (grey levels) below which a pixel is invalid.
  double MinimumModulation = 3.0;
  /// Raise MinimumModulation, per axis, to the noise of the unlit pixels
  /// where the modulation histogram shows them (NoiseModulationThreshold).
  bool AutomaticModulation = false;
  /// One grey level of an 8-bit image in the images' units (257 for 16-bit
  /// images): the automatic threshold's histogram is in these levels.
  double GreyLevel = 1.0;
  /// |pattern - inverse| (grey levels) below which a Gray bit is unreadable.
  double MinimumGrayContrast = 5.0;
  /// Grey value at or above which a fringe image is saturated (the pixel is
  /// invalid); 0 (default): no check.
  double SaturationLevel = 0.0;
  /// Where a finer set refines the coarser coordinate, the largest distance
  /// between the two (a share of the finer period) at which they agree:
  /// beyond it the fringe order is a guess and the pixel becomes invalid (a
  /// set whose sign or shifts the description gets wrong disagrees nearly
  /// everywhere; consistent sets within the noise of the coarser one).
  double MaximumSetDisagreement = 0.35;
  /// Tracking: largest change of a pixel's coordinate between frames, in
  /// periods of the coarsest fringe set (default 0.25; thesis 3.2 "small change").
  double MaximumTrackingStep = 0.25;
  /// Tracking: the share of the previous frame's coordinate a pixel takes
  /// where the two agree within TemporalGate standard deviations of their
  /// difference's noise (the fringe set's own, from its second harmonic; sets
  /// of 4 or more evenly spaced shifts). A still surface so averages its
  /// cycles, recursively (the noise of one set falls by about 1/sqrt 3 at
  /// 0.5), a moving one keeps its own. 0: every frame alone. Default 0.5.
  double TemporalBlend = 0.5;
  /// Tracking: the agreement TemporalBlend asks, in standard deviations (default 3).
  double TemporalGate = 3.0;
};

struct ARTICULATEACQUISITION_EXPORT DecodedStack
{
  int Width = 0, Height = 0;
  bool HasAxis[2] = { false, false };
  std::vector<float> Coordinate[2]; ///< projector pixel along x and y
  std::vector<std::uint8_t> Valid[2];
  std::vector<float> Phase[2];      ///< wrapped phase of the finest set, [0, 2 pi)
  std::vector<float> Modulation[2]; ///< lowest fringe amplitude of the axis's sets
  /// The images' departure from a sinusoid: per pixel, the largest over the
  /// axis's sets of N >= 4 evenly spaced shifts of the second harmonic's
  /// amplitude over the fringe's (see WrapSet). Noise alone gives a
  /// few hundredths; a surface that changes under the pixel between the
  /// set's images (the lips' rim passing over the cavity, a blink) more.
  /// Empty where no set of the axis has 4 or more evenly spaced shifts.
  std::vector<float> FringeResidual[2];
  std::vector<float> Texture;       ///< the white or texture image, else the fringes' crest (mean + amplitude)
  bool Relative[2] = { false, false }; ///< spatially unwrapped: up to a whole number of periods
  /// Of a relative axis: each valid pixel's unwrapped region (1 the
  /// largest, 2 the next, ...; 0 invalid), each region at one unknown offset
  /// (a whole number of the coarsest period). Empty for absolute axes.
  std::vector<std::int32_t> Region[2];
  /// Of a relative axis: the period the regions' offsets are whole numbers of.
  double RelativePeriod[2] = { 0.0, 0.0 };
  /// The share of the axis's otherwise valid pixels whose fringe sets
  /// disagreed (DecodeOptions::MaximumSetDisagreement), made invalid.
  double Disagreeing[2] = { 0.0, 0.0 };
  /// The modulation threshold the axis was decoded with (the images' units).
  double ModulationThreshold[2] = { 0.0, 0.0 };
};

/**
 * The automatic modulation threshold: the fringe amplitude of pixels the
 * projector does not light (background, shadows) is camera noise, a mode
 * near zero apart from the lit skin's. Otsu's threshold splits the histogram
 * of `modulation` over the `valid` pixels (in `greyLevel` units, 0.25-level
 * bins up to 64 levels); where the two classes are apart (the lower holding
 * 2-98 % of the pixels, the upper's mean over 4 times the lower's), the
 * threshold is the noise's tail: its amplitude is Rayleigh-distributed, the
 * scale s the lower class's fullest bin, and 1 - 1e-4 of it lies below
 * 4.29 s; never above Otsu's (so dim lit skin stays). Returns it in the
 * images' units, or 0 where the histogram shows no unlit pixels.
 */
ARTICULATEACQUISITION_EXPORT double NoiseModulationThreshold(
  const std::vector<float>& modulation, const std::vector<std::uint8_t>& valid, double greyLevel);

/**
 * Makes a relative axis absolute from one known point, the cue a scanner
 * without code needs (a marker, a point of known depth): the pixel `pixel`
 * (row-major index, VTK order) shows projector coordinate `coordinate` along
 * `axis`. Its region is shifted by the whole number of periods that brings
 * the pixel nearest there; every other region, whose offset nothing tells,
 * becomes invalid. Returns the share of the valid pixels kept (the region's);
 * throws std::invalid_argument where the axis is not relative or the pixel is
 * not valid.
 */
ARTICULATEACQUISITION_EXPORT double ResolveRelativeAxis(DecodedStack& stack, int axis, std::size_t pixel, double coordinate);

/// Of a relative axis: the share of its valid pixels in the largest region (1 for an absolute axis).
ARTICULATEACQUISITION_EXPORT double LargestRegionShare(const DecodedStack& stack, int axis);

/**
 * Decodes a stack: images[i] (Width x Height grey values) is the i-th image of
 * the description. Throws std::runtime_error when the description cannot be
 * decoded (an axis with Gray code but no fringe set of the cell's period, an
 * N-step set with fewer than 3 images, a Gray bit given only as its inverse).
 */
ARTICULATEACQUISITION_EXPORT DecodedStack DecodeStack(const PatternDescription& description,
  const std::vector<std::vector<float>>& images, int width, int height, const DecodeOptions& options = {});
/**
 * Decodes one frame of a sequence by tracking (see above): `images` are the
 * frame's images of the description `d` (SelectFrame), `previous` the frame
 * before, decoded. Axes that `d` codes absolutely are decoded as by
 * DecodeStack. Throws std::runtime_error where an axis of `d` has neither code
 * nor a previous frame coding it.
 */
ARTICULATEACQUISITION_EXPORT DecodedStack TrackStack(const PatternDescription& d,
  const std::vector<std::vector<float>>& images, int width, int height, const DecodedStack& previous,
  const DecodeOptions& options = {});

/**
 * The scanner's geometry for triangulation (calibration.json): a pinhole
 * camera, and the projector as an inverse camera of which only the coordinate
 * along the coded axis is known (thesis 3.1; Eq. 3.1 is the case of parallel
 * axes and a pure baseline). X_projector = R X_camera + t, mm.
 */
struct ARTICULATEACQUISITION_EXPORT TriangulationGeometry
{
  double CameraF[2] = { 800, 800 }, CameraC[2] = { 319.5, 239.5 };
  /// Lens distortion k1, k2, p1, p2, k3 (OpenCV's model); zeros: none.
  double CameraDistortion[5] = { 0, 0, 0, 0, 0 };
  double ProjectorF[2] = { 1400, 1400 }, ProjectorC[2] = { 511.5, 383.5 };
  int CodedAxis = 0; ///< 0: projector columns (x) coded, 1: rows (y)
  double R[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
  double T[3] = { -200, 0, 0 };
};

/**
 * The camera-frame point (mm) seen at camera image coordinates (u, v) (as the
 * distorted lens images them: undistorted first) whose
 * projector coordinate along the coded axis is `projector`: the camera ray
 * cut by the projector's plane of that column (or row). False where the ray
 * runs parallel to that plane or the point would lie behind either device.
 */
ARTICULATEACQUISITION_EXPORT bool TriangulatePixel(
  const TriangulationGeometry& g, double u, double v, double projector, double point[3]);

/// Throws std::runtime_error when the geometry cannot triangulate (a
/// projector on the camera's centre along the coded axis, focal lengths <= 0).
ARTICULATEACQUISITION_EXPORT void CheckTriangulationGeometry(const TriangulationGeometry& g);
} // namespace articulate

#endif
