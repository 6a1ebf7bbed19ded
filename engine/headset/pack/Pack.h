#pragma once
// The registration pack: per-workspace inner-shell clouds of a building, at three resolutions,
// with normals, FPFH descriptors and the BIM element of every point.
//
// Frame: the BIM frame (the model's own world frame, metres, Z up). Points, normals, probes and
// bounds are stored in float relative to `origin`, so BIM = origin + stored.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "headset/geometry/PointCloud.h"
#include "headset/markers/Marker.h"

namespace plumb {

enum class PackLevelId { Base = 0, Fine = 1, Coarse = 2 };
constexpr int kPackLevelCount = 3;
const char* packLevelName(PackLevelId level);  ///< "base", "fine", "coarse"

struct PackElement {
  std::string globalId;  ///< IFC GlobalId (22 characters) or a synthetic id for non-IFC models.
  std::string type;      ///< IFC entity type, e.g. "IfcWall".
  std::string name;
  std::string storey;
};

struct PackSpaceLink {
  std::string globalId;
  std::string name;              ///< IfcSpace Name, e.g. "A102".
  std::string longName;          ///< IfcSpace LongName, e.g. "Kitchen".
  std::uint32_t probeCount = 0;  ///< Probes of the workspace inside this space.
};

struct PackLevel {
  float voxelM = 0.0f;
  std::vector<Vec3f> points;
  std::vector<Vec3f> normals;
  std::vector<std::uint32_t> elements;  ///< Index into Pack::elements, per point.
  /// Row-major N x 33 FPFH in bytes (see quantizeFpfh), or empty for levels without features.
  std::vector<std::uint8_t> fpfh;
  float fpfhRadiusM = 0.0f;  ///< 0 when the level has no features.
};

struct PackWorkspace {
  std::string name;
  std::vector<PackSpaceLink> spaces;  ///< IfcSpaces containing this workspace's probes.
  Vec3f boundsMin = Vec3f::Zero();    ///< Of the probes and the points, relative to origin.
  Vec3f boundsMax = Vec3f::Zero();
  std::vector<Vec3f> probes;
  std::array<PackLevel, kPackLevelCount> levels;

  const PackLevel& level(PackLevelId id) const { return levels[std::size_t(id)]; }
  /// True when `place` (relative to the pack's origin) lies within the bounds grown by
  /// `marginM` on every side.
  bool holds(const Vec3f& place, float marginM = 0.0f) const {
    return (place.array() >= boundsMin.array() - marginM).all() &&
           (place.array() <= boundsMax.array() + marginM).all();
  }
  PackLevel& level(PackLevelId id) { return levels[std::size_t(id)]; }
};

/// The parameters a pack was made with (METHOD.md section 1 defaults).
struct PackParameters {
  double gridM = 5.0;
  double probeM = 0.5;
  int rays = 200;
  double baseM = 0.075;
  double fineM = 0.15;
  double coarseM = 0.30;
  double normalRadiusFactor = 2.0;  ///< Normal radius = factor x level voxel.
  int normalMaxNeighbors = 30;
  double fpfhRadiusFactor = 5.0;  ///< FPFH radius = factor x level voxel.
  double probeClearanceM = 0.2;   ///< Probes closer than this to a surface are dropped.
  double standingHeightM = 2.0;   ///< Probes higher than this above the floor below them are
                                  ///< not clustered: they join the room whose floor they are over.
  double visibilityRadiusM = 12.0;   ///< Longest probe-to-probe sight line tested.
  int visibilityPairsPerProbe = 64;  ///< Sight lines sampled per probe.
  double mergeVisibility = 0.6;      ///< Workspaces whose probes see each other at least this
                                     ///< often (share of tested sight lines) are one room.
  double clusterResolution = 1.0;    ///< Louvain modularity resolution (higher: smaller rooms).
  int minWorkspaceProbes = 6;        ///< Smaller clusters join a neighbour or are dropped.
  double maxRangeM = 0.0;            ///< Shell rays longer than this are dropped; 0 = no limit.
  std::uint64_t seed = 1;
};

struct Pack {
  int formatVersion = 0;
  std::string createdBy;
  std::string createdAt;      ///< ISO 8601 UTC.
  std::string sourceName;     ///< File name of the model.
  std::string sourceSha256;   ///< Hex SHA-256 of the model file.
  std::string contentSha256;  ///< Hex SHA-256 of the pack content, checked on reading.
  Vec3d origin = Vec3d::Zero();
  PackParameters parameters;
  std::vector<PackElement> elements;
  std::vector<PackWorkspace> workspaces;
  std::vector<PackMarker> markers;  ///< QR markers placed on the model (may be empty).
  std::string manifestJson;         ///< The manifest as stored (filled by the reader).
};

}  // namespace plumb
