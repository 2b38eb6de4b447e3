/**
 * @file ArticulateSmoothstep.h
 * @brief The smoothstep 3t^2 - 2t^3 of t clamped to [0, 1]: a blend whose slope is 0 at both ends.
 *
 * Shared by the simulator's rig and identity warp and by head completion's
 * seam. Header-only.
 */
#ifndef ArticulateSmoothstep_h
#define ArticulateSmoothstep_h

#include <algorithm> // For std::min, std::max

namespace articulate
{
inline double Smoothstep(double t)
{
  t = std::min(1.0, std::max(0.0, t));
  return t * t * (3 - 2 * t);
}
} // namespace articulate

#endif
