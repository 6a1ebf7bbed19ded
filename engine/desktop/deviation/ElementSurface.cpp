#include "desktop/deviation/ElementSurface.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <unordered_map>
#include <unordered_set>

namespace plumb {
namespace {

struct CellKey {
  int a, b, c;
  bool operator==(const CellKey& o) const { return a == o.a && b == o.b && c == o.c; }
};
struct CellHash {
  std::size_t operator()(const CellKey& k) const {
    return std::size_t(k.a) * 73856093u ^ std::size_t(k.b) * 19349663u ^
           std::size_t(k.c) * 83492791u;
  }
};

CellKey cellOf(const Vec3f& p, float size) {
  return {int(std::floor(p.x() / size)), int(std::floor(p.y() / size)),
          int(std::floor(p.z() / size))};
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  const auto mid = v.begin() + std::ptrdiff_t(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

/// In-plane axes of a face with unit normal n: u horizontal for walls.
std::pair<Vec3d, Vec3d> planeAxes(const Vec3d& n) {
  Vec3d u = std::fabs(n.z()) < 0.9 ? Vec3d::UnitZ().cross(n) : Vec3d::UnitX().cross(n);
  u.normalize();
  return {u, n.cross(u)};
}

constexpr double kGapQuantile = 0.9;
/// A direction of an element's displacement is measured when faces holding this share of its
/// points (relative to the best-seen direction) face along it.
constexpr double kConstrainedShare = 0.15;

}  // namespace

FlatnessVerdict flatnessVerdict(const Flatness& f, double limitM) {
  if (limitM <= 0 || f.gapM < 0) return FlatnessVerdict::NotJudged;
  if (f.gapM <= limitM + f.noiseM) return FlatnessVerdict::Flat;
  const double doubt = f.noiseM > limitM ? 2 * f.noiseM : f.noiseM;
  return f.gapM > limitM + doubt ? FlatnessVerdict::NotFlat : FlatnessVerdict::Doubtful;
}

Flatness straightedgeFlatness(const std::vector<Vec3f>& points,
                              const std::vector<float>& deviationsM,
                              const std::vector<Vec3f>& normals, double spacingM, double cellM) {
  Flatness out;
  if (points.empty()) return out;
  // The main face: the largest group of points whose triangles share a plane (normal to ~3
  // degrees, offset to 2 cm).
  std::map<std::array<int, 4>, std::vector<std::size_t>> faces;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Vec3f& n = normals[i];
    const float offset = n.dot(points[i]) - deviationsM[i];
    faces[{int(std::lround(n.x() * 20)), int(std::lround(n.y() * 20)), int(std::lround(n.z() * 20)),
           int(std::lround(offset / 0.02f))}]
        .push_back(i);
  }
  const auto face = std::max_element(faces.begin(), faces.end(), [](const auto& a, const auto& b) {
    return a.second.size() < b.second.size();
  });
  const std::vector<std::size_t>& members = face->second;
  Vec3d normal = Vec3d::Zero();
  for (std::size_t i : members) normal += normals[i].cast<double>();
  normal.normalize();
  const auto [u, v] = planeAxes(normal);
  // Cells on the face, each with the median deviation of its points.
  std::map<std::pair<int, int>, std::vector<double>> cells;
  for (std::size_t i : members) {
    const Vec3d p = points[i].cast<double>();
    cells[{int(std::floor(p.dot(u) / cellM)), int(std::floor(p.dot(v) / cellM))}].push_back(
        deviationsM[i]);
  }
  std::map<std::pair<int, int>, double> height;
  std::vector<double> spread;
  std::size_t counted = 0, members3 = 0;
  for (const auto& [key, values] : cells) {
    if (values.size() < 3) continue;
    const double m = median(values);
    height[key] = m;
    for (double x : values) spread.push_back(std::fabs(x - m));
    counted += values.size();
    ++members3;
  }
  if (height.size() < 3) return out;
  const double pointSigma = 1.4826 * median(spread);
  const double cellSigma = 1.2533 * pointSigma / std::sqrt(double(counted) / double(members3));
  // The gap at a middle support against the line between the end supports has the variance of
  // one cell plus at most half of another: three standard deviations of that is the noise.
  out.noiseM = 3.0 * cellSigma * std::sqrt(1.5);
  const int span = std::max(2, int(std::lround(spacingM / cellM)));
  std::vector<double> gaps;
  for (const auto& [a, ha] : height) {
    for (const auto& step : {std::pair<int, int>{span, 0}, std::pair<int, int>{0, span}}) {
      const auto b = height.find({a.first + step.first, a.second + step.second});
      if (b == height.end()) continue;
      double gap = 0;
      bool any = false;
      for (int k = 1; k < span; ++k) {
        const auto m =
            height.find({a.first + step.first * k / span, a.second + step.second * k / span});
        if (m == height.end()) continue;
        const double t = double(k) / span;
        gap = std::max(gap, std::fabs(m->second - (ha + (b->second - ha) * t)));
        any = true;
      }
      if (!any) continue;
      gaps.push_back(gap);
    }
  }
  out.placements = gaps.size();
  if (gaps.size() < 3) return out;
  // A high percentile rather than the very largest gap: single placements over clutter
  // touching the surface or multipath in a corner are not the surface's undulation.
  const auto at = gaps.begin() + std::ptrdiff_t(double(gaps.size() - 1) * kGapQuantile);
  std::nth_element(gaps.begin(), at, gaps.end());
  out.gapM = *at;
  return out;
}

Vec3d elementDisplacement(const std::vector<Vec3f>& normals,
                          const std::vector<float>& deviationsM) {
  std::map<std::array<int, 3>, std::vector<std::size_t>> faces;
  for (std::size_t i = 0; i < normals.size(); ++i) {
    const Vec3f& n = normals[i];
    faces[{int(std::lround(n.x() * 10)), int(std::lround(n.y() * 10)),
           int(std::lround(n.z() * 10))}]
        .push_back(i);
  }
  Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
  Vec3d b = Vec3d::Zero();
  for (const auto& [key, members] : faces) {
    Vec3d n = Vec3d::Zero();
    std::vector<double> d;
    for (std::size_t i : members) {
      n += normals[i].cast<double>();
      d.push_back(deviationsM[i]);
    }
    n.normalize();
    const double w = double(members.size());
    a += w * n * n.transpose();
    b += w * median(d) * n;
  }
  // Unconstrained directions (the length of a wall seen on one face) have no information.
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(a);
  Vec3d t = Vec3d::Zero();
  const double largest = eigen.eigenvalues().maxCoeff();
  for (int k = 0; k < 3; ++k) {
    if (!(eigen.eigenvalues()[k] > kConstrainedShare * largest)) continue;
    const Vec3d axis = eigen.eigenvectors().col(k);
    t += axis * (axis.dot(b) / eigen.eigenvalues()[k]);
  }
  return t;
}

double PoseUncertainty::sigmaAlong(const Vec3d& at, const Vec3d& normal) const {
  Eigen::Matrix<double, 6, 1> j;
  j.head<3>() = (at - centre).cross(normal);
  j.tail<3>() = normal;
  return std::sqrt(std::max(0.0, double(j.transpose() * covariance * j)));
}

double PoseUncertainty::absorbedShare(std::uint32_t element, const Vec3d& at,
                                      const Vec3d& normal) const {
  const auto sum = elementJacobians.find(element);
  if (sum == elementJacobians.end()) return 0;
  Eigen::Matrix<double, 6, 1> j;
  j.head<3>() = (at - centre).cross(normal);
  j.tail<3>() = normal;
  // A unit shift of the element's correspondences moves the fitted pose by I^+ b; the element's
  // own surface then moves with it by j . I^+ b.
  return std::clamp(double(j.transpose() * inverseInformation * sum->second), 0.0, 1.0);
}

PoseUncertainty poseUncertainty(const std::vector<Vec3f>& points, const std::vector<Vec3f>& normals,
                                const std::vector<float>& residualsM,
                                const std::vector<std::uint32_t>& elements, float voxelM) {
  PoseUncertainty out;
  std::unordered_set<CellKey, CellHash> taken;
  std::vector<std::size_t> chosen;
  for (std::size_t i = 0; i < points.size(); ++i)
    if (taken.insert(cellOf(points[i], voxelM)).second) chosen.push_back(i);
  if (chosen.size() < 6) {
    out.covariance = Eigen::Matrix<double, 6, 6>::Identity() * 1e6;
    return out;
  }
  for (std::size_t i : chosen) out.centre += points[i].cast<double>();
  out.centre /= double(chosen.size());
  std::vector<double> r;
  r.reserve(chosen.size());
  for (std::size_t i : chosen) r.push_back(residualsM[i]);
  const double m = median(r);
  for (double& x : r) x = std::fabs(x - m);
  out.residualSigmaM = 1.4826 * median(r);
  Eigen::Matrix<double, 6, 6> information = Eigen::Matrix<double, 6, 6>::Zero();
  for (std::size_t i : chosen) {
    Eigen::Matrix<double, 6, 1> j;
    const Vec3d n = normals[i].cast<double>();
    j.head<3>() = (points[i].cast<double>() - out.centre).cross(n);
    j.tail<3>() = n;
    information += j * j.transpose();
    if (i < elements.size()) {
      auto [at, inserted] =
          out.elementJacobians.try_emplace(elements[i], Eigen::Matrix<double, 6, 1>::Zero());
      at->second += j;
    }
  }
  out.correspondences = chosen.size();
  // A direction the correspondences do not constrain (a scan of one flat wall slides along it)
  // has no information: its variance is left huge rather than inverted from noise.
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> eigen(information);
  const Eigen::Matrix<double, 6, 1> values = eigen.eigenvalues();
  Eigen::Matrix<double, 6, 1> inverse, pseudoInverse;
  for (int k = 0; k < 6; ++k) {
    const bool constrained = values[k] > 1e-9 * values.maxCoeff();
    inverse[k] = constrained ? 1.0 / values[k] : 1e6;
    pseudoInverse[k] = constrained ? 1.0 / values[k] : 0.0;
  }
  out.inverseInformation =
      eigen.eigenvectors() * pseudoInverse.asDiagonal() * eigen.eigenvectors().transpose();
  out.covariance = out.residualSigmaM * out.residualSigmaM * eigen.eigenvectors() *
                   inverse.asDiagonal() * eigen.eigenvectors().transpose();
  return out;
}

std::vector<VisibleArea> visibleAreas(const RayScene& scene,
                                      const std::vector<std::uint32_t>& triangleElement,
                                      const std::vector<std::vector<Vec3f>>& elementPoints,
                                      const std::vector<Vec3f>& viewpoints, float rangeM,
                                      float sampleM) {
  const TriangleMesh& mesh = scene.mesh();
  std::vector<VisibleArea> out(elementPoints.size());
  // Distinct sensor positions (a sweep from one standing point has few).
  std::vector<Vec3f> eyes;
  {
    std::unordered_set<CellKey, CellHash> seen;
    for (const Vec3f& v : viewpoints)
      if (seen.insert(cellOf(v, 0.25f)).second) eyes.push_back(v);
    if (eyes.size() > 24) {
      std::vector<Vec3f> kept;
      for (std::size_t k = 0; k < 24; ++k) kept.push_back(eyes[k * eyes.size() / 24]);
      eyes.swap(kept);
    }
  }
  std::vector<std::unordered_set<CellKey, CellHash>> occupied(elementPoints.size());
  for (std::size_t e = 0; e < elementPoints.size(); ++e)
    for (const Vec3f& p : elementPoints[e]) occupied[e].insert(cellOf(p, sampleM));
  std::vector<std::uint32_t> triangles;
  for (std::uint32_t t = 0; t < mesh.triangles.size(); ++t)
    if (t < triangleElement.size() && triangleElement[t] < elementPoints.size())
      triangles.push_back(t);
  std::vector<double> visible(triangles.size(), 0.0), observed(triangles.size(), 0.0);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, triangles.size(), 16), [&](const auto& r) {
    for (std::size_t k = r.begin(); k != r.end(); ++k) {
      const std::uint32_t t = triangles[k];
      const std::uint32_t e = triangleElement[t];
      const Triangle& tri = mesh.triangles[t];
      const Vec3f a = mesh.vertices[tri[0]], ab = mesh.vertices[tri[1]] - a,
                  ac = mesh.vertices[tri[2]] - a;
      const float area = 0.5f * ab.cross(ac).norm();
      if (area <= 0) continue;
      const Vec3f lo = a.cwiseMin(a + ab).cwiseMin(a + ac),
                  hi = a.cwiseMax(a + ab).cwiseMax(a + ac);
      bool inRange = false;
      for (const Vec3f& eye : eyes)
        inRange = inRange || (eye - eye.cwiseMax(lo).cwiseMin(hi)).norm() <= rangeM;
      if (!inRange) continue;
      const float longest = std::max({ab.norm(), ac.norm(), (ac - ab).norm()});
      const int n = std::max(1, int(std::ceil(longest / sampleM)));
      const double sampleArea = double(area) / double(n * n);
      const auto sample = [&](float s, float q) {
        const Vec3f p = a + ab * (s / float(n)) + ac * (q / float(n));
        bool sees = false;
        for (const Vec3f& eye : eyes) {
          const Vec3f line = p - eye;
          const float distance = line.norm();
          if (distance > rangeM || distance < 0.05f) continue;
          if (!scene.occluded(eye, line / distance, distance - 0.01f)) {
            sees = true;
            break;
          }
        }
        if (!sees) return;
        visible[k] += sampleArea;
        const CellKey c = cellOf(p, sampleM);
        for (int dx = -1; dx <= 1; ++dx)
          for (int dy = -1; dy <= 1; ++dy)
            for (int dz = -1; dz <= 1; ++dz)
              if (occupied[e].count({c.a + dx, c.b + dy, c.c + dz})) {
                observed[k] += sampleArea;
                return;
              }
      };
      // The triangle cut into n*n similar small triangles, one sample at each centroid.
      for (int i = 0; i < n; ++i)
        for (int j = 0; i + j < n; ++j) {
          sample(float(i) + 1.0f / 3, float(j) + 1.0f / 3);
          if (i + j < n - 1) sample(float(i) + 2.0f / 3, float(j) + 2.0f / 3);
        }
    }
  });
  for (std::size_t k = 0; k < triangles.size(); ++k) {
    VisibleArea& v = out[triangleElement[triangles[k]]];
    v.visibleM2 += visible[k];
    v.observedM2 += observed[k];
  }
  return out;
}

}  // namespace plumb
