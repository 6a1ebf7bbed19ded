#pragma once
// Where a person can walk in a building: a graph whose nodes are places to stand (the floor
// below the pack's probes, or a stair's tread) and whose edges are straight steps between them that
// keep a body's width and height clear and a floor underfoot all the way (a stair's treads count; a
// drop or a wall does not). Doors count as open: the scene it is built on leaves their leaves out.
//
// Frame: the model's mesh frame (BIM relative to the model origin), metres, Z up.

#include <cstdint>
#include <vector>

#include "desktop/model/Model.h"
#include "desktop/raycast/RayScene.h"
#include "headset/pack/Pack.h"

namespace plumb {

struct WalkGraphOptions {
  float stepM = 2.0f;  ///< Longest edge.
  float bodyHalfWidthM = 0.22f;
  float headroomM = 1.75f;        ///< Clear height above the floor along an edge.
  float riseRatio = 0.75f;        ///< Steepest climb (a stair's rise over its going).
  float floorToleranceM = 0.25f;  ///< Floor underfoot within this of the straight line.
};

class WalkGraph {
 public:
  struct Edge {
    std::uint32_t to = 0;
    float lengthM = 0;
  };

  /// Builds the graph on `walkScene`, the scene of `walkModel` (the building with its doors
  /// open), from the probes of every workspace of `pack`.
  WalkGraph(const Pack& pack, const Model& walkModel, const RayScene& walkScene,
            const WalkGraphOptions& options = {});

  std::size_t nodeCount() const { return floors_.size(); }
  const Vec3f& floor(std::uint32_t node) const { return floors_[node]; }
  int workspace(std::uint32_t node) const { return workspace_[node]; }
  const std::vector<Edge>& edges(std::uint32_t node) const { return edges_[node]; }
  /// Nodes in the same connected part as `node` share its label.
  std::uint32_t component(std::uint32_t node) const { return component_[node]; }

  /// Shortest walking distance from `from` to every node (infinity where unreachable) and the
  /// node each is reached from.
  struct Distances {
    std::vector<float> metres;
    std::vector<std::uint32_t> previous;
  };
  Distances distancesFrom(std::uint32_t from) const;
  /// The nodes from `from` to `to` along `distances` (computed from `from`); `to` must be
  /// reachable (a finite distance).
  static std::vector<std::uint32_t> pathTo(const Distances& distances, std::uint32_t to);
  /// True when the straight step from `a` to `b` (floor points) is walkable.
  bool walkable(const Vec3f& a, const Vec3f& b) const;

 private:
  void addNodes(const Pack& pack, const Model& walkModel);
  void addEdges();
  void labelComponents();

  const RayScene& scene_;
  WalkGraphOptions options_;
  std::vector<Vec3f> floors_;
  std::vector<int> workspace_;
  std::vector<std::vector<Edge>> edges_;
  std::vector<std::uint32_t> component_;
};

}  // namespace plumb
