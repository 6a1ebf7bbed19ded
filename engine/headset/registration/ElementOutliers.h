#pragma once
// Elements built off their design, found and set aside while the winner is polished (METHOD.md
// section 5). A wall built 4 cm off pulls a least-squares pose towards it, and the review then
// measures it at a fraction of its deviation: the deviation the review exists to find is
// absorbed by the registration. Point-to-plane residuals tell such an element from a wrong
// pose: its points lie off its surface all by about the same distance, while the elements
// around it fit. The polish drops the scan points on it, one element at a time, worst first,
// and refines again, as long as other surfaces still fix the pose across it.

#include <cstdint>
#include <vector>

#include "headset/geometry/PointCloud.h"
#include "headset/pack/Pack.h"
#include "headset/registration/Icp.h"

namespace plumb {

class RadiusGrid;

struct ElementOutlierOptions {
  int maxElements = 3;        ///< Elements set aside at most (0: plain polish).
  float pairRadiusM = 0.12f;  ///< Scan points pair with the model this far: moves up to 10 cm.
  float minOffsetM = 0.015f;  ///< An element's median residual beyond this is an offset...
  /// ...when it is this many standard errors of a median (1.2533 x spread / sqrt(points)) from
  /// zero (a plane off its place, not the noise of a few points)...
  float minSignificance = 4.0f;
  double minShare = 0.02;  ///< ...and the element holds this share of the paired points...
  /// ...and its offset is at least this many times that of every other element that fixes the
  /// same direction (normals within 45 degrees, either way).
  float minIsolation = 2.0f;
  std::size_t minPoints = 40;  ///< At least this many.
  /// The points left must still fix the pose across the element: at least this many of them
  /// with normals within 45 degrees of its own (either way).
  std::size_t minCrossingPoints = 150;
};

/// The residuals of one model element at a pose.
struct ElementResidual {
  std::uint32_t element = 0;
  std::size_t points = 0;
  float medianM = 0;  ///< Signed, along the model normal (positive: in front of the surface).
  float spreadM = 0;  ///< 1.4826 x the median absolute deviation from medianM.
  Vec3f normal = Vec3f::Zero();  ///< Mean model normal of its pairs.
};

constexpr std::uint32_t kNoPair = 0xffffffffu;

/// What one source point paired with: its nearest model point's element (kNoPair when none
/// lies within the radius) and normal.
struct ElementPair {
  std::uint32_t element = kNoPair;
  Vec3f normal = Vec3f::Zero();
};

/// Residuals of `source` at `pose` (model <- source) against `level` (its points, normals and
/// elements) through `grid`, per element, largest |median| first; `pairs` gets each source
/// point's pair.
std::vector<ElementResidual> elementResiduals(const std::vector<Vec3f>& source,
                                              const Eigen::Matrix4f& pose, const PackLevel& level,
                                              const RadiusGrid& grid, float pairRadiusM,
                                              std::vector<ElementPair>* pairs = nullptr);

struct OutlierPolish {
  Eigen::Matrix4f plainPose = Eigen::Matrix4f::Identity();  ///< Before any was set aside.
  Eigen::Matrix4f pose = Eigen::Matrix4f::Identity();
  std::vector<ElementResidual> setAside;  ///< At the final pose.
};

/// ICP of `source` against `level` from `start` with `icp`, then elements set aside as above,
/// refining again after each.
OutlierPolish polishAroundOutliers(const std::vector<Vec3f>& source, const PackLevel& level,
                                   const RadiusGrid& grid, const Eigen::Matrix4f& start,
                                   const IcpOptions& icp, const ElementOutlierOptions& options);

/// `level` with the points of each element in `moved` shifted along their normals by its median
/// residual: the model as the scan shows it built, which a polished pose is scored against so
/// that the score, like the pose, does not bend to what the review will flag.
PackLevel withElementsMoved(const PackLevel& level, const std::vector<ElementResidual>& moved);

}  // namespace plumb
