#include "desktop/model/Model.h"

#include <cmath>
#include <limits>

namespace plumb {
namespace {

bool degenerate(const Vec3d& a, const Vec3d& b, const Vec3d& c) {
  return (b - a).cross(c - a).squaredNorm() < 1e-20;
}

/// Float keeps about 0.1 mm up to 1 km from its origin; beyond that, shift by a rounded offset.
Vec3d chooseOrigin(const std::vector<Vec3d>& vertices) {
  if (vertices.empty()) return Vec3d::Zero();
  Vec3d lo = Vec3d::Constant(std::numeric_limits<double>::infinity());
  Vec3d hi = -lo;
  for (const Vec3d& v : vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  if (lo.cwiseAbs().maxCoeff() < 1000.0 && hi.cwiseAbs().maxCoeff() < 1000.0) return Vec3d::Zero();
  const Vec3d centre = 0.5 * (lo + hi);
  return {std::round(centre.x()), std::round(centre.y()), std::round(centre.z())};
}

}  // namespace

std::uint32_t ModelBuilder::addElement(ModelElement element) {
  elements_.push_back(std::move(element));
  return std::uint32_t(elements_.size() - 1);
}

void ModelBuilder::addTriangles(std::uint32_t element, const std::vector<Vec3d>& vertices,
                                const std::vector<std::uint32_t>& indices) {
  const auto base = std::uint32_t(vertices_.size());
  vertices_.insert(vertices_.end(), vertices.begin(), vertices.end());
  for (std::size_t t = 0; t + 2 < indices.size(); t += 3) {
    const std::uint32_t a = indices[t], b = indices[t + 1], c = indices[t + 2];
    if (a >= vertices.size() || b >= vertices.size() || c >= vertices.size()) continue;
    if (degenerate(vertices[a], vertices[b], vertices[c])) continue;
    triangles_.push_back({base + a, base + b, base + c});
    triangleElement_.push_back(element);
  }
}

void ModelBuilder::addSpace(ModelSpace space, const std::vector<Vec3d>& vertices,
                            const std::vector<std::uint32_t>& indices) {
  spaces_.push_back({std::move(space), vertices, indices});
}

Model ModelBuilder::build(std::string path, std::string format) {
  Model model;
  model.path = std::move(path);
  model.format = std::move(format);
  model.origin = chooseOrigin(vertices_);
  model.mesh.vertices.reserve(vertices_.size());
  for (const Vec3d& v : vertices_)
    model.mesh.vertices.emplace_back((v - model.origin).cast<float>());
  model.mesh.triangles = std::move(triangles_);
  model.triangleElement = std::move(triangleElement_);
  model.elements = std::move(elements_);
  for (PendingSpace& pending : spaces_) {
    ModelSpace space = std::move(pending.space);
    for (const Vec3d& v : pending.vertices)
      space.mesh.vertices.emplace_back((v - model.origin).cast<float>());
    for (std::size_t t = 0; t + 2 < pending.indices.size(); t += 3) {
      const std::uint32_t a = pending.indices[t], b = pending.indices[t + 1],
                          c = pending.indices[t + 2];
      if (a >= pending.vertices.size() || b >= pending.vertices.size() ||
          c >= pending.vertices.size())
        continue;
      if (degenerate(pending.vertices[a], pending.vertices[b], pending.vertices[c])) continue;
      space.mesh.triangles.push_back({a, b, c});
    }
    model.spaces.push_back(std::move(space));
  }
  vertices_.clear();
  spaces_.clear();
  return model;
}

void meshBounds(const TriangleMesh& mesh, Vec3f& lo, Vec3f& hi) {
  lo = Vec3f::Constant(std::numeric_limits<float>::infinity());
  hi = -lo;
  for (const Triangle& t : mesh.triangles) {
    for (std::uint32_t i : t) {
      lo = lo.cwiseMin(mesh.vertices[i]);
      hi = hi.cwiseMax(mesh.vertices[i]);
    }
  }
}

std::vector<Eigen::AlignedBox3f> elementBounds(const Model& model) {
  std::vector<Eigen::AlignedBox3f> boxes(model.elements.size());
  const TriangleMesh& mesh = model.mesh;
  for (std::size_t t = 0; t < mesh.triangles.size() && t < model.triangleElement.size(); ++t) {
    const std::uint32_t e = model.triangleElement[t];
    if (e >= boxes.size()) continue;
    for (std::uint32_t v : mesh.triangles[t]) boxes[e].extend(mesh.vertices[v]);
  }
  return boxes;
}

}  // namespace plumb
