#include "AbsoluteOrientation.h"

#include <Eigen/Geometry>

#include <cmath>
#include <stdexcept>

namespace articulate
{
Similarity AbsoluteOrientation(const std::vector<std::array<double, 3>>& from,
  const std::vector<std::array<double, 3>>& to, bool withScale)
{
  if (from.size() != to.size() || from.size() < 3)
  {
    throw std::runtime_error("absolute orientation needs 3 or more pairs of points, not " +
      std::to_string(std::min(from.size(), to.size())));
  }
  Eigen::Matrix3Xd a(3, static_cast<Eigen::Index>(from.size())), b(3, static_cast<Eigen::Index>(to.size()));
  for (std::size_t i = 0; i < from.size(); ++i)
  {
    for (int r = 0; r < 3; ++r)
    {
      a(r, static_cast<Eigen::Index>(i)) = from[i][static_cast<std::size_t>(r)];
      b(r, static_cast<Eigen::Index>(i)) = to[i][static_cast<std::size_t>(r)];
    }
  }
  const Eigen::Matrix4d m = Eigen::umeyama(a, b, withScale);
  Similarity s;
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 4; ++c)
    {
      s.Matrix[4 * r + c] = m(r, c);
    }
  }
  s.Scale = std::cbrt(m.topLeftCorner<3, 3>().determinant());
  const Eigen::Matrix3Xd mapped = (m.topLeftCorner<3, 3>() * a).colwise() + m.topRightCorner<3, 1>();
  s.Residual = std::sqrt((mapped - b).colwise().squaredNorm().mean());
  return s;
}
} // namespace articulate
