#include "desktop/markers/QrCode.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/objdetect.hpp>
#include <opencv2/wechat_qrcode.hpp>

#include <cmath>

#include "headset/common/Error.h"

namespace plumb {

QrModules encodeQr(const std::string& text) {
  cv::Mat image;
  try {
    cv::QRCodeEncoder::create()->encode(text, image);
  } catch (const cv::Exception& e) {
    throw Error(ErrorCode::InvalidArgument, {}, "cannot encode '" + text + "' as a QR code");
  }
  if (image.empty() || image.rows != image.cols)
    throw Error(ErrorCode::InvalidArgument, {}, "cannot encode '" + text + "' as a QR code");
  // OpenCV draws one pixel per module with a quiet zone around it: find the dark extent.
  int lo = image.rows, hi = -1;
  for (int r = 0; r < image.rows; ++r)
    for (int c = 0; c < image.cols; ++c)
      if (image.at<std::uint8_t>(r, c) < 128) {
        lo = std::min({lo, r, c});
        hi = std::max({hi, r, c});
      }
  QrModules out;
  out.side = hi - lo + 1;
  out.dark.resize(std::size_t(out.side * out.side));
  for (int r = 0; r < out.side; ++r)
    for (int c = 0; c < out.side; ++c)
      out.dark[std::size_t(r * out.side + c)] = image.at<std::uint8_t>(lo + r, lo + c) < 128;
  return out;
}

namespace {

/// A convex quadrangle whose sides are within a factor 3 of each other: a plausible code.
bool plausible(const std::array<cv::Point2f, 4>& q) {
  double shortest = 1e30, longest = 0, turn = 0;
  for (int i = 0; i < 4; ++i) {
    const cv::Point2f a = q[std::size_t(i)], b = q[std::size_t((i + 1) % 4)],
                      c = q[std::size_t((i + 2) % 4)];
    const double side = std::hypot(b.x - a.x, b.y - a.y);
    shortest = std::min(shortest, side);
    longest = std::max(longest, side);
    const double cross = double(b.x - a.x) * (c.y - b.y) - double(b.y - a.y) * (c.x - b.x);
    if (i > 0 && cross * turn <= 0) return false;
    turn = cross;
  }
  return shortest > 8 && longest < 3 * shortest;
}

/// The code inside `quad`, straightened into a square with a white quiet zone around it.
cv::Mat straightened(const cv::Mat& image, const std::array<cv::Point2f, 4>& quad, int side,
                     int margin) {
  const std::vector<cv::Point2f> from(quad.begin(), quad.end());
  const float m = float(margin), s = float(margin + side);
  const std::vector<cv::Point2f> to = {{m, m}, {s, m}, {s, s}, {m, s}};
  cv::Mat out;
  cv::warpPerspective(image, out, cv::getPerspectiveTransform(from, to),
                      cv::Size(side + 2 * margin, side + 2 * margin), cv::INTER_LINEAR,
                      cv::BORDER_CONSTANT, cv::Scalar(255));
  // What lies outside the quad is the quiet zone, whatever the wall shows there.
  cv::Mat zone(out.size(), CV_8UC1, cv::Scalar(255));
  out(cv::Rect(margin, margin, side, side)).copyTo(zone(cv::Rect(margin, margin, side, side)));
  return zone;
}

/// The straightened code's corner without a finder pattern (0 top-left, 1 top-right,
/// 2 bottom-right, 3 bottom-left): the one whose finder-centre area is the lightest.
int cornerWithoutFinder(const cv::Mat& code, int side, int margin) {
  double lightest = -1;
  int corner = 2;
  for (int k = 0; k < 4; ++k) {
    const bool right = k == 1 || k == 2, bottom = k == 2 || k == 3;
    const int a = int(0.10 * side), b = int(0.16 * side);
    const int x0 = margin + (right ? side - b : a), y0 = margin + (bottom ? side - b : a);
    const double light = cv::mean(code(cv::Rect(x0, y0, b - a, b - a)))[0];
    if (light > lightest) {
      lightest = light;
      corner = k;
    }
  }
  return corner;
}

}  // namespace

std::vector<FoundQr> detectQrCodes(const GreyImage& image) {
  if (image.width <= 0 || image.height <= 0 ||
      image.pixels.size() != std::size_t(image.width) * std::size_t(image.height))
    throw Error(ErrorCode::InvalidArgument, {}, "not a grey image");
  const cv::Mat mat(image.height, image.width, CV_8UC1,
                    const_cast<std::uint8_t*>(image.pixels.data()));
  // QRCodeDetector finds the codes' corners (what PnP needs). Debian builds OpenCV without its
  // decoder (quirc), so each code found is straightened and read by OpenCV's WeChat decoder.
  // The detector looks for the finder patterns' 1:1:3:1:1 runs: a small code (a few pixels
  // per module) is found in the image enlarged, and a code seen from the side (squeezed
  // across) in the image stretched across. What is found there is mapped back.
  std::vector<std::array<cv::Point2f, 4>> quads;
  cv::QRCodeDetector detector;
  const std::array<std::pair<float, float>, 5> scales = {
      {{1.0f, 1.0f}, {2.0f, 2.0f}, {1.6f, 1.0f}, {2.2f, 1.0f}, {3.2f, 2.0f}}};
  constexpr double kLargestScaledPixels = 6e6;  // enlarging a large image finds nothing more
  for (const auto& [across, down] : scales) {
    if ((across != 1.0f || down != 1.0f) &&
        double(mat.cols) * across * mat.rows * down > kLargestScaledPixels)
      continue;
    cv::Mat view = mat;
    if (across != 1.0f || down != 1.0f)
      cv::resize(mat, view, cv::Size(), across, down, cv::INTER_LINEAR);
    const auto back = [&](const cv::Point2f& p) {
      return cv::Point2f((p.x + 0.5f) / across - 0.5f, (p.y + 0.5f) / down - 0.5f);
    };
    std::vector<cv::Point2f> points;
    if (detector.detectMulti(view, points))
      for (std::size_t q = 0; q + 3 < points.size(); q += 4)
        quads.push_back(
            {back(points[q]), back(points[q + 1]), back(points[q + 2]), back(points[q + 3])});
    points.clear();
    if (detector.detect(view, points) && points.size() == 4)
      quads.push_back({back(points[0]), back(points[1]), back(points[2]), back(points[3])});
  }
  cv::wechat_qrcode::WeChatQRCode decoder;
  std::vector<FoundQr> out;
  constexpr int kSide = 240, kMargin = 48;
  for (const auto& quad : quads) {
    if (!plausible(quad)) continue;
    cv::Point2f centre = (quad[0] + quad[1] + quad[2] + quad[3]) / 4;
    bool seen = false;
    for (const FoundQr& f : out) {
      const Eigen::Vector2d c = (f.corners[0] + f.corners[1] + f.corners[2] + f.corners[3]) / 4;
      seen |= std::hypot(c.x() - centre.x, c.y() - centre.y) <
              0.25 * (f.corners[1] - f.corners[0]).norm();
    }
    if (seen) continue;
    const cv::Mat code = straightened(mat, quad, kSide, kMargin);
    const std::vector<std::string> texts = decoder.detectAndDecode(code);
    if (texts.empty() || texts.front().empty()) continue;
    // Start the corners at the code's own top-left (the corner diagonal to the one without
    // a finder pattern).
    const int start = (cornerWithoutFinder(code, kSide, kMargin) + 2) % 4;
    FoundQr found;
    found.text = texts.front();
    for (int c = 0; c < 4; ++c) {
      const cv::Point2f& p = quad[std::size_t((start + c) % 4)];
      found.corners[std::size_t(c)] = Eigen::Vector2d(p.x, p.y);
    }
    out.push_back(found);
  }
  return out;
}

namespace {

Eigen::Matrix4d toMatrix(const cv::Vec3d& rvec, const cv::Vec3d& tvec) {
  cv::Matx33d r;
  cv::Rodrigues(rvec, r);
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) m(i, j) = r(i, j);
    m(i, 3) = tvec[i];
  }
  return m;
}

