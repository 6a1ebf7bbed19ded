#include "desktop/markers/MarkerPlacement.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>

#include "headset/common/Error.h"

namespace plumb {
namespace {

constexpr double kSearchM = 0.30;      ///< The element's points looked at around a placement.
constexpr double kFlatM = 0.01;        ///< Largest distance of a point from the code's plane.
constexpr double kMaxTiltDeg = 12.0;   ///< Largest normal deviation across the code's square,
constexpr double kNormalsAlong = 0.8;  ///< for this share of its points.

struct SurfacePatch {
  Vec3d centre = Vec3d::Zero();  ///< On the fitted plane.
  Vec3d normal = Vec3d::Zero();  ///< Facing the room.
  int workspace = -1;
  std::size_t points = 0;
  bool flat = false;
};

/// The plane through the base points of `element` within `radiusM` of `at` (BIM frame).
SurfacePatch patchAt(const Pack& pack, std::uint32_t element, const Vec3d& at, double radiusM) {
  std::vector<Vec3d> points, normals;
  std::vector<int> workspaceOf;
  for (std::size_t w = 0; w < pack.workspaces.size(); ++w) {
    const PackLevel& base = pack.workspaces[w].level(PackLevelId::Base);
    for (std::size_t i = 0; i < base.points.size(); ++i) {
      if (i >= base.elements.size() || base.elements[i] != element) continue;
      const Vec3d p = pack.origin + base.points[i].cast<double>();
      if ((p - at).squaredNorm() > radiusM * radiusM) continue;
      points.push_back(p);
      normals.push_back(base.normals[i].cast<double>());
      workspaceOf.push_back(int(w));
    }
  }
  SurfacePatch patch;
  patch.points = points.size();
  if (points.size() < 6) return patch;
  Vec3d mean = Vec3d::Zero(), normal = Vec3d::Zero();
  for (std::size_t i = 0; i < points.size(); ++i) {
    mean += points[i];
    normal += normals[i];
  }
  mean /= double(points.size());
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (const Vec3d& p : points) covariance += (p - mean) * (p - mean).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(covariance);
  Vec3d n = eigen.eigenvectors().col(0);
  if (n.dot(normal) < 0) n = -n;  // the point normals face the room
  patch.normal = n.normalized();
  patch.centre = at - (at - mean).dot(patch.normal) * patch.normal;
  // Flat: every point on the plane, and the normals (estimated from sparse points, so a few
  // stray) mostly along it.
  bool onPlane = true;
  std::size_t along = 0;
  const double cosTilt = std::cos(kMaxTiltDeg * M_PI / 180);
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (std::abs((points[i] - mean).dot(patch.normal)) > kFlatM) onPlane = false;
    if (normals[i].normalized().dot(patch.normal) >= cosTilt) ++along;
  }
  patch.flat = onPlane && double(along) >= kNormalsAlong * double(points.size());
  // The workspace most of the points were seen from.
  std::vector<int> count(pack.workspaces.size(), 0);
  for (int w : workspaceOf) ++count[std::size_t(w)];
  patch.workspace = int(std::max_element(count.begin(), count.end()) - count.begin());
  return patch;
}

/// Whether the code's square (and its quiet zone) lies wholly on `element`, with nothing in
/// front of it: each corner has a point of the element near it, and no point of any element
/// stands out of the plane into the room over the square.
bool squareIsClear(const Pack& pack, std::uint32_t element, const Eigen::Matrix4d& frame,
                   double sizeM, std::string& why) {
  const Eigen::Matrix3d r = frame.topLeftCorner<3, 3>();
  const Vec3d corner = frame.topRightCorner<3, 1>();
  const double quiet = 4 * sizeM / 21;  // four modules of the smallest code
  const double reach = 0.06;            // base points lie a voxel apart
  std::array<bool, 4> covered = {false, false, false, false};
  const std::array<Vec3d, 4> corners = {Vec3d(-quiet, -quiet, 0), Vec3d(sizeM + quiet, -quiet, 0),
                                        Vec3d(sizeM + quiet, sizeM + quiet, 0),
                                        Vec3d(-quiet, sizeM + quiet, 0)};
  for (const PackWorkspace& ws : pack.workspaces) {
    const PackLevel& base = ws.level(PackLevelId::Base);
    for (std::size_t i = 0; i < base.points.size(); ++i) {
      const Vec3d local = r.transpose() * (pack.origin + base.points[i].cast<double>() - corner);
      if (local.x() < -quiet - reach || local.y() < -quiet - reach ||
          local.x() > sizeM + quiet + reach || local.y() > sizeM + quiet + reach ||
          local.z() < -0.5 || local.z() > 0.05)
        continue;
      const bool over = local.x() > -quiet && local.y() > -quiet && local.x() < sizeM + quiet &&
                        local.y() < sizeM + quiet;
      if (over && local.z() < -kFlatM * 1.5) {  // +z is into the wall: this stands out of it
        why = "something stands in front of the wall there (a corner, a column, a fitting)";
        return false;
      }
      if (base.elements[i] != element || std::abs(local.z()) > kFlatM) continue;
      for (std::size_t c = 0; c < 4; ++c)
        if ((local - corners[c]).head<2>().norm() < reach) covered[c] = true;
    }
  }
  if (!(covered[0] && covered[1] && covered[2] && covered[3])) {
    why = "the code would reach past the edge of the element's surface";
    return false;
  }
  return true;
}

}  // namespace

