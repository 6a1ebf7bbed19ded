#pragma once
// A printed QR marker at a surveyed place on the model, as the pack carries it.
//
// Its frame is the HoloLens QR convention (Microsoft.MixedReality.QR): the origin at the top-left
// corner of the top-left finder square, +x along the top edge, +y down the left edge, +z into
// the paper (into the wall the code is stuck on). Its side is `sizeM`.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "headset/geometry/PointCloud.h"

namespace plumb {

constexpr double kMinMarkerSizeM = 0.05;         ///< HoloLens detects no smaller code.
constexpr double kRecommendedMarkerMinM = 0.10;  ///< 10 to 25 cm detect reliably.
constexpr double kRecommendedMarkerMaxM = 0.25;

struct PackMarker {
  std::string id;             ///< What the code encodes, e.g. "M01".
  std::uint32_t element = 0;  ///< Index into Pack::elements: the element it is stuck on.
  int workspace = -1;         ///< The workspace it is in (-1: none).
  double sizeM = 0.15;        ///< Printed side of the code.
  /// Code frame -> BIM frame (absolute BIM coordinates, metres).
  Eigen::Matrix4d T_bim_from_marker = Eigen::Matrix4d::Identity();

  /// The code's corners in the BIM frame: top-left (the origin), top-right, bottom-right,
  /// bottom-left, as a viewer facing the code sees them.
  std::array<Vec3d, 4> cornersBim() const;
  Vec3d centreBim() const;
};

/// The code frame of a marker whose centre is at `centre` on a surface with unit normal
/// `normal` (pointing out of the surface, towards the viewer), BIM frame, Z up. +y points down
/// the surface (the steepest descent; on a floor or ceiling, BIM -Y); +z = -normal.
Eigen::Matrix4d markerFrameOnSurface(const Vec3d& centre, const Vec3d& normal, double sizeM);

/// The corners of a code of side `sizeM` in its own frame, in cornersBim()'s order.
std::array<Vec3d, 4> markerCornersInCodeFrame(double sizeM);

/// Throws Error(InvalidArgument) naming the marker for an empty or duplicate id, a size under
/// kMinMarkerSizeM, or a frame that is not a rotation.
void validateMarkers(const std::vector<PackMarker>& markers, std::size_t elementCount);

}  // namespace plumb