/// Points of the code's own pattern that are sharp corners in the image, in module units of
/// the code frame: the outer and inner corners of its three finder patterns.
std::vector<cv::Point2f> finderCorners(int side) {
  std::vector<cv::Point2f> out;
  for (const cv::Point2f& at :
       {cv::Point2f(0, 0), cv::Point2f(float(side - 7), 0), cv::Point2f(0, float(side - 7))})
    for (float inset : {0.0f, 1.0f, 2.0f})  // the dark ring, the light ring, the dark centre
      for (const cv::Point2f& c :
           {cv::Point2f(0, 0), cv::Point2f(1, 0), cv::Point2f(1, 1), cv::Point2f(0, 1)})
        out.push_back(at + cv::Point2f(inset, inset) + c * (7 - 2 * inset));
  return out;
}

}  // namespace

std::optional<Eigen::Matrix4d> codePoseInCamera(const FoundQr& code, double sizeM,
                                                const PinholeCamera& camera,
                                                const GreyImage* image) {
  // IPPE_SQUARE on the four corners: both planar solutions (a square seen nearly face on
  // has two that fit almost equally well).
  const float h = float(sizeM / 2);
  const std::vector<cv::Point3f> square = {{-h, h, 0}, {h, h, 0}, {h, -h, 0}, {-h, -h, 0}};
  std::vector<cv::Point2f> pixels;
  for (const Eigen::Vector2d& c : code.corners) pixels.emplace_back(float(c.x()), float(c.y()));
  const cv::Matx33d k(camera.fx, 0, camera.cx, 0, camera.fy, camera.cy, 0, 0, 1);
  std::vector<cv::Mat> rvecs, tvecs;
  try {
    cv::solvePnPGeneric(square, pixels, k, cv::noArray(), rvecs, tvecs, false,
                        cv::SOLVEPNP_IPPE_SQUARE);
  } catch (const cv::Exception&) {
    return std::nullopt;
  }
  if (rvecs.empty()) return std::nullopt;
  // The HoloLens code frame in the square's: origin at the top-left corner, y down, z into
  // the paper (the square's frame has y up and z out of it).
  Eigen::Matrix4d squareFromCode = Eigen::Matrix4d::Identity();
  squareFromCode.topLeftCorner<3, 3>() = Eigen::Vector3d(1, -1, -1).asDiagonal();
  squareFromCode.topRightCorner<3, 1>() = Eigen::Vector3d(-sizeM / 2, sizeM / 2, 0);
  std::vector<Eigen::Matrix4d> solutions;
  for (std::size_t i = 0; i < rvecs.size(); ++i)
    solutions.push_back(toMatrix(cv::Vec3d(rvecs[i]), cv::Vec3d(tvecs[i])) * squareFromCode);
  if (!image || code.text.empty()) return solutions.front();

  // With the image: the finder patterns' corners, predicted from the four corners, located to
  // a fraction of a pixel, and every planar solution refined on all of them; the one that
  // reprojects best wins.
  const int side = encodeQr(code.text).side;
  const double moduleM = sizeM / side;
  const cv::Mat grey(image->height, image->width, CV_8UC1,
                     const_cast<std::uint8_t*>(image->pixels.data()));
  const std::vector<cv::Point2f> codeUnits = {
      {0, 0}, {float(side), 0}, {float(side), float(side)}, {0, float(side)}};
  const cv::Mat homography = cv::getPerspectiveTransform(codeUnits, pixels);
  const std::vector<cv::Point2f> pattern = finderCorners(side);
  std::vector<cv::Point2f> predicted;
  cv::perspectiveTransform(pattern, predicted, homography);
  const double modulePx = cv::norm(pixels[1] - pixels[0]) / side;
  if (modulePx < 2.5) return solutions.front();  // too small to locate corners reliably
  std::vector<cv::Point2f> located = predicted;
  const int window = std::max(2, int(0.4 * modulePx));
  cv::cornerSubPix(grey, located, cv::Size(window, window), cv::Size(-1, -1),
                   cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 30, 0.01));
  std::vector<cv::Point3f> object;
  std::vector<cv::Point2f> observed;
  for (std::size_t i = 0; i < pattern.size(); ++i) {
    if (cv::norm(located[i] - predicted[i]) > 0.5 * modulePx) continue;  // not that corner
    object.emplace_back(float(pattern[i].x * moduleM), float(pattern[i].y * moduleM), 0.0f);
    observed.push_back(located[i]);
  }
  if (object.size() < 8) return solutions.front();
  double bestError = 1e30;
  Eigen::Matrix4d best = solutions.front();
  for (const Eigen::Matrix4d& start : solutions) {
    cv::Matx33d r;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) r(i, j) = start(i, j);
    cv::Vec3d rvec, tvec(start(0, 3), start(1, 3), start(2, 3));
    cv::Rodrigues(r, rvec);
    if (!cv::solvePnP(object, observed, k, cv::noArray(), rvec, tvec, true, cv::SOLVEPNP_ITERATIVE))
      continue;
    std::vector<cv::Point2f> reprojected;
    cv::projectPoints(object, rvec, tvec, k, cv::noArray(), reprojected);
    double error = 0;
    for (std::size_t i = 0; i < observed.size(); ++i)
      error += std::pow(cv::norm(reprojected[i] - observed[i]), 2);
    if (error < bestError) {
      bestError = error;
      best = toMatrix(rvec, tvec);
    }
  }
  return best;
}

}  // namespace plumb