std::string nextMarkerId(const std::vector<PackMarker>& markers, const std::string& prefix) {
  for (int n = 1;; ++n) {
    char number[16];
    std::snprintf(number, sizeof number, "%02d", n);
    const std::string id = prefix + number;
    if (std::none_of(markers.begin(), markers.end(),
                     [&](const PackMarker& m) { return m.id == id; }))
      return id;
  }
}

PackMarker placeMarker(const Pack& pack, const MarkerRequest& request) {
  const auto fail = [&](const std::string& what) {
    throw Error(ErrorCode::InvalidArgument, {}, "marker '" + request.id + "': " + what);
  };
  if (request.id.empty()) fail("it needs an id");
  for (const PackMarker& m : pack.markers)
    if (m.id == request.id) fail("the pack has a marker with this id already");
  if (!(request.sizeM >= kMinMarkerSizeM)) fail("codes under 5 cm are not detected by a HoloLens");
  std::uint32_t element = 0;
  for (; element < pack.elements.size(); ++element)
    if (pack.elements[element].globalId == request.elementGlobalId) break;
  if (element == pack.elements.size()) fail("the pack has no element " + request.elementGlobalId);
  const SurfacePatch patch = patchAt(pack, element, request.atBim, kSearchM);
  if (patch.points < 6)
    fail("no surface of " + request.elementGlobalId +
         " a person can see lies within 30 cm of the point given");
  // The code's own square must be flat: look again over its half-diagonal around the centre.
  const SurfacePatch square =
      patchAt(pack, element, patch.centre, std::max(0.75 * request.sizeM, 0.1));
  if (square.points >= 6 && !square.flat)
    fail("the surface of " + request.elementGlobalId +
         " is not flat where the code would go (an edge or an opening is too near)");
  PackMarker marker;
  marker.id = request.id;
  marker.element = element;
  marker.workspace = patch.workspace;
  marker.sizeM = request.sizeM;
  marker.T_bim_from_marker = markerFrameOnSurface(patch.centre, patch.normal, request.sizeM);
  std::string why;
  if (!squareIsClear(pack, element, marker.T_bim_from_marker, request.sizeM, why))
    fail("it cannot go there: " + why);
  return marker;
}

std::vector<PackMarker> placeMarkersAutomatically(const Pack& pack,
                                                  const AutoMarkerOptions& options) {
  if (options.count <= 0) return {};
  bool hasWalls = false;
  for (const PackElement& e : pack.elements) hasWalls |= e.type.rfind("IfcWall", 0) == 0;
  // Candidates per workspace: points of vertical wall surfaces at eye height.
  struct Candidate {
    Vec3d at;
    std::uint32_t element;
  };
  std::vector<std::vector<Candidate>> candidates(pack.workspaces.size());
  for (std::size_t w = 0; w < pack.workspaces.size(); ++w) {
    const PackWorkspace& ws = pack.workspaces[w];
    if (ws.probes.empty()) continue;
    // The floor: the lowest upward-facing surface seen (else one probe step under the probes).
    const PackLevel& base = ws.level(PackLevelId::Base);
    float floor = std::numeric_limits<float>::infinity();
    for (std::size_t i = 0; i < base.points.size(); ++i)
      if (base.normals[i].z() > 0.9f) floor = std::min(floor, base.points[i].z());
    if (!std::isfinite(floor)) {
      for (const Vec3f& p : ws.probes) floor = std::min(floor, p.z());
      floor -= float(pack.parameters.probeM);
    }
    for (std::size_t i = 0; i < base.points.size(); i += 3) {
      const std::uint32_t e = base.elements[i];
      if (hasWalls && pack.elements[e].type.rfind("IfcWall", 0) != 0) continue;
      if (std::abs(base.normals[i].z()) > 0.1f) continue;
      if (std::abs(base.points[i].z() - floor - float(options.heightM)) > 0.15f) continue;
      candidates[w].push_back({pack.origin + base.points[i].cast<double>(), e});
    }
  }
  std::vector<PackMarker> placed;
  Pack working = pack;
  // Round robin over the workspaces; in each, the candidate farthest from every marker so far.
  for (int round = 0; int(placed.size()) < options.count && round < options.count; ++round) {
    bool any = false;
    for (std::size_t w = 0; w < candidates.size() && int(placed.size()) < options.count; ++w) {
      std::vector<Candidate>& list = candidates[w];
      while (!list.empty()) {
        std::size_t best = 0;
        double bestDistance = -1;
        for (std::size_t c = 0; c < list.size(); ++c) {
          double nearest = std::numeric_limits<double>::infinity();
          for (const PackMarker& m : working.markers)
            nearest = std::min(nearest, (m.centreBim() - list[c].at).squaredNorm());
          if (nearest > bestDistance) {
            bestDistance = nearest;
            best = c;
          }
        }
        const Candidate candidate = list[best];
        list.erase(list.begin() + long(best));
        try {
          const MarkerRequest request{nextMarkerId(working.markers, options.idPrefix),
                                      pack.elements[candidate.element].globalId, candidate.at,
                                      options.sizeM};
          const PackMarker marker = placeMarker(working, request);
          if (marker.workspace != int(w)) continue;  // it faces another room
          working.markers.push_back(marker);
          placed.push_back(marker);
          any = true;
          break;
        } catch (const Error&) {
          continue;  // not flat there: the next farthest
        }
      }
    }
    if (!any) break;
  }
  if (placed.empty())
    throw Error(ErrorCode::InvalidArgument, {},
                "no flat wall at eye height was found for a marker in any workspace");
  return placed;
}

}  // namespace plumb
