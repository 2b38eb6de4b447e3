/**
 * @file ArticulateArrayNames.h
 * @brief The names every Articulate module agrees on (DESIGN.md section 3).
 *
 * Arrays are found by these names, never by position, so that a scan frame
 * written by one stage is read by the next one (and shown by ParaView) without
 * any mapping. Frame rates are those of the thesis's recording set-up.
 */
#ifndef ArticulateArrayNames_h
#define ArticulateArrayNames_h

namespace articulate
{
namespace names
{
// Scan frame (vtkImageData, one pixel per camera pixel).
/// Grey value of the camera image without pattern (unsigned char or float).
constexpr const char* Texture = "Texture";
/// 1 where the pixel carries a depth estimate, 0 where not. The thesis's
/// scanner stores the inverse (0 = valid); readers convert.
constexpr const char* Valid = "Valid";
/// 3-component float, the point (x, y, z) of the pixel in millimetres.
constexpr const char* Coordinates = "Coordinates";
/// Absolute (or wrapped) projector phase from the decoder, radians.
constexpr const char* Phase = "Phase";
/// Fringe modulation (amplitude of the sinusoid) from the decoder.
constexpr const char* Modulation = "Modulation";
/// The fringe images' departure from a sinusoid from the decoder: the second
/// harmonic's amplitude over the fringe's (largest of the axes; sets of 4 or
/// more evenly spaced shifts only). A few hundredths where the surface holds
/// still under the pixel, more where it changes between the images.
constexpr const char* FringeResidual = "FringeResidual";
/// Decoded projector column and row (projector pixels, float) of the pixel.
constexpr const char* ProjectorX = "ProjectorX";
constexpr const char* ProjectorY = "ProjectorY";
/// Integer marker id per pixel, 0 where no marker.
constexpr const char* Marker = "Marker";
// Truth arrays of simulated data.
constexpr const char* TrueCoordinates = "TrueCoordinates";
constexpr const char* TrueCorrespondence = "TrueCorrespondence";
/// The face region of each pixel (simulated truth: skin, lips, ..., teeth, tongue, cavity).
constexpr const char* TrueRegion = "TrueRegion";
/// 1 where the projector's light does not reach the pixel (simulated truth).
constexpr const char* Shadow = "Shadow";
// Field data.
/// Why a frame of a sequence could not be made (a string; the frame is empty).
constexpr const char* DropReason = "DropReason";
/// How long after the frame's time (the middle of its fringe images, when
/// its geometry was seen) its texture was taken, in frames (a double; absent:
/// at the frame's time). The thesis's schedule takes it from the fifth image
/// of each cycle: 0.5.
constexpr const char* TextureDelay = "TextureDelay";
/// A simulated person's face shape (FaceShape.h JSON) and landmark map (JSON).
constexpr const char* FaceShape = "FaceShape";
constexpr const char* LandmarkMap = "LandmarkMap";

// Cylindrical map over (phi, h), Eqs. 8.1-8.2.
/// r = sqrt(x^2 + y^2) around the head's vertical axis (Eq. 8.1).
constexpr const char* Radius = "Radius";
/// Field data of a map: the cylinder's axis (a point, a direction), the
/// angle range (radians) and the height range (mm) its cells span.
constexpr const char* AxisOrigin = "AxisOrigin";
constexpr const char* AxisDirection = "AxisDirection";
constexpr const char* PhiRange = "PhiRange";
constexpr const char* HeightRange = "HeightRange";

// Rigid alignment (thesis 8.1.1), field data of an aligned frame.
/// RMS of the rigid markers after the alignment, mm.
constexpr const char* AlignmentResidual = "AlignmentResidual";

// Registration (thesis 8.2-8.3), field data of a registered frame.
/// Share of the reference's vertices found in the frame.
constexpr const char* ValidFraction = "ValidFraction";
/// 1 where the frame's registration is not to be trusted.
constexpr const char* Flagged = "Flagged";
/// Why a frame could not be aligned or mapped (a string array).
constexpr const char* RegistrationProblem = "RegistrationProblem";

// Flow field: 2-component float (du, dv) in pixels.
constexpr const char* Flow = "Flow";

// Morphable model (.vtp of the mean mesh).
constexpr const char* MeanTexture = "MeanTexture";
constexpr const char* Region = "Region";
/// Prefix of the component arrays: PC01, PC02, ...
constexpr const char* ComponentPrefix = "PC";
/// The eyelid motion (EyelidMotion.h): the shut lid's displacement and
/// texture change per vertex, the order the lid covers the opening in (-1
/// outside it), and field data: the recorded blinks it is the mean of.
constexpr const char* EyelidDisplacement = "EyelidDisplacement";
constexpr const char* EyelidTextureChange = "EyelidTextureChange";
constexpr const char* EyelidOrder = "EyelidOrder";
constexpr const char* EyelidBlinks = "EyelidBlinks";

// Phoneme segment table (vtkTable), times in seconds.
constexpr const char* Start = "Start";
constexpr const char* End = "End";
/// A mouth cue's shape (Rhubarb Lip Sync's A-H, X).
constexpr const char* MouthShape = "Shape";
constexpr const char* Phoneme = "Phoneme";
/// Optional, in [0, 1] where the aligner gives one.
constexpr const char* Confidence = "Confidence";

// Coefficient table (vtkTable, one row per frame).
constexpr const char* Sequence = "Sequence";
constexpr const char* Frame = "Frame";
constexpr const char* Time = "Time";
constexpr const char* IsViseme = "IsViseme";
/// Prefix of the coefficient columns: a1, a2, ...
constexpr const char* CoefficientPrefix = "a";
/// Written by the model's projection: 1 for frames in the speech span.
constexpr const char* Kept = "Kept";

// Analysis tables (thesis chapter 10; vtkTable, one row per frame or phoneme).
/// Prefix of the denoised lip coordinates: Lip1, Lip2, ... (10.1.1).
constexpr const char* LipPrefix = "Lip";
/// Prefix of the LLE coordinates, numbered with 2 digits as the model's
/// components: LLE01, LLE02, ... (6.3).
constexpr const char* EmbeddingPrefix = "LLE";
constexpr int EmbeddingDigits = 2;
/// Homogeneous subsampling (10.1.2): 1 where the frame was kept, the row of
/// the kept frame its label went to, and the labels a kept frame holds.
constexpr const char* Retained = "Retained";
constexpr const char* Representative = "Representative";
constexpr const char* Labels = "Labels";
/// The star (10.2): each frame's closest branch (1-based; 0 none) and its
/// position there (0 at the origin, 1 at the tip).
constexpr const char* Branch = "Branch";
constexpr const char* BranchPosition = "BranchPosition";
/// A phoneme's viseme code (Table 10.1), e.g. "2113".
constexpr const char* Code = "Code";
} // namespace names

namespace rates
{
/// Scan frames per second of the thesis's scanner (section 7.1).
constexpr double ScanFrameRate = 40.0;
/// Camera images per second: 5 images (4 sinusoids + texture) per scan frame.
constexpr double CameraFrameRate = 200.0;
/// Camera images per scan frame in the tracking cycle (section 3.2).
constexpr int ImagesPerScanFrame = 5;
/// Frames per second of speech recognizer segment times (10 ms, section 8.4.2).
constexpr double RecognizerFrameRate = 100.0;
/// Sample rate the recognizer's acoustic model wants.
constexpr double RecognizerSampleRate = 16000.0;
/// The scanner's start/end beep (thesis section 7.1: "a high pitched beep"):
/// a sine of this frequency and duration with raised-cosine ramps. The
/// simulator and the capture tool play it; beep synchronization finds it.
constexpr double BeepFrequency = 2000.0;
constexpr double BeepDuration = 0.1;
constexpr double BeepRamp = 0.005;
} // namespace rates

/// Name of the neutral, non-viseme cluster of the substitution graph.
constexpr const char* NeutralClusterName = "PIT";
/// Name of the silence phoneme.
constexpr const char* SilenceName = "SIL";
} // namespace articulate

#endif
