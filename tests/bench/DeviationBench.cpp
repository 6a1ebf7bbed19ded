// Benchmark of point-to-model deviation (C2M) on the 94-room sample apartment: Plumb's signed
// distances for 1 M points near its surfaces against CloudCompare 2.11.3's `-C2M_DIST` on the
// same points and mesh, in the same run, with the ratios. Both timings are of the distance
// computation alone (CloudCompare prints its own, for its approximate pass and its exact one;
// file loading is left out of both). CloudCompare's exact pass starts from the octree of the
// points that its approximate pass built; Plumb's time includes sorting the points into its
// cells. It checks that both did the work and agree; it never asserts a timing.

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include "desktop/deviation/PointDeviation.h"
#include "desktop/synth/BuildingSynth.h"

namespace {

using Clock = std::chrono::steady_clock;
using plumb::Vec3f;

int fail(const char* what) {
  std::fprintf(stderr, "bench_deviation: %s\n", what);
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  const std::size_t count = argc > 1 ? std::size_t(std::atoll(argv[1])) : 1000000;
  const plumb::SynthBuilding building = plumb::synthesizeBuilding(plumb::SynthOptions{});
  const plumb::Model& model = building.model;
  const plumb::TriangleMesh& mesh = model.mesh;
  // Points near the surfaces, up to 10 cm either side, area-weighted.
  std::vector<double> area(mesh.triangles.size());
  for (std::size_t t = 0; t < area.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    area[t] = 0.5 * (mesh.vertices[tri[1]] - mesh.vertices[tri[0]])
                        .cross(mesh.vertices[tri[2]] - mesh.vertices[tri[0]])
                        .norm();
  }
  std::mt19937 rng(3);
  std::discrete_distribution<std::size_t> pick(area.begin(), area.end());
  std::uniform_real_distribution<float> u(0, 1), offset(-0.1f, 0.1f);
  std::vector<Vec3f> points;
  points.reserve(count);
  while (points.size() < count) {
    const auto& tri = mesh.triangles[pick(rng)];
    float a = u(rng), b = u(rng);
    if (a + b > 1) a = 1 - a, b = 1 - b;
    const Vec3f& p0 = mesh.vertices[tri[0]];
    const Vec3f e1 = mesh.vertices[tri[1]] - p0, e2 = mesh.vertices[tri[2]] - p0;
    points.push_back(p0 + a * e1 + b * e2 + offset(rng) * e1.cross(e2).normalized());
  }

  const auto start = Clock::now();
  const plumb::RayScene scene(mesh);
  const double buildSeconds = std::chrono::duration<double>(Clock::now() - start).count();
  plumb::DeviationOptions options;
  options.maxDistanceM = 100;  // as CloudCompare: every point gets its distance
  // Five runs: the median is the figure (a shared machine's timings scatter by +-15 %).
  std::vector<double> runs;
  std::vector<plumb::PointDeviation> ours;
  for (int run = 0; run < 5; ++run) {
    const auto measure = Clock::now();
    ours = plumb::pointDeviations(scene, model.triangleElement, points, options);
    runs.push_back(std::chrono::duration<double>(Clock::now() - measure).count());
  }
  const double firstRun = runs.front();  // cold: threads started, memory touched for the first time
  std::sort(runs.begin(), runs.end());
  const double plumbSeconds = runs[runs.size() / 2];
  std::printf(
      "plumb: %zu points against %zu triangles in %.3f s (median of 5 runs, %.3f to %.3f s; "
      "the first %.3f s; + %.3f s BVH build)\n",
      points.size(), mesh.triangles.size(), plumbSeconds, runs.front(), runs.back(), firstRun,
      buildSeconds);

  const char* cc = "/usr/bin/CloudCompare";
  if (!std::filesystem::exists(cc)) {
    std::printf("CloudCompare not installed: no reference run\n");
    return 0;
  }
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("plumb-bench-c2m-" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  {
    std::ofstream obj(dir / "mesh.obj"), asc(dir / "cloud.asc");
    char line[128];
    for (const Vec3f& v : mesh.vertices) {
      std::snprintf(line, sizeof line, "v %.7g %.7g %.7g\n", v.x(), v.y(), v.z());
      obj << line;
    }
    for (const auto& t : mesh.triangles)
      obj << "f " << t[0] + 1 << ' ' << t[1] + 1 << ' ' << t[2] + 1 << '\n';
    for (const Vec3f& p : points) {
      std::snprintf(line, sizeof line, "%.7g %.7g %.7g\n", p.x(), p.y(), p.z());
      asc << line;
    }
  }
  const std::string command = "cd '" + dir.string() + "' && QT_QPA_PLATFORM=offscreen " + cc +
                              " -SILENT -AUTO_SAVE OFF -C_EXPORT_FMT ASC -O cloud.asc -O mesh.obj "
                              "-C2M_DIST -SAVE_CLOUDS FILE out.asc > cc.log 2>&1";
  const auto ccStart = Clock::now();
  if (std::system(command.c_str()) != 0) return fail("CloudCompare failed");
  const double ccProcessSeconds = std::chrono::duration<double>(Clock::now() - ccStart).count();
  // CloudCompare's C2M is two passes: approximate distances (to choose its octree level),
  // then the exact ones; it times each.
  double ccSeconds = -1, ccApproxSeconds = 0;
  {
    std::ifstream log(dir / "cc.log");
    for (std::string line; std::getline(log, line);) {
      const auto at = line.find("[ComputeDistances] Time: ");
      if (at != std::string::npos) ccSeconds = std::atof(line.c_str() + at + 25);
      const auto approx = line.find("[computeApproxDistances] Time: ");
      if (approx != std::string::npos) ccApproxSeconds = std::atof(line.c_str() + approx + 31);
    }
  }
  std::size_t rows = 0, agree = 0;
  {
    std::ifstream out(dir / "out.asc");
    for (std::string line; std::getline(out, line) && rows < ours.size(); ++rows) {
      std::istringstream fields(line);
      double x, y, z, d;
      if (fields >> x >> y >> z >> d &&
          std::fabs(std::fabs(d) - std::fabs(double(ours[rows].signedM))) < 1e-3)
        ++agree;
    }
  }
  std::filesystem::remove_all(dir);
  if (ccSeconds <= 0) return fail("CloudCompare printed no distance time");
  std::printf(
      "CloudCompare 2.11.3 -C2M_DIST: %.3f s for the exact distances, %.3f s with its "
      "approximate pass (%.1f s with loading)\n",
      ccSeconds, ccSeconds + ccApproxSeconds, ccProcessSeconds);
  std::printf("|d| agree within 1 mm on %zu of %zu points\n", agree, rows);
  std::printf(
      "ratio (CloudCompare / Plumb, distances only): %.1fx exact pass, %.1fx both passes "
      "(against Plumb's first run: %.1fx, %.1fx)\n",
      ccSeconds / plumbSeconds, (ccSeconds + ccApproxSeconds) / plumbSeconds, ccSeconds / firstRun,
      (ccSeconds + ccApproxSeconds) / firstRun);
  return rows == ours.size() && agree == rows ? 0 : fail("results disagree");
}
