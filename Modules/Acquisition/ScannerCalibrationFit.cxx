#include "ScannerCalibrationFit.h"

#include "StructuredLightDecoding.h"

#include <opencv2/aruco/charuco.hpp>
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

// A ChArUco board's markers: three quarters of a square unless set.
constexpr double DefaultMarkerShare = 0.75;

cv::Ptr<cv::aruco::Dictionary> DictionaryOf(const std::string& name)
{
  if (name == "ARUCO_ORIGINAL")
  {
    return cv::aruco::getPredefinedDictionary(cv::aruco::DICT_ARUCO_ORIGINAL);
  }
  // DICT_4X4_50 ... DICT_7X7_1000: four sizes of each of four bit grids, in order.
  const int bits = name.size() > 3 && name[1] == 'X' && name[0] == name[2] ? name[0] - '0' : 0;
  const std::string count = bits ? name.substr(name.find('_') == std::string::npos ? name.size() : name.find('_') + 1) : "";
  const std::vector<std::string> counts{ "50", "100", "250", "1000" };
  const auto at = std::find(counts.begin(), counts.end(), count);
  if (bits < 4 || bits > 7 || name.compare(3, 1, "_") != 0 || at == counts.end())
  {
    throw std::invalid_argument("ArUco dictionary '" + name + "' is not 4X4_50 ... 7X7_1000 or ARUCO_ORIGINAL");
  }
  return cv::aruco::getPredefinedDictionary(
    static_cast<cv::aruco::PREDEFINED_DICTIONARY_NAME>(4 * (bits - 4) + static_cast<int>(at - counts.begin())));
}

cv::Ptr<cv::aruco::CharucoBoard> CharucoBoardOf(const CalibrationFitOptions& o)
{
  const cv::Ptr<cv::aruco::Dictionary> dictionary = DictionaryOf(o.Dictionary);
  const int markers = (o.BoardColumns + 1) * (o.BoardRows + 1) / 2;
  if (dictionary->bytesList.rows < markers)
  {
    throw std::invalid_argument("ArUco dictionary " + o.Dictionary + " has " + std::to_string(dictionary->bytesList.rows) +
      " markers; a board of " + std::to_string(o.BoardColumns) + " x " + std::to_string(o.BoardRows) +
      " inner corners needs " + std::to_string(markers));
  }
  const double marker = o.MarkerSize > 0 ? o.MarkerSize : DefaultMarkerShare * o.Square;
  return cv::aruco::CharucoBoard::create(o.BoardColumns + 1, o.BoardRows + 1, static_cast<float>(o.Square),
    static_cast<float>(marker), dictionary);
}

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

void CheckCalibrationBoard(const CalibrationFitOptions& o)
{
  if (o.BoardColumns < 2 || o.BoardRows < 2 || !(o.Square > 0))
  {
    throw std::invalid_argument("a board needs 2 x 2 inner corners or more and squares of some size");
  }
  if (o.Board == CalibrationBoard::Charuco)
  {
    if (o.MarkerSize >= o.Square)
    {
      throw std::invalid_argument("ChArUco markers of " + std::to_string(o.MarkerSize) + " mm do not fit in squares of " +
        std::to_string(o.Square) + " mm");
    }
    CharucoBoardOf(o);
  }
}

std::vector<unsigned char> DrawCalibrationBoard(
  const CalibrationFitOptions& options, double pixelsPerMillimetre, int& width, int& height)
{
  CheckCalibrationBoard(options);
  width = static_cast<int>(std::lround((options.BoardColumns + 1) * options.Square * pixelsPerMillimetre));
  height = static_cast<int>(std::lround((options.BoardRows + 1) * options.Square * pixelsPerMillimetre));
  if (options.Board == CalibrationBoard::Charuco)
  {
    cv::Mat image;
    CharucoBoardOf(options)->draw(cv::Size(width, height), image, 0, 1);
    return std::vector<unsigned char>(image.begin<unsigned char>(), image.end<unsigned char>());
  }
  std::vector<unsigned char> image(static_cast<std::size_t>(width) * height);
  for (int row = 0; row < height; ++row)
  {
    for (int i = 0; i < width; ++i)
    {
      const long long x = static_cast<long long>(std::floor(i / (options.Square * pixelsPerMillimetre)));
      const long long y = static_cast<long long>(std::floor(row / (options.Square * pixelsPerMillimetre)));
      image[static_cast<std::size_t>(row) * width + i] = (x + y) % 2 == 0 ? 0 : 255;
    }
  }
  return image;
}

