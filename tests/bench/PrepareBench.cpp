// Benchmark of site preparation on the 94-room sample apartment:
// - `plumb prepare` as a user runs it: wall time, per-stage seconds and peak memory (RSS);
// - Embree throughput of Plumb's shell casting against a bare Embree loop over the same scene
//   and the same rays, in the same run, with the ratio.
// It prints figures; it asserts only that the work was done (never a timing).

#include <embree3/rtcore.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "desktop/import/ModelImporter.h"
#include "desktop/prep/ShellSampler.h"
#include "desktop/prep/SphereDirections.h"
#include "desktop/raycast/RayScene.h"
#include "desktop/synth/BuildingSynth.h"
#include "desktop/synth/GlbWriter.h"

namespace {

using Clock = std::chrono::steady_clock;
using plumb::Vec3f;

double secondsSince(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

struct ChildRun {
  int status = -1;
  double seconds = 0;
  long peakRssKb = 0;
  std::string out;
};

ChildRun runChild(const std::vector<std::string>& args, const std::string& stdoutFile) {
  ChildRun run;
  const auto start = Clock::now();
  const pid_t pid = fork();
  if (pid == 0) {
    FILE* f = std::freopen(stdoutFile.c_str(), "w", stdout);
    (void)f;
    std::vector<char*> argv;
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(argv[0], argv.data());
    _exit(127);
  }
  int status = 0;
  rusage usage{};
  wait4(pid, &status, 0, &usage);
  run.seconds = secondsSince(start);
  run.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  run.peakRssKb = usage.ru_maxrss;
  std::ifstream in(stdoutFile);
  std::stringstream text;
  text << in.rdbuf();
  run.out = text.str();
  return run;
}

std::vector<Vec3f> readProbes(const std::string& csv) {
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  std::vector<Vec3f> probes;
  while (std::getline(in, line)) {
    float x, y, z;
    int w;
    if (std::sscanf(line.c_str(), "%f,%f,%f,%d", &x, &y, &z, &w) == 4 && w >= 0)
      probes.emplace_back(x, y, z);
  }
  return probes;
}

/// The bare loop: an Embree scene of the same mesh, rtcIntersect1 over the same rays, the
/// same TBB threads, nothing else.
double bareEmbreeRaysPerSecond(const plumb::TriangleMesh& mesh, const std::vector<Vec3f>& origins,
                               const std::vector<Vec3f>& directions, int raysPerOrigin) {
  RTCDevice device = rtcNewDevice(nullptr);
  RTCScene scene = rtcNewScene(device);
  rtcSetSceneBuildQuality(scene, RTC_BUILD_QUALITY_HIGH);
  RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
  rtcSetSharedGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, mesh.vertices.data(),
                             0, sizeof(Vec3f), mesh.vertices.size());
  rtcSetSharedGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, mesh.triangles.data(),
                             0, sizeof(plumb::Triangle), mesh.triangles.size());
  rtcCommitGeometry(g);
  rtcAttachGeometry(scene, g);
  rtcReleaseGeometry(g);
  rtcCommitScene(scene);
  std::vector<float> tfar(directions.size());
  const auto start = Clock::now();
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, origins.size(), 4), [&](const auto& range) {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    for (std::size_t p = range.begin(); p != range.end(); ++p) {
      for (int r = 0; r < raysPerOrigin; ++r) {
        const std::size_t k = p * std::size_t(raysPerOrigin) + std::size_t(r);
        RTCRayHit rh{};
        rh.ray.org_x = origins[p].x();
        rh.ray.org_y = origins[p].y();
        rh.ray.org_z = origins[p].z();
        rh.ray.dir_x = directions[k].x();
        rh.ray.dir_y = directions[k].y();
        rh.ray.dir_z = directions[k].z();
        rh.ray.tfar = std::numeric_limits<float>::infinity();
        rh.ray.mask = ~0u;
        rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
        rtcIntersect1(scene, &context, &rh);
        tfar[k] = rh.hit.geomID == RTC_INVALID_GEOMETRY_ID ? -1.0f : rh.ray.tfar;
      }
    }
  });
  const double seconds = secondsSince(start);
  rtcReleaseScene(scene);
  rtcReleaseDevice(device);
  return double(directions.size()) / seconds;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string cli = argc > 1 ? argv[1] : PLUMB_CLI;
  char dirTemplate[] = "/tmp/plumb-bench-XXXXXX";
  const std::string dir = mkdtemp(dirTemplate);
  plumb::SynthOptions options;
  options.kind = plumb::SynthKind::Apartment;
  const plumb::SynthBuilding building = plumb::synthesizeBuilding(options);
  const std::string model = dir + "/model.glb";
  plumb::writeGlb(building.model, model);
  const std::string pack = dir + "/site.plumbpack", csv = dir + "/probes.csv";

  std::printf("== plumb prepare, %zu-room apartment (%zu triangles), %u threads\n",
              building.rooms.size(), building.model.mesh.triangles.size(),
              std::thread::hardware_concurrency());
  const ChildRun run =
      runChild({cli, "prepare", model, "-o", pack, "--json", "-q", "--export-probes", csv},
               dir + "/prepare.json");
  if (run.status != 0) {
    std::fprintf(stderr, "plumb prepare failed (status %d)\n", run.status);
    return 1;
  }
  std::printf("wall %.2f s, peak RSS %.0f MB\n%s\n", run.seconds, run.peakRssKb / 1024.0,
              run.out.c_str());

  // Ray throughput: Plumb's shell sampler against the bare loop, same scene, same rays.
  const plumb::Model imported = plumb::importModel(model);
  const plumb::RayScene scene(imported.mesh);
  std::vector<Vec3f> probes = readProbes(csv);
  for (Vec3f& p : probes) p -= imported.origin.cast<float>();
  plumb::PackParameters parameters;
  std::vector<std::uint64_t> seeds(probes.size());
  for (std::size_t i = 0; i < seeds.size(); ++i) seeds[i] = plumb::mixSeed(i);
  const std::vector<Vec3f> lattice = plumb::fibonacciSphere(parameters.rays);
  std::vector<Vec3f> directions(probes.size() * lattice.size());
  for (std::size_t p = 0; p < probes.size(); ++p) {
    const Eigen::Matrix3f rotation = plumb::randomRotation(seeds[p]);
    for (std::size_t r = 0; r < lattice.size(); ++r)
      directions[p * lattice.size() + r] = rotation * lattice[r];
  }
  double best = 0, bestBare = 0;
  std::size_t hits = 0;
  for (int repeat = 0; repeat < 3; ++repeat) {
    const auto start = Clock::now();
    const plumb::ShellSamples shell = plumb::sampleShell(scene, probes, seeds, parameters);
    best = std::max(best, double(directions.size()) / secondsSince(start));
    hits = shell.points.size();
    bestBare = std::max(
        bestBare, bareEmbreeRaysPerSecond(imported.mesh, probes, directions, parameters.rays));
  }
  std::printf("== Embree throughput, %zu probes x %d rays = %zu rays (%zu front hits), best of 3\n",
              probes.size(), parameters.rays, directions.size(), hits);
  std::printf("  %-28s %8.2f M rays/s\n  %-28s %8.2f M rays/s\n  ratio plumb / bare: %.3f\n",
              "plumb shell sampler", best / 1e6, "bare Embree loop", bestBare / 1e6,
              best / bestBare);
  std::printf(
      "{\"prepareWallSeconds\": %.3f, \"peakRssMB\": %.1f, \"plumbRaysPerSecond\": %.0f, "
      "\"bareRaysPerSecond\": %.0f, \"throughputRatio\": %.4f}\n",
      run.seconds, run.peakRssKb / 1024.0, best, bestBare, best / bestBare);
  std::string cleanup = "rm -rf " + dir;
  return std::system(cleanup.c_str()) == 0 && hits > 0 ? 0 : 1;
}
