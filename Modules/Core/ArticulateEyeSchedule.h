/**
 * @file ArticulateEyeSchedule.h
 * @brief When a face blinks and where it looks: blink starts, the lid's closure over a blink, gaze keyframes and saccades.
 *
 * One blink model for the virtual actor (Simulation: the recorded truth) and
 * for synthesized faces (thesis 12.2's "eye candies"): blinks start as a
 * Poisson process (people blink about 15 times a minute); a blink closes the
 * lid in 80 ms, holds it 50 ms and opens it in 150 ms. Gaze is a keyframed
 * curve of two angles in degrees (x to the face's left, y up), linear between
 * keyframes, held beyond them; a saccade is two keyframes a main-sequence
 * duration apart (about 2 ms a degree plus 25 ms: Bahill et al. 1975), and a
 * default schedule fixates for 0.6-2.4 s, a saccade within a few degrees of
 * the centre, every other one back to it. Not wrapped: a plain C++ helper.
 */
#ifndef ArticulateEyeSchedule_h
#define ArticulateEyeSchedule_h

#include "ArticulateCoreModule.h" // For export macro

#include <string> // For std::string
#include <vector> // For std::vector

namespace articulate
{
/// The length of a blink, s: closed in 80 ms, shut 50 ms, open in 150 ms.
constexpr double BlinkDuration = 0.28;

/**
 * Blinks of a sequence: start times drawn as a Poisson process of `perMinute`
 * blinks a minute (people blink about 15 times a minute), seeded; a blink
 * starts no sooner than BlinkDuration after the last.
 */
ARTICULATECORE_EXPORT std::vector<double> DrawBlinks(double duration, double perMinute, unsigned seed);

/// Lid closure at t (0 open, 1 shut) of the blinks starting at `blinks`.
ARTICULATECORE_EXPORT double EyelidClosureAt(double t, const std::vector<double>& blinks);

/// A gaze keyframe: the eyes' angles at a time, degrees (x to the face's left, y up).
struct ARTICULATECORE_EXPORT GazeKeyframe
{
  double Time = 0.0;
  double X = 0.0;
  double Y = 0.0;
};

/// The gaze at t from keyframes in time order: linear between them, held beyond; straight ahead without any.
ARTICULATECORE_EXPORT GazeKeyframe GazeAt(const std::vector<GazeKeyframe>& keyframes, double t);

/// How long a saccade of that many degrees takes, s (main sequence).
ARTICULATECORE_EXPORT double SaccadeDuration(double degrees);

/**
 * A default gaze over [0, duration]: fixations of 0.6-2.4 s, saccades to
 * within `range` degrees of straight ahead (half of it vertically), every
 * other one back to the centre; seeded. Keyframes in time order.
 */
ARTICULATECORE_EXPORT std::vector<GazeKeyframe> DrawSaccades(double duration, double range, unsigned seed);

/// The eyes of an animation: blink starts (s) and gaze keyframes in time order.
struct ARTICULATECORE_EXPORT EyeKeyframes
{
  std::vector<double> Blinks;
  std::vector<GazeKeyframe> Gaze;
};

/**
 * `eyes.tsv`: a header `Kind\tTime\tX\tY`, then a row per blink (`blink`,
 * its start, X and Y empty) and per gaze keyframe (`gaze`, time, degrees).
 * The writer throws std::runtime_error when the file cannot be written; the
 * reader "FILE:LINE: reason" for a row it cannot read, and puts the gaze in
 * time order.
 */
ARTICULATECORE_EXPORT void WriteEyeKeyframes(const EyeKeyframes& eyes, const std::string& fileName);
ARTICULATECORE_EXPORT EyeKeyframes ReadEyeKeyframes(const std::string& fileName);
} // namespace articulate

#endif
