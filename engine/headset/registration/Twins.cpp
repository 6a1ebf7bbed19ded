#include "headset/registration/Twins.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <mutex>

#include <Eigen/Geometry>

#include "headset/registration/Icp.h"
#include "headset/registration/PoseSeparation.h"
#include "headset/registration/Scoring.h"
#include "headset/registration/WorkspaceIndex.h"

namespace plumb {
namespace {

Eigen::AlignedBox3f boundsOf(const std::vector<Vec3f>& points) {
  Eigen::AlignedBox3f box;
  for (const Vec3f& p : points) box.extend(p);
  return box;
}

bool near(float x, float y, float tolerance) {
  return std::fabs(x - y) <= tolerance;
}

/// Share of `points` (moved by `pose`) that lie on the target's surface: a target point within
/// `searchM`, and the moved point within `planeM` of its tangent plane.
double shareOnSurface(const std::vector<Vec3f>& points, const Eigen::Matrix4f& pose,
                      const std::vector<Vec3f>& target, const std::vector<Vec3f>& normals,
                      const RadiusGrid& grid, float searchM, float planeM) {
  if (points.empty()) return 0.0;
  std::size_t on = 0;
  for (const Vec3f& p : points) {
    const Vec3f q = transformPoint(pose, p);
    float best = searchM * searchM;
    std::int64_t nearest = -1;
    grid.forEachWithin(q, searchM, [&](std::uint32_t i, float d2) {
      if (d2 < best) {
        best = d2;
        nearest = i;
      }
    });
    if (nearest >= 0 &&
        std::fabs(normals[std::size_t(nearest)].dot(q - target[std::size_t(nearest)])) <= planeM)
      ++on;
  }
  return double(on) / double(points.size());
}

/// Whether the boxes could hold the same shell under `quarterTurns` quarter turns.
bool sizesMatch(const Vec3f& a, const Vec3f& b, int quarterTurns, float tolerance) {
  const bool swapped = quarterTurns % 2 == 1;
  return near(a.z(), b.z(), tolerance) && near(a.x(), swapped ? b.y() : b.x(), tolerance) &&
         near(a.y(), swapped ? b.x() : b.y(), tolerance);
}

/// a's shell turned by `quarterTurns` about its box centre and moved onto b's box centre.
Eigen::Matrix4f boxAlignment(const Eigen::AlignedBox3f& a, const Eigen::AlignedBox3f& b,
                             int quarterTurns) {
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  m.topLeftCorner<3, 3>() =
      Eigen::AngleAxisf(float(quarterTurns) * float(M_PI) / 2, Vec3f::UnitZ()).toRotationMatrix();
  m.topRightCorner<3, 1>() = b.center() - m.topLeftCorner<3, 3>() * a.center();
  return m;
}

}  // namespace

namespace {

/// Pairs of workspaces of similar size: point counts, height, and plan either way round.
std::vector<std::pair<int, int>> similarPairs(
    const std::vector<std::unique_ptr<WorkspaceIndex>>& workspaces,
    const std::vector<Eigen::AlignedBox3f>& boxes, const TwinOptions& o) {
  std::vector<std::pair<int, int>> out;
  const int count = int(workspaces.size());
  for (int a = 0; a < count; ++a) {
    for (int b = a + 1; b < count; ++b) {
      const std::size_t na = workspaces[std::size_t(a)]->fine->points.size();
      const std::size_t nb = workspaces[std::size_t(b)]->fine->points.size();
      if (na == 0 || nb == 0 ||
          double(std::min(na, nb)) < o.minCountRatio * double(std::max(na, nb)))
        continue;
      const Vec3f sa = boxes[std::size_t(a)].sizes(), sb = boxes[std::size_t(b)].sizes();
      if (sizesMatch(sa, sb, 0, o.sizeToleranceM) || sizesMatch(sa, sb, 1, o.sizeToleranceM))
        out.emplace_back(a, b);
    }
  }
  return out;
}

/// One workspace's shell as the twin test sees it: a strided sample of its fine level.
struct Shell {
  const WorkspaceIndex* index = nullptr;
  Eigen::AlignedBox3f box;
  std::vector<Vec3f> sample;
};

/// The best of the quarter turns that fit the boxes, refined by ICP and scored both ways.
TwinPair bestTurn(int a, int b, const Shell& sa, const Shell& sb, const IcpOptions& icp,
                  float searchM, float planeM, const TwinOptions& o) {
  const WorkspaceIndex& wa = *sa.index;
  const WorkspaceIndex& wb = *sb.index;
  TwinPair best{a, b, Eigen::Matrix4f::Identity(), 0.0};
  for (int turns = 0; turns < 4; ++turns) {
    if (!sizesMatch(sa.box.sizes(), sb.box.sizes(), turns, o.sizeToleranceM)) continue;
    const Eigen::Matrix4f bFromA =
        icpPointToPlane(sa.sample, wb.fine->points, wb.fine->normals, *wb.fineGrid,
                        boxAlignment(sa.box, sb.box, turns), icp)
            .transform;
    const double aOnB = shareOnSurface(sa.sample, bFromA, wb.fine->points, wb.fine->normals,
                                       *wb.fineGrid, searchM, planeM);
    if (aOnB < o.minFitness || aOnB <= best.fitness) continue;  // b need not be tried on a
    const double bOnA = shareOnSurface(sb.sample, bFromA.inverse(), wa.fine->points,
                                       wa.fine->normals, *wa.fineGrid, searchM, planeM);
    const double fitness = std::min(aOnB, bOnA);
    if (fitness > best.fitness) best = {a, b, bFromA, fitness};
  }
  return best;
}

}  // namespace

std::vector<TwinPair> findTwins(const std::vector<std::unique_ptr<WorkspaceIndex>>& workspaces,
                                float fineVoxelM, float baseVoxelM,
                                const RegistrationOptions& registration, const TwinOptions& o) {
  std::vector<Shell> shells(workspaces.size());
  std::vector<Eigen::AlignedBox3f> boxes(workspaces.size());
  for (std::size_t w = 0; w < workspaces.size(); ++w) {
    shells[w].index = workspaces[w].get();
    shells[w].box = boxes[w] = boundsOf(workspaces[w]->fine->points);
    shells[w].sample = stridedSubset(workspaces[w]->fine->points, o.samplePoints);
  }
  const std::vector<std::pair<int, int>> candidates = similarPairs(workspaces, boxes, o);
  const float searchM = registration.inlierFactor * fineVoxelM;
  // As tight as a registered scan must lie on its room: the last ICP radius, along the normal.
  const float planeM = scoreDistances(registration, baseVoxelM).tight;
  IcpOptions icp;
  icp.convergence = registration.icpConvergence;
  icp.phases = {{3 * searchM, 10}, {1.5f * searchM, 10}, {searchM, 10}};
  std::vector<TwinPair> found;
  std::mutex guard;
  tbb::parallel_for(std::size_t(0), candidates.size(), [&](std::size_t k) {
    const auto [a, b] = candidates[k];
    const TwinPair best =
        bestTurn(a, b, shells[std::size_t(a)], shells[std::size_t(b)], icp, searchM, planeM, o);
    if (best.fitness < o.minFitness) return;
    // Two workspaces in one place (a room split by the preparation, or an open plan and its
    // kitchen) are one room: a scan there has one answer.
    if (!distinctPoses(Eigen::Matrix4f::Identity(), best.bFromA, registration.distinctPose,
                       shells[std::size_t(a)].box.center()))
      return;
    const std::lock_guard<std::mutex> lock(guard);
    found.push_back(best);
  });
  std::sort(found.begin(), found.end(), [](const TwinPair& x, const TwinPair& y) {
    return x.a != y.a ? x.a < y.a : x.b < y.b;
  });
  return found;
}

std::vector<Twin> twinsOf(const std::vector<TwinPair>& pairs, int workspace) {
  std::vector<Twin> out;
  for (const TwinPair& p : pairs) {
    if (p.a == workspace) out.push_back({p.b, p.bFromA});
    if (p.b == workspace) out.push_back({p.a, p.bFromA.inverse()});
  }
  return out;
}

}  // namespace plumb