namespace
{
// The texture as an 8-bit image, row 0 at the top.
cv::Mat ImageOf(const std::vector<float>& texture, int width, int height)
{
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
  return image;
}

// A chessboard's inner corners, all of them in row order (ids 0, 1, ...).
void FindChessboard(const cv::Mat& image, const CalibrationFitOptions& o, std::vector<cv::Point2f>& corners, std::vector<int>& ids)
{
  if (!cv::findChessboardCorners(image, cv::Size(o.BoardColumns, o.BoardRows), corners,
        cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE))
  {
    throw std::runtime_error("no board of " + std::to_string(o.BoardColumns) + " x " + std::to_string(o.BoardRows) +
      " inner corners in the texture");
  }
  cv::cornerSubPix(image, corners, cv::Size(SubPixelRadius, SubPixelRadius), cv::Size(-1, -1),
    cv::TermCriteria(cv::TermCriteria::EPS | cv::TermCriteria::COUNT, SubPixelIterations, SubPixelEpsilon));
  ids.resize(corners.size());
  for (std::size_t i = 0; i < ids.size(); ++i)
  {
    ids[i] = static_cast<int>(i);
  }
}

// A ChArUco board's corners that its markers locate, with their ids.
void FindCharucoBoard(const cv::Mat& image, const CalibrationFitOptions& o, std::vector<cv::Point2f>& corners, std::vector<int>& ids)
{
  const cv::Ptr<cv::aruco::CharucoBoard> board = CharucoBoardOf(o);
  std::vector<std::vector<cv::Point2f>> markers;
  std::vector<int> markerIds;
  cv::aruco::detectMarkers(image, board->dictionary, markers, markerIds);
  const int found = markerIds.empty() ? 0
                                      : cv::aruco::interpolateCornersCharuco(markers, markerIds, image, board, corners, ids);
  if (found < o.MinimumCharucoCorners)
  {
    throw std::runtime_error("no ChArUco board of " + std::to_string(o.BoardColumns) + " x " + std::to_string(o.BoardRows) +
      " inner corners (dictionary " + o.Dictionary + ") in the texture: " + std::to_string(markerIds.size()) +
      " markers and " + std::to_string(std::max(found, 0)) + " corners found, " + std::to_string(o.MinimumCharucoCorners) +
      " needed");
  }
}
} // namespace

BoardView FindBoard(const std::vector<float>& texture, int width, int height, const DecodedStack& decoded,
  const CalibrationFitOptions& o)
{
  if (!decoded.HasAxis[0] || !decoded.HasAxis[1])
  {
    throw std::runtime_error("the capture codes only one projector axis; calibration needs columns and rows");
  }
  const cv::Mat image = ImageOf(texture, width, height);
  std::vector<cv::Point2f> corners;
  std::vector<int> ids;
  const bool charuco = o.Board == CalibrationBoard::Charuco;
  if (charuco)
  {
    FindCharucoBoard(image, o, corners, ids);
  }
  else
  {
    FindChessboard(image, o, corners, ids);
  }
  BoardView view;
  for (std::size_t c = 0; c < corners.size(); ++c)
  {
    const cv::Point2f& corner = corners[c];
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
    view.Corners.push_back(ids[c]);
  }
  const int decodedCorners = static_cast<int>(view.Camera.size());
  if (charuco ? decodedCorners < o.MinimumCharucoCorners : decodedCorners != static_cast<int>(corners.size()))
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
  // The board's corners: a chessboard's by row, a ChArUco board's as OpenCV places them (by id).
  std::vector<cv::Point3f> board = BoardPoints(o);
  if (o.Board == CalibrationBoard::Charuco)
  {
    board = CharucoBoardOf(o)->chessboardCorners;
  }
  std::vector<std::vector<cv::Point3f>> objects;
  std::vector<std::vector<cv::Point2f>> cameraPoints, projectorPoints;
  for (const BoardView& v : views)
  {
    objects.emplace_back();
    for (std::size_t i = 0; i < v.Camera.size(); ++i)
    {
      const std::size_t id = v.Corners.empty() ? i : static_cast<std::size_t>(v.Corners[i]);
      if (id >= board.size())
      {
        throw std::invalid_argument(v.Name + ": corner " + std::to_string(id) + " is not one of the board's " +
          std::to_string(board.size()));
      }
      objects.back().push_back(board[id]);
    }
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
