#include "ScannerCalibrationFit.h"

#include "StructuredLightDecoding.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace articulate
{
namespace
{
// cornerSubPix: a window of 11 x 11 pixels, to a hundredth of a pixel.
constexpr int SubPixelRadius = 5;
constexpr double SubPixelEpsilon = 0.01;
constexpr int SubPixelIterations = 40;
// Decoded pixels a window needs for its homography, and RANSAC's tolerance (projector pixels).
constexpr int MinimumWindowPixels = 30;
constexpr double HomographyTolerance = 1.0;
// The least views a calibration takes.
constexpr std::size_t MinimumViews = 3;

std::vector<cv::Point3f> BoardPoints(const CalibrationFitOptions& o)
{
  std::vector<cv::Point3f> points;
  for (int r = 0; r < o.BoardRows; ++r)
  {
    for (int c = 0; c < o.BoardColumns; ++c)
    {
      points.emplace_back(static_cast<float>(c * o.Square), static_cast<float>(r * o.Square), 0.0f);
    }
  }
  return points;
}

std::vector<cv::Point2f> ToCv(const std::vector<std::array<double, 2>>& points)
{
  std::vector<cv::Point2f> out;
  for (const auto& p : points)
  {
    out.emplace_back(static_cast<float>(p[0]), static_cast<float>(p[1]));
  }
  return out;
}
} // namespace

BoardView FindBoard(const std::vector<float>& texture, int width, int height, const DecodedStack& decoded,
  const CalibrationFitOptions& o)
{
  if (!decoded.HasAxis[0] || !decoded.HasAxis[1])
  {
    throw std::runtime_error("the capture codes only one projector axis; calibration needs columns and rows");
  }
  // The texture as an 8-bit image, row 0 at the top.
  float high = 1.0f;
  for (float v : texture)
  {
    high = std::max(high, v);
  }
  cv::Mat image(height, width, CV_8U);
  for (int row = 0; row < height; ++row)
  {
    for (int i = 0; i < width; ++i)
    {
      const float v = texture[static_cast<std::size_t>(height - 1 - row) * width + i];
      image.at<unsigned char>(row, i) = static_cast<unsigned char>(std::lround(std::min(255.0f, 255.0f * v / high)));
    }
  }
  std::vector<cv::Point2f> corners;
  const cv::Size board(o.BoardColumns, o.BoardRows);
  if (!cv::findChessboardCorners(image, board, corners, cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE))
  {
    throw std::runtime_error("no board of " + std::to_string(o.BoardColumns) + " x " + std::to_string(o.BoardRows) +
      " inner corners in the texture");
  }
  cv::cornerSubPix(image, corners, cv::Size(SubPixelRadius, SubPixelRadius), cv::Size(-1, -1),
    cv::TermCriteria(cv::TermCriteria::EPS | cv::TermCriteria::COUNT, SubPixelIterations, SubPixelEpsilon));
  BoardView view;
  int decodedCorners = 0;
  for (const cv::Point2f& corner : corners)
  {
    // The decoded pixels around the corner and their projector points.
    std::vector<cv::Point2f> cameraPixels, projectorPixels;
    const int ci = static_cast<int>(std::lround(corner.x)), cr = static_cast<int>(std::lround(corner.y));
    for (int row = std::max(0, cr - o.WindowRadius); row <= std::min(height - 1, cr + o.WindowRadius); ++row)
    {
      for (int i = std::max(0, ci - o.WindowRadius); i <= std::min(width - 1, ci + o.WindowRadius); ++i)
      {
        const std::size_t k = static_cast<std::size_t>(height - 1 - row) * width + i;
        if (decoded.Valid[0][k] && decoded.Valid[1][k])
        {
          cameraPixels.emplace_back(static_cast<float>(i), static_cast<float>(row));
          projectorPixels.emplace_back(decoded.Coordinate[0][k], decoded.Coordinate[1][k]);
        }
      }
    }
    if (static_cast<int>(cameraPixels.size()) < MinimumWindowPixels)
    {
      continue;
    }
    const cv::Mat h = cv::findHomography(cameraPixels, projectorPixels, cv::RANSAC, HomographyTolerance);
    if (h.empty())
    {
      continue;
    }
    std::vector<cv::Point2f> mapped;
    cv::perspectiveTransform(std::vector<cv::Point2f>{ corner }, mapped, h);
    view.Camera.push_back({ corner.x, corner.y });
    view.Projector.push_back({ mapped[0].x, mapped[0].y });
    ++decodedCorners;
  }
  if (decodedCorners != static_cast<int>(corners.size()))
  {
    throw std::runtime_error("only " + std::to_string(decodedCorners) + " of the " + std::to_string(corners.size()) +
      " corners decode (the board in a shadow, or out of the projector?)");
  }
  return view;
}

CalibrationFitResult FitScannerCalibration(const std::vector<BoardView>& views, int cameraWidth, int cameraHeight,
  int projectorWidth, int projectorHeight, const CalibrationFitOptions& o)
{
  if (views.size() < MinimumViews)
  {
    throw std::invalid_argument("calibration needs the board in at least " + std::to_string(MinimumViews) +
      " captures, " + std::to_string(views.size()) + " found it");
  }
  const std::vector<cv::Point3f> board = BoardPoints(o);
  std::vector<std::vector<cv::Point3f>> objects(views.size(), board);
  std::vector<std::vector<cv::Point2f>> cameraPoints, projectorPoints;
  for (const BoardView& v : views)
  {
    cameraPoints.push_back(ToCv(v.Camera));
    projectorPoints.push_back(ToCv(v.Projector));
  }
  cv::Mat cameraMatrix, cameraDistortion, projectorMatrix, projectorDistortion;
  std::vector<cv::Mat> rotations, translations;
  CalibrationFitResult r;
  std::vector<double> deviations, errors;
  r.CameraRMS = cv::calibrateCamera(objects, cameraPoints, cv::Size(cameraWidth, cameraHeight), cameraMatrix,
    cameraDistortion, rotations, translations, deviations, deviations, errors);
  r.ViewCameraRMS = errors;
  // The projector: a pinhole without distortion, as calibration.json holds it.
  r.ProjectorRMS = cv::calibrateCamera(objects, projectorPoints, cv::Size(projectorWidth, projectorHeight),
    projectorMatrix, projectorDistortion, rotations, translations, deviations, deviations, errors,
    cv::CALIB_ZERO_TANGENT_DIST | cv::CALIB_FIX_K1 | cv::CALIB_FIX_K2 | cv::CALIB_FIX_K3);
  r.ViewProjectorRMS = errors;
  cv::Mat rotation, translation, essential, fundamental;
  r.StereoRMS = cv::stereoCalibrate(objects, cameraPoints, projectorPoints, cameraMatrix, cameraDistortion,
    projectorMatrix, projectorDistortion, cv::Size(cameraWidth, cameraHeight), rotation, translation, essential,
    fundamental, cv::CALIB_FIX_INTRINSIC);
  r.CameraF[0] = cameraMatrix.at<double>(0, 0);
  r.CameraF[1] = cameraMatrix.at<double>(1, 1);
  r.CameraC[0] = cameraMatrix.at<double>(0, 2);
  r.CameraC[1] = cameraMatrix.at<double>(1, 2);
  for (int i = 0; i < 5; ++i)
  {
    r.CameraDistortion[i] = cameraDistortion.at<double>(0, i);
  }
  r.ProjectorF[0] = projectorMatrix.at<double>(0, 0);
  r.ProjectorF[1] = projectorMatrix.at<double>(1, 1);
  r.ProjectorC[0] = projectorMatrix.at<double>(0, 2);
  r.ProjectorC[1] = projectorMatrix.at<double>(1, 2);
  for (int i = 0; i < 9; ++i)
  {
    r.R[i] = rotation.at<double>(i / 3, i % 3);
  }
  for (int i = 0; i < 3; ++i)
  {
    r.T[i] = translation.at<double>(i, 0);
  }
  return r;
}
} // namespace articulate
