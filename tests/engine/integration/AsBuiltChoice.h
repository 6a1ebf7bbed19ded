#pragma once
// What the as-built tests change and how they judge it: the direction a wall faces, the
// elements a clean sweep observed well enough to change, and what a review flags.

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Eigenvalues>

#include "desktop/deviation/ElementReview.h"
#include "desktop/model/Model.h"

namespace plumb::test {

inline bool flagged(const ElementReview& r) {
  return r.status == ElementStatus::OutOfTolerance || r.status == ElementStatus::Missing;
}

/// The horizontal direction a wall faces: the principal axis of its vertical faces' normals,
/// weighted by area (a face cut by openings is many triangles, its ends few and small), turned
/// the way its largest vertical triangle faces.
inline Vec3f wallNormal(const Model& model, std::uint32_t element) {
  Eigen::Matrix2f tensor = Eigen::Matrix2f::Zero();
  Eigen::Vector2f largest = Eigen::Vector2f::UnitX();
  float largestArea = 0;
  for (std::size_t t = 0; t < model.mesh.triangles.size(); ++t) {
    if (model.triangleElement[t] != element) continue;
    const Triangle& tri = model.mesh.triangles[t];
    const Vec3f& a = model.mesh.vertices[tri[0]];
    const Vec3f n = (model.mesh.vertices[tri[1]] - a).cross(model.mesh.vertices[tri[2]] - a);
    if (std::fabs(n.z()) >= 0.1f * n.norm() || n.norm() <= 0) continue;
    const Eigen::Vector2f h = n.head<2>().normalized();
    tensor += 0.5f * n.norm() * h * h.transpose();  // area x the normal's outer product
    if (n.norm() > largestArea) largestArea = n.norm(), largest = h;
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2f> solver(tensor);
  Eigen::Vector2f axis = solver.eigenvectors().col(1);  // the largest eigenvalue's
  if (axis.dot(largest) < 0) axis = -axis;
  return Vec3f(axis.x(), axis.y(), 0).normalized();
}

/// The first `count` elements of `type` that the as-designed sweep found within tolerance,
/// best observed first.
inline std::vector<std::uint32_t> wellObserved(const Model& model,
                                               const std::vector<ElementReview>& clean,
                                               const std::string& type, std::size_t count) {
  std::vector<std::uint32_t> found;
  for (std::uint32_t e = 0; e < model.elements.size(); ++e)
    if (clean[e].status == ElementStatus::Within && model.elements[e].type == type &&
        clean[e].observedShare > 0.3)
      found.push_back(e);
  std::sort(found.begin(), found.end(), [&](std::uint32_t a, std::uint32_t b) {
    return clean[a].expectedRays > clean[b].expectedRays;
  });
  if (found.size() > count) found.resize(count);
  return found;
}

}  // namespace plumb::test
