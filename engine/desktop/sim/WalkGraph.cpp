#include "desktop/sim/WalkGraph.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <queue>
#include <unordered_map>

#include "desktop/sim/SimulatedCapture.h"
#include "desktop/sim/WalkRoute.h"

namespace plumb {
namespace {

/// A key for the horizontal cell (x, y) of a grid.
std::int64_t cellKey(std::int64_t x, std::int64_t y) {
  return (x << 32) ^ (y & 0xffffffff);
}

/// The key of the horizontal cell of `p` on a grid of `cellM`.
std::int64_t cellKey(const Vec3f& p, float cellM) {
  return cellKey(std::int64_t(std::floor(p.x() / cellM)), std::int64_t(std::floor(p.y() / cellM)));
}

/// Whether the surface of `under` at `floor` is one to walk on: a stair, a slab or a floor
/// covering; furniture and fittings not; and for an element of no known kind (a format without
/// types, a proxy), a surface with no other floor close below it (floorToStandOn). The
/// geometric test alone would refuse an upper storey's floor over a suspended ceiling.
bool toWalkOn(const ModelElement& under, const RayScene& scene, const Vec3f& floor) {
  if (isStair(under)) return true;
  const auto is = [&](const char* prefix) { return under.type.rfind(prefix, 0) == 0; };
  if (is("IfcSlab") || is("IfcCovering")) return true;
  if (!under.type.empty() && !is("IfcBuildingElementProxy")) return false;
  return floorToStandOn(scene, floor);
}

}  // namespace

WalkGraph::WalkGraph(const Pack& pack, const Model& walkModel, const RayScene& walkScene,
                     const WalkGraphOptions& options)
    : scene_(walkScene), options_(options) {
  addNodes(pack, walkModel);
  addEdges();
  labelComponents();
}

void WalkGraph::addNodes(const Pack& pack, const Model& walkModel) {
  // The floor below each probe 1 to 2.2 m above one, a body's half width clear of anything at
  // the probe, and on a floor or a stair rather than furniture; one node per half-metre cell
  // and level.
  std::unordered_map<std::int64_t, std::vector<std::uint32_t>> cells;
  for (std::size_t w = 0; w < pack.workspaces.size(); ++w) {
    for (const Vec3f& p : pack.workspaces[w].probes) {
      const RayHit down = scene_.intersect(p, -Vec3f::UnitZ());
      if (!down.hit() || down.distance < 1.0f || down.distance > 2.2f) continue;
      if (scene_.closest(p, options_.bodyHalfWidthM + 0.1f).found()) continue;
      const Vec3f floor = p - Vec3f(0, 0, down.distance);
      const ModelElement& under = walkModel.elements[walkModel.triangleElement[down.triangle]];
      if (!toWalkOn(under, scene_, floor)) continue;
      std::vector<std::uint32_t>& cell = cells[cellKey(floor, 0.5f)];
      const bool known = std::any_of(cell.begin(), cell.end(), [&](std::uint32_t n) {
        return std::fabs(floors_[n].z() - floor.z()) < 0.3f;
      });
      if (known) continue;
      cell.push_back(std::uint32_t(floors_.size()));
      floors_.push_back(floor);
      workspace_.push_back(int(w));
    }
  }
}

bool WalkGraph::walkable(const Vec3f& a, const Vec3f& b) const {
  const Vec3f step = b - a;
  const float across = std::hypot(step.x(), step.y());
  if (across < 1e-3f) return std::fabs(step.z()) < 0.05f;
  if (std::fabs(step.z()) > options_.riseRatio * across + 0.05f) return false;
  // A floor underfoot every 20 cm, near the straight line between the two floors.
  const int samples = int(std::ceil(across / 0.2f));
  for (int k = 1; k < samples; ++k) {
    const Vec3f on = a + (float(k) / float(samples)) * step;
    const float above = options_.floorToleranceM + 0.9f;
    const RayHit down = scene_.intersect(on + Vec3f(0, 0, above), -Vec3f::UnitZ(),
                                         above + options_.floorToleranceM);
    if (!down.hit() || down.distance < above - options_.floorToleranceM) return false;
  }
  // Nothing in the way of a body: at the shins, the waist and the head, on its centre line
  // and at each shoulder.
  const float length = step.norm();
  const Vec3f direction = step / length;
  const Vec3f side = Vec3f(-step.y(), step.x(), 0).normalized() * options_.bodyHalfWidthM;
  for (const float height : {0.35f, 1.0f, options_.headroomM}) {
    for (const float s : {-1.0f, 0.0f, 1.0f}) {
      if (scene_.occluded(a + Vec3f(0, 0, height) + s * side, direction, length)) return false;
    }
  }
  return true;
}

void WalkGraph::addEdges() {
  const float cellM = options_.stepM;
  std::unordered_map<std::int64_t, std::vector<std::uint32_t>> cells;
  for (std::uint32_t n = 0; n < floors_.size(); ++n) cells[cellKey(floors_[n], cellM)].push_back(n);
  edges_.assign(floors_.size(), {});
  tbb::parallel_for(std::size_t(0), floors_.size(), [&](std::size_t node) {
    const Vec3f& a = floors_[node];
    const auto cx = std::int64_t(std::floor(a.x() / cellM));
    const auto cy = std::int64_t(std::floor(a.y() / cellM));
    for (std::int64_t dx = -1; dx <= 1; ++dx) {
      for (std::int64_t dy = -1; dy <= 1; ++dy) {
        const auto it = cells.find(cellKey(cx + dx, cy + dy));
        if (it == cells.end()) continue;
        for (const std::uint32_t other : it->second) {
          if (other == node) continue;
          const float length = (floors_[other] - a).norm();
          if (length > options_.stepM || !walkable(a, floors_[other])) continue;
          edges_[node].push_back({other, length});
        }
      }
    }
  });
  // A step is walkable both ways only when tested both ways (a wall's back face differs); keep
  // the edges found from both ends.
  for (std::uint32_t n = 0; n < edges_.size(); ++n) {
    std::vector<Edge>& out = edges_[n];
    out.erase(std::remove_if(out.begin(), out.end(),
                             [&](const Edge& e) {
                               const std::vector<Edge>& back = edges_[e.to];
                               return std::none_of(back.begin(), back.end(),
                                                   [&](const Edge& b) { return b.to == n; });
                             }),
              out.end());
  }
}

void WalkGraph::labelComponents() {
  constexpr auto kNone = std::numeric_limits<std::uint32_t>::max();
  component_.assign(floors_.size(), kNone);
  std::vector<std::uint32_t> stack;
  for (std::uint32_t seed = 0; seed < floors_.size(); ++seed) {
    if (component_[seed] != kNone) continue;
    component_[seed] = seed;
    stack.push_back(seed);
    while (!stack.empty()) {
      const std::uint32_t n = stack.back();
      stack.pop_back();
      for (const Edge& e : edges_[n]) {
        if (component_[e.to] != kNone) continue;
        component_[e.to] = seed;
        stack.push_back(e.to);
      }
    }
  }
}

WalkGraph::Distances WalkGraph::distancesFrom(std::uint32_t from) const {
  Distances d;
  d.metres.assign(floors_.size(), std::numeric_limits<float>::infinity());
  d.previous.assign(floors_.size(), from);
  using Item = std::pair<float, std::uint32_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  d.metres[from] = 0;
  open.push({0.0f, from});
  while (!open.empty()) {
    const auto [metres, n] = open.top();
    open.pop();
    if (metres > d.metres[n]) continue;
    for (const Edge& e : edges_[n]) {
      const float through = metres + e.lengthM;
      if (through >= d.metres[e.to]) continue;
      d.metres[e.to] = through;
      d.previous[e.to] = n;
      open.push({through, e.to});
    }
  }
  return d;
}

std::vector<std::uint32_t> WalkGraph::pathTo(const Distances& distances, std::uint32_t to) {
  std::vector<std::uint32_t> path{to};
  while (distances.previous[path.back()] != path.back()) {
    path.push_back(distances.previous[path.back()]);
  }
  std::reverse(path.begin(), path.end());
  return path;
}

}  // namespace plumb
