#pragma once
// Ray casting and closest-point queries over a triangle mesh. Embree is hidden behind this one
// interface: no Embree type appears here, so the rest of Plumb never sees it.
//
// All queries are thread-safe once the scene is built. Coordinates are those of the mesh given
// (Plumb passes meshes relative to the model origin).

#include <array>
#include <atomic>
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include "desktop/model/Model.h"

namespace plumb {

constexpr std::uint32_t kNoTriangle = std::numeric_limits<std::uint32_t>::max();

struct RayHit {
  float distance = std::numeric_limits<float>::infinity();  ///< Along the unit direction.
  std::uint32_t triangle = kNoTriangle;
  Vec3f normal = Vec3f::Zero();  ///< Unit geometric normal of the triangle (CCW front).
  bool hit() const { return triangle != kNoTriangle; }
  /// True when the ray met the triangle's front face.
  bool frontFace(const Vec3f& direction) const { return normal.dot(direction) < 0.0f; }
};

struct ClosestPoint {
  Vec3f point = Vec3f::Zero();
  float distance = std::numeric_limits<float>::infinity();
  std::uint32_t triangle = kNoTriangle;
  /// Another triangle as near (within 0.1 mm) sees the query from its other side: coincident
  /// faces, such as a wall standing on a slab, where the side of the query is ambiguous.
  bool opposedTie = false;
  bool found() const { return triangle != kNoTriangle; }
};

class RayScene {
 public:
  /// Builds the acceleration structure (Embree BVH) for `mesh`, which is copied.
  explicit RayScene(const TriangleMesh& mesh);
  ~RayScene();
  RayScene(const RayScene&) = delete;
  RayScene& operator=(const RayScene&) = delete;

  /// First hit of the ray origin + t * direction (unit), for t in [0, maxDistance].
  RayHit intersect(const Vec3f& origin, const Vec3f& direction,
                   float maxDistance = std::numeric_limits<float>::infinity()) const;
  /// True when anything lies on the segment origin + t * direction, t in [0, maxDistance].
  bool occluded(const Vec3f& origin, const Vec3f& direction, float maxDistance) const;
  /// The nearest point of the mesh within `maxDistance` of `query`.
  ClosestPoint closest(const Vec3f& query,
                       float maxDistance = std::numeric_limits<float>::infinity()) const;

  /// Rays cast so far, for throughput figures. intersect and occluded do not count (a counter
  /// touched on every ray costs ~10 % of Embree's throughput); callers add their rays in bulk.
  std::uint64_t raysCast() const { return raysCast_.load(std::memory_order_relaxed); }
  void countRays(std::uint64_t rays) const { raysCast_.fetch_add(rays, std::memory_order_relaxed); }
  const TriangleMesh& mesh() const { return mesh_; }
  /// Unit normal of triangle `t` (counter-clockwise front), as RayHit::normal gives it.
  const Vec3f& unitNormal(std::uint32_t t) const;

 private:
  struct Impl;
  TriangleMesh mesh_;
  std::unique_ptr<Impl> impl_;
  mutable std::atomic<std::uint64_t> raysCast_{0};
};

}  // namespace plumb
