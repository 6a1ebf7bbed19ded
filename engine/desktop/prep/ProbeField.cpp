#include "desktop/prep/ProbeField.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <cmath>

#include "desktop/prep/SphereDirections.h"

namespace plumb {
namespace {

constexpr int kClassifyDirections = 24;    ///< Plus straight up and straight down.
constexpr double kMaxEscapeShare = 0.25;   ///< More escaping sight lines: outside.
constexpr double kMaxBackFaceShare = 0.5;  ///< More back faces met: inside a solid.

/// Adds the rays it casts to `rays`.
ProbeStatus classify(const RayScene& scene, const SpaceContainment& spaces, const Vec3f& p,
                     const std::vector<Vec3f>& dirs, float clearanceM, std::uint64_t& rays) {
  int escapes = 0, back = 0, hits = 0;
  int inSpace = spaces.empty() ? 0 : -1;  // -1: not asked yet
  for (std::size_t d = 0; d < dirs.size(); ++d) {
    const RayHit hit = scene.intersect(p, dirs[d]);
    ++rays;
    if (!hit.hit()) {
      if (inSpace < 0) inSpace = spaces.spaceAt(p) >= 0 ? 1 : 0;
      if (inSpace == 1 && spaces.boundaryHit(p, dirs[d]).hit()) {
        ++hits;  // the room's own boundary stands in for missing geometry
        continue;
      }
      if (d < 2) return ProbeStatus::Outside;  // nothing above or below
      ++escapes;
      continue;
    }
    ++hits;
    if (!hit.frontFace(dirs[d])) ++back;
  }
  if (escapes > kMaxEscapeShare * double(dirs.size())) return ProbeStatus::Outside;
  if (back > kMaxBackFaceShare * double(hits)) return ProbeStatus::InsideSolid;
  if (scene.closest(p, clearanceM).found()) return ProbeStatus::TooClose;
  return ProbeStatus::Navigable;
}

}  // namespace

std::size_t ProbeField::navigableCount() const {
  std::size_t n = 0;
  for (ProbeStatus s : status) n += s == ProbeStatus::Navigable ? 1 : 0;
  return n;
}

ProbeField placeProbes(const TriangleMesh& mesh, const RayScene& scene,
                       const PackParameters& parameters, const Progress& progress,
                       const SpaceContainment& spaces) {
  if (!(parameters.gridM > 0) || !(parameters.probeM > 0) || parameters.probeM > parameters.gridM)
    throw Error(ErrorCode::InvalidArgument, {},
                "grid and probe spacing must be positive, with probe <= grid");
  ProbeField field;
  Vec3f lo, hi;
  meshBounds(mesh, lo, hi);
  const Vec3f extent = hi - lo;
  const auto cellsAlong = [&](int axis) {
    return std::max(1, int(std::ceil(extent[axis] / parameters.gridM)));
  };
  const Eigen::Vector3i cells(cellsAlong(0), cellsAlong(1), cellsAlong(2));
  const double cellCount = double(cells.x()) * cells.y() * cells.z();
  if (cellCount > 5e7)
    throw Error(ErrorCode::InvalidArgument, {}, "the model is too large for this grid size");
  field.cellsTotal = std::size_t(cellCount);

  // Geometry-presence filter: a cell is kept when a triangle's bounding box reaches into it.
  std::vector<std::uint8_t> occupied(field.cellsTotal, 0);
  const auto cellIndex = [&](int x, int y, int z) {
    return (std::size_t(z) * cells.y() + y) * cells.x() + x;
  };
  const auto cellOf = [&](float v, int axis) {
    return std::clamp(int((v - lo[axis]) / parameters.gridM), 0, cells[axis] - 1);
  };
  for (const Triangle& t : mesh.triangles) {
    Vec3f tlo = mesh.vertices[t[0]], thi = tlo;
    for (int k = 1; k < 3; ++k) {
      tlo = tlo.cwiseMin(mesh.vertices[t[k]]);
      thi = thi.cwiseMax(mesh.vertices[t[k]]);
    }
    for (int z = cellOf(tlo.z(), 2); z <= cellOf(thi.z(), 2); ++z)
      for (int y = cellOf(tlo.y(), 1); y <= cellOf(thi.y(), 1); ++y)
        for (int x = cellOf(tlo.x(), 0); x <= cellOf(thi.x(), 0); ++x)
          occupied[cellIndex(x, y, z)] = 1;
  }
  field.cellM = float(parameters.gridM);
  for (int z = 0; z < cells.z(); ++z)
    for (int y = 0; y < cells.y(); ++y)
      for (int x = 0; x < cells.x(); ++x)
        if (occupied[cellIndex(x, y, z)])
          field.keptCellCorners.push_back(lo + Vec3f(float(x), float(y), float(z)) * field.cellM);
  field.cellsKept = field.keptCellCorners.size();

  // Probes on the vertices of the fine lattice, inside kept cells.
  const Eigen::Vector3i steps = (extent.array() / float(parameters.probeM)).floor().cast<int>() + 1;
  for (int z = 0; z < steps.z(); ++z) {
    for (int y = 0; y < steps.y(); ++y) {
      for (int x = 0; x < steps.x(); ++x) {
        const Vec3f p = lo + Vec3f(float(x), float(y), float(z)) * float(parameters.probeM);
        if (!occupied[cellIndex(cellOf(p.x(), 0), cellOf(p.y(), 1), cellOf(p.z(), 2))]) continue;
        field.positions.push_back(p);
        field.lattice.emplace_back(x, y, z);
      }
    }
  }
  field.status.assign(field.positions.size(), ProbeStatus::Outside);

  std::vector<Vec3f> dirs = {Vec3f::UnitZ(), -Vec3f::UnitZ()};
  for (const Vec3f& d : fibonacciSphere(kClassifyDirections)) dirs.push_back(d);
  const float clearance = float(parameters.probeClearanceM);
  const std::size_t n = field.positions.size();
  const std::size_t chunk = 4096;
  for (std::size_t begin = 0; begin < n; begin += chunk) {
    progress.update("placing probes", double(begin) / double(std::max<std::size_t>(n, 1)));
    const std::size_t end = std::min(n, begin + chunk);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(begin, end, 64), [&](const auto& range) {
      std::uint64_t rays = 0;
      for (std::size_t i = range.begin(); i != range.end(); ++i)
        field.status[i] = classify(scene, spaces, field.positions[i], dirs, clearance, rays);
      scene.countRays(rays);
    });
  }
  return field;
}

}  // namespace plumb
