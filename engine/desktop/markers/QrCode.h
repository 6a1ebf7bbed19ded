#pragma once
// QR codes, with OpenCV behind this interface: encoding a marker's id, finding and decoding
// codes in a grey image, and a code's pose from its four corners (PnP, IPPE_SQUARE).

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace plumb {

/// A QR code's modules, `side` x `side`, row by row, without the quiet zone; true is dark.
struct QrModules {
  int side = 0;
  std::vector<bool> dark;
  bool at(int row, int column) const { return dark[std::size_t(row * side + column)]; }
};

/// Throws Error(InvalidArgument) when `text` cannot be encoded.
QrModules encodeQr(const std::string& text);

struct GreyImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> pixels;  ///< Row by row.
};

struct FoundQr {
  std::string text;
  /// Pixel corners of the code (its modules' outer edge): top-left, top-right, bottom-right,
  /// bottom-left as the code is printed (the HoloLens code frame's origin first).
  std::array<Eigen::Vector2d, 4> corners;
};

/// Every code found and decoded in `image`.
std::vector<FoundQr> detectQrCodes(const GreyImage& image);

struct PinholeCamera {
  double fx = 0, fy = 0, cx = 0, cy = 0;  ///< Pixels; no distortion.
};

/// The code's frame (HoloLens convention: origin top-left, +x along the top, +y down the left
/// edge, +z into the paper) in the camera frame (OpenCV: x right, y down, z forward), from its
/// corners and printed side, by solvePnP with IPPE_SQUARE. With the image it was found in, the
/// corners of the code's finder patterns are located to a fraction of a pixel and both of
/// IPPE's planar solutions are refined on them (iterative PnP); the one that reprojects best is
/// kept. Nothing when PnP fails.
std::optional<Eigen::Matrix4d> codePoseInCamera(const FoundQr& code, double sizeM,
                                                const PinholeCamera& camera,
                                                const GreyImage* image = nullptr);

}  // namespace plumb
