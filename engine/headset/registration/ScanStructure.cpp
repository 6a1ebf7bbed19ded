#include "headset/registration/ScanStructure.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>

namespace plumb {

PlanStructure planStructure(const std::vector<Vec3f>& normals) {
  PlanStructure out;
  if (normals.empty()) return out;
  Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
  for (const Vec3f& n : normals) {
    const Eigen::Vector2d h(n.x(), n.y());
    scatter += h * h.transpose();
  }
  scatter /= double(normals.size());
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver(scatter);
  out.weakestShare = std::max(0.0, solver.eigenvalues()(0));  // ascending
  // A move along d changes the point-to-plane residuals by n.d: the least-fixed d is the
  // eigenvector of the smaller eigenvalue, along the walls.
  const Eigen::Vector2d slide = solver.eigenvectors().col(0);
  out.slideHeadingDeg = std::fmod(std::atan2(slide.y(), slide.x()) * 180.0 / M_PI + 360.0, 180.0);
  return out;
}

std::string structureGuidance(const PlanStructure& structure, double minShare) {
  if (structure.weakestShare >= minShare) return {};
  return "too little structure: scan the corners, where two walls meet";
}

}  // namespace plumb
