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
  std::vector<std::array<cv::Point2f, 4>> quads;
  cv::QRCodeDetector detector;
  std::vector<cv::Point2f> points;
  if (detector.detectMulti(mat, points))
    for (std::size_t q = 0; q + 3 < points.size(); q += 4)
      quads.push_back({points[q], points[q + 1], points[q + 2], points[q + 3]});
  points.clear();
  if (detector.detect(mat, points) && points.size() == 4)
    quads.push_back({points[0], points[1], points[2], points[3]});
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

std::optional<Eigen::Matrix4d> codePoseInCamera(const FoundQr& code, double sizeM,
                                                const PinholeCamera& camera) {
  // IPPE_SQUARE's object points: the square centred on its origin, x right, y up.
  const float h = float(sizeM / 2);
  const std::vector<cv::Point3f> object = {{-h, h, 0}, {h, h, 0}, {h, -h, 0}, {-h, -h, 0}};
  std::vector<cv::Point2f> pixels;
  for (const Eigen::Vector2d& c : code.corners) pixels.emplace_back(float(c.x()), float(c.y()));
  const cv::Matx33d k(camera.fx, 0, camera.cx, 0, camera.fy, camera.cy, 0, 0, 1);
  cv::Vec3d rvec, tvec;
  if (!cv::solvePnP(object, pixels, k, cv::noArray(), rvec, tvec, false, cv::SOLVEPNP_IPPE_SQUARE))
    return std::nullopt;
  cv::Matx33d r;
  cv::Rodrigues(rvec, r);
  Eigen::Matrix4d cameraFromSquare = Eigen::Matrix4d::Identity();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) cameraFromSquare(i, j) = r(i, j);
    cameraFromSquare(i, 3) = tvec[i];
  }
  // The HoloLens code frame in the square's: origin at the top-left corner, y down, z into
  // the paper (the square's frame has y up and z out of it).
  Eigen::Matrix4d squareFromCode = Eigen::Matrix4d::Identity();
  squareFromCode.topLeftCorner<3, 3>() = Eigen::Vector3d(1, -1, -1).asDiagonal();
  squareFromCode.topRightCorner<3, 1>() = Eigen::Vector3d(-sizeM / 2, sizeM / 2, 0);
  return Eigen::Matrix4d(cameraFromSquare * squareFromCode);
}

}  // namespace plumb
