#include "desktop/sim/WalkRoute.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <map>
#include <random>
#include <set>

#include "desktop/raycast/RayScene.h"
#include "desktop/sim/WalkGraph.h"
#include "headset/common/Error.h"

namespace plumb {
namespace {

std::string lowered(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  return text;
}

/// The nodes of the graph's part that holds the most workspaces; throws when it holds fewer
/// than `minRooms`.
std::vector<std::uint32_t> largestPart(const WalkGraph& graph, int minRooms) {
  std::map<std::uint32_t, std::set<int>> rooms;
  for (std::uint32_t n = 0; n < graph.nodeCount(); ++n)
    rooms[graph.component(n)].insert(graph.workspace(n));
  std::uint32_t best = 0;
  std::size_t most = 0;
  for (const auto& [part, held] : rooms) {
    if (held.size() > most) {
      most = held.size();
      best = part;
    }
  }
  if (int(most) < minRooms)
    throw Error(ErrorCode::InvalidArgument, {},
                "a walk through " + std::to_string(minRooms) +
                    " rooms is not possible: the largest part of the building one can walk "
                    "through (doors open) joins " +
                    std::to_string(most) + " of the pack's workspaces");
  std::vector<std::uint32_t> nodes;
  for (std::uint32_t n = 0; n < graph.nodeCount(); ++n)
    if (graph.component(n) == best) nodes.push_back(n);
  return nodes;
}

/// The corners of `path` that a walker keeps: each next corner the farthest one still in a
/// straight walkable line (string pulling).
std::vector<std::uint32_t> straightened(const WalkGraph& graph,
                                        const std::vector<std::uint32_t>& path) {
  std::vector<std::uint32_t> kept{path.front()};
  std::size_t at = 0;
  while (at + 1 < path.size()) {
    std::size_t next = at + 1;
    for (std::size_t k = path.size() - 1; k > at + 1; --k) {
      if ((graph.floor(path[k]) - graph.floor(path[at])).norm() > 8.0f) continue;
      if (graph.walkable(graph.floor(path[at]), graph.floor(path[k]))) {
        next = k;
        break;
      }
    }
    kept.push_back(path[next]);
    at = next;
  }
  return kept;
}

/// The next room to walk to from `at`: one of the three nearest not yet entered (any other
/// room once all are), and a place in it to stop, chosen with `rng`.
std::uint32_t nextStop(const WalkGraph& graph, const WalkGraph::Distances& distances,
                       const std::vector<std::uint32_t>& nodes, const std::set<int>& entered,
                       int here, std::mt19937_64& rng) {
  std::map<int, std::vector<std::uint32_t>> byRoom;
  std::map<int, float> nearest;
  for (const std::uint32_t n : nodes) {
    const int room = graph.workspace(n);
    if (room == here || !std::isfinite(distances.metres[n])) continue;
    byRoom[room].push_back(n);
    const auto it = nearest.find(room);
    if (it == nearest.end() || distances.metres[n] < it->second)
      nearest[room] = distances.metres[n];
  }
  std::vector<std::pair<float, int>> candidates;
  for (const auto& [room, metres] : nearest)
    if (!entered.count(room)) candidates.emplace_back(metres, room);
  if (candidates.empty())
    for (const auto& [room, metres] : nearest) candidates.emplace_back(metres, room);
  std::sort(candidates.begin(), candidates.end());
  candidates.resize(std::min<std::size_t>(candidates.size(), 3));
  const int room =
      candidates[std::uniform_int_distribution<std::size_t>(0, candidates.size() - 1)(rng)].second;
  const std::vector<std::uint32_t>& places = byRoom[room];
  return places[std::uniform_int_distribution<std::size_t>(0, places.size() - 1)(rng)];
}

/// The doors the straight step from `a` to `b` passes through in the closed building.
void doorsCrossed(const RayScene& closed, const Model& model, const Vec3f& a, const Vec3f& b,
                  std::set<std::string>& doors) {
  const Vec3f step = b - a;
  const float length = step.norm();
  if (length < 1e-3f) return;
  for (const float height : {0.5f, 1.0f, 1.5f}) {
    Vec3f from = a + Vec3f(0, 0, height);
    float left = length;
    for (int hits = 0; hits < 16 && left > 0; ++hits) {
      const RayHit hit = closed.intersect(from, step / length, left);
      if (!hit.hit()) break;
      const ModelElement& e = model.elements[model.triangleElement[hit.triangle]];
      if (isDoor(e)) doors.insert(e.globalId);
      from += (hit.distance + 1e-3f) * step / length;
      left -= hit.distance + 1e-3f;
    }
  }
}

}  // namespace

int WalkRoute::workspaceAt(const Vec3f& floor) const {
  int room = -1;
  float nearest = std::numeric_limits<float>::infinity();
  for (std::size_t k = 0; k < trail.size(); ++k) {
    const float d = (trail[k] - floor).squaredNorm();
    if (d < nearest) {
      nearest = d;
      room = trailWorkspaces[k];
    }
  }
  return room;
}

bool isDoor(const ModelElement& element) {
  if (element.type.rfind("IfcDoor", 0) == 0) return true;
  if (!element.type.empty()) return false;
  return lowered(element.name).find("door") != std::string::npos;
}

bool isStair(const ModelElement& element) {
  if (element.type.rfind("IfcStair", 0) == 0 || element.type.rfind("IfcRamp", 0) == 0) return true;
  if (!element.type.empty()) return false;
  return lowered(element.name).find("stair") != std::string::npos;
}

Model withDoorsOpen(const Model& model, const std::vector<std::string>* only) {
  const std::set<std::string> named =
      only ? std::set<std::string>(only->begin(), only->end()) : std::set<std::string>{};
  Model open = model;
  open.mesh.triangles.clear();
  open.triangleElement.clear();
  for (std::size_t t = 0; t < model.mesh.triangles.size(); ++t) {
    const std::uint32_t e = model.triangleElement[t];
    const ModelElement& element = model.elements[e];
    if (isDoor(element) && (!only || named.count(element.globalId))) continue;
    open.mesh.triangles.push_back(model.mesh.triangles[t]);
    open.triangleElement.push_back(e);
  }
  return open;
}

/// Appends the walk along `path` to `route`: its straightened corners, a stop at its end, and
/// its places on the trail.
void appendLeg(const WalkGraph& graph, const std::vector<std::uint32_t>& path, WalkRoute& route) {
  const std::vector<std::uint32_t> leg = straightened(graph, path);
  for (std::size_t k = 1; k < leg.size(); ++k) {
    route.lengthM += (graph.floor(leg[k]) - route.corners.back()).norm();
    route.corners.push_back(graph.floor(leg[k]));
  }
  route.stops.push_back(route.corners.size() - 1);
  for (std::size_t k = 1; k < path.size(); ++k) {
    const int room = graph.workspace(path[k]);
    route.trail.push_back(graph.floor(path[k]));
    route.trailWorkspaces.push_back(room);
    if (std::find(route.rooms.begin(), route.rooms.end(), room) == route.rooms.end())
      route.rooms.push_back(room);
  }
}

WalkRoute planWalkRoute(const Model& model, const Pack& pack, const WalkRouteOptions& options) {
  const Model open = withDoorsOpen(model);
  const RayScene walkScene(open.mesh);
  const WalkGraph graph(pack, open, walkScene);
  const std::vector<std::uint32_t> nodes = largestPart(graph, std::max(2, options.minRooms));
  std::mt19937_64 rng(options.seed);
  std::uint32_t at = nodes[std::uniform_int_distribution<std::size_t>(0, nodes.size() - 1)(rng)];
  WalkRoute route;
  route.corners = {graph.floor(at)};
  route.stops = {0};
  route.trail = {graph.floor(at)};
  route.trailWorkspaces = {graph.workspace(at)};
  route.rooms = {graph.workspace(at)};
  while (route.lengthM < options.minLengthM || int(route.rooms.size()) < options.minRooms) {
    const WalkGraph::Distances distances = graph.distancesFrom(at);
    const std::set<int> entered(route.rooms.begin(), route.rooms.end());
    const std::uint32_t stop = nextStop(graph, distances, nodes, entered, graph.workspace(at), rng);
    appendLeg(graph, WalkGraph::pathTo(distances, stop), route);
    at = stop;
  }
  const RayScene closed(model.mesh);
  std::set<std::string> doors;
  for (std::size_t k = 1; k < route.corners.size(); ++k)
    doorsCrossed(closed, model, route.corners[k - 1], route.corners[k], doors);
  route.openDoors.assign(doors.begin(), doors.end());
  return route;
}

}  // namespace plumb
