// Fallback registration, measured (the QR markers issue's must-shows), on simulated sessions
// with known ground truth:
//  1. QR only: a 15 cm code seen at 0, 30, 45 and 60 degrees from 0.5 to 2 m; the error of
//     content 10 m further on after walking there (the VIO drift of the walk included), set
//     beside the seed's QR figures (lateral 8.00 cm, vertical 9.98 cm).
//  2. Geometry only, QR only and hybrid on the same sweeps: the symmetric room (which geometry
//     alone reports as ambiguous) and four rooms of the generated lab.
// It checks that the work was done (codes decoded, poses produced); it never asserts a figure.

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "desktop/markers/MarkerPlacement.h"
#include "desktop/prep/SitePreparation.h"
#include "desktop/raycast/RayScene.h"
#include "desktop/sim/PvRenderer.h"
#include "desktop/sim/SensorSimulator.h"
#include "engine/desktop/BoxModels.h"
#include "engine/integration/ContentError.h"
#include "engine/integration/LabSite.h"
#include "headset/capture/ScanFusion.h"
#include "headset/markers/HybridRegistration.h"

namespace {

using namespace plumb;

constexpr double kWalkM = 10.0;        ///< To the second room, as in the seed's user study.
constexpr double kWalkSeconds = 10.0;  ///< At 1 m/s.

using Error = test::ContentError;

/// The VIO drift of a 10 s walk (the simulator's random walk: 2 mm/sqrt(s), 0.03 deg/sqrt(s)),
/// applied to the world frame about where the walk began.
Eigen::Matrix4d walkDrift(std::mt19937_64& rng, const Vec3d& start) {
  std::normal_distribution<double> position(0, 0.002 * std::sqrt(kWalkSeconds));
  std::normal_distribution<double> heading(0, 0.03 * std::sqrt(kWalkSeconds) * M_PI / 180);
  Eigen::Matrix4d turn = Eigen::Matrix4d::Identity();
  turn.topLeftCorner<3, 3>() = Eigen::AngleAxisd(heading(rng), Vec3d::UnitZ()).toRotationMatrix();
  turn.topRightCorner<3, 1>() = start - turn.topLeftCorner<3, 3>() * start +
                                Vec3d(position(rng), position(rng), position(rng));
  return turn;
}

/// Where content 10 m ahead of `standing` (along the marker's wall) lands with `estimate`
/// instead of `truth`, after the walk's drift.
Error contentError(const Eigen::Matrix4d& estimate, const Eigen::Matrix4d& truth,
                   const Vec3d& standing, const Vec3d& along, const Eigen::Matrix4d& drift) {
  return test::contentError(estimate, truth, standing, along, kWalkM, drift);
}

Eigen::Matrix4d someWorldFrame(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1, 1);
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  // WinRT (Y up) -> BIM (Z up), turned and shifted.
  m.topLeftCorner<3, 3>() = (Eigen::AngleAxisd(M_PI * u(rng), Vec3d::UnitZ()) *
                             Eigen::AngleAxisd(M_PI / 2, Vec3d::UnitX()))
                                .toRotationMatrix();
  m.topRightCorner<3, 1>() = Vec3d(3 + u(rng), 2 + u(rng), 1.6);
  return m;
}

void qrOnly() {
  std::printf(
      "1. QR only: 15 cm code, content %.0f m further on after walking there (cm, mean "
      "of the trials; lateral / vertical)\n\n",
      kWalkM);
  const Model model = test::symmetricRoomModel();
  const SitePreparation prep = prepareSite(model, PackParameters{});
  const RayScene scene(model.mesh);
  std::uint32_t south = 0;
  for (std::uint32_t e = 0; e < prep.pack.elements.size(); ++e)
    if (prep.pack.elements[e].name == "South") south = e;
  const PackMarker marker =
      placeMarker(prep.pack, {"M01", prep.pack.elements[south].globalId, Vec3d(3, 0, 1.5), 0.15});
  const Vec3d along = marker.T_bim_from_marker.block<3, 1>(0, 0);  // along the wall
  const int trials = 6;
  std::printf("| angle \\ distance | 0.5 m | 1.0 m | 1.5 m | 2.0 m |\n|---|---|---|---|---|\n");
  double sumLateral = 0, sumVertical = 0;
  std::vector<double> allLateral, allVertical;
  int decoded = 0, total = 0;
  PvRenderOptions render;
  render.supersample = 2;
  for (double angle : {0.0, 30.0, 45.0, 60.0}) {
    std::printf("| %2.0f deg |", angle);
    for (double distance : {0.5, 1.0, 1.5, 2.0}) {
      double lateral = 0, vertical = 0;
      int seen = 0;
      for (int t = 0; t < trials; ++t) {
        std::mt19937_64 rng(std::uint64_t(1000 * angle + 100 * distance + t));
        std::uniform_real_distribution<double> jitter(-1, 1);
        const Eigen::Matrix4d truth = someWorldFrame(rng);
        render.seed = rng();
        const MarkerSighting s =
            sightMarker(&scene, model.origin, {marker}, marker, truth,
                        distance * (1 + 0.05 * jitter(rng)), angle + 2 * jitter(rng), {}, render);
        ++total;
        const MarkerPose pose = poseFromMarkers({marker}, s.detections);
        if (!pose.found) continue;
        ++seen;
        const Vec3d standing = (truth * s.T_world_from_camera).topRightCorner<3, 1>();
        const Error e =
            contentError(pose.T_bim_from_world, truth, standing, along, walkDrift(rng, standing));
        lateral += e.lateral;
        vertical += e.vertical;
        allLateral.push_back(e.lateral);
        allVertical.push_back(e.vertical);
      }
      decoded += seen;
      sumLateral += lateral;
      sumVertical += vertical;
      if (seen == 0)
        std::printf(" not decoded |");
      else
        std::printf(" %.1f / %.1f |", 100 * lateral / seen, 100 * vertical / seen);
    }
    std::printf("\n");
  }
  const auto median = [](std::vector<double> v) {
    std::nth_element(v.begin(), v.begin() + long(v.size() / 2), v.end());
    return v[v.size() / 2];
  };
  std::printf(
      "\nDecoded %d of %d views. Mean over them: lateral %.2f cm, vertical %.2f cm "
      "(medians %.2f, %.2f); the seed's QR: 8.00 cm, 9.98 cm (ratios of the means %.2f, "
      "%.2f).\n\n",
      decoded, total, 100 * sumLateral / decoded, 100 * sumVertical / decoded,
      100 * median(allLateral), 100 * median(allVertical), 100 * sumLateral / decoded / 8.00,
      100 * sumVertical / decoded / 9.98);
}

struct Tally {
  int trials = 0;
  std::vector<Error> errors;  ///< Of every pose given.
  void add(const Error& e) { errors.push_back(e); }
  static bool right(const Error& e) { return e.lateral < 0.10 && e.vertical < 0.10; }
  void print(const char* name) const {
    std::vector<double> lateral, vertical;
    int wrong = 0;
    for (const Error& e : errors) {
      if (!right(e)) {
        ++wrong;
        continue;
      }
      lateral.push_back(e.lateral);
      vertical.push_back(e.vertical);
    }
    const auto mean = [](const std::vector<double>& v) {
      double s = 0;
      for (double x : v) s += x;
      return v.empty() ? 0.0 : s / double(v.size());
    };
    std::printf("| %s | %zu of %d | %d | %d | %.2f | %.2f |\n", name, errors.size(), trials,
                int(lateral.size()), wrong, 100 * mean(lateral), 100 * mean(vertical));
  }
};

void methodsCompared() {
  std::printf("2. The same code views on simulated sweeps: geometry only, QR only, hybrid\n\n");
  struct Room {
    const Model* model;
    const Pack* pack;
    int workspace;
    const char* name;
  };
  const Model symmetric = test::symmetricRoomModel();
  const SitePreparation symmetricPrep = prepareSite(symmetric, PackParameters{});
  const test::LabSite& lab = test::lab();
  std::vector<Room> rooms = {{&symmetric, &symmetricPrep.pack, 0, "symmetric room"}};
  for (int w : {1, 3, 9, 12}) rooms.push_back({&lab.building.model, &lab.prep.pack, w, "lab room"});
  Tally geometryOnly, qrOnly, hybrid, driftOnly;
  struct View {
    std::optional<Error> geometry, qr, hybrid;
  };
  std::vector<View> views;
  int ambiguousResolved = 0, ambiguous = 0;
  for (const Room& room : rooms) {
    Pack pack = *room.pack;
    AutoMarkerOptions options;
    options.count = int(pack.workspaces.size());
    std::vector<PackMarker> placed = placeMarkersAutomatically(pack, options);
    const PackMarker* marker = nullptr;
    for (const PackMarker& m : placed)
      if (m.workspace == room.workspace && !marker) marker = &m;
    if (!marker) {
      std::printf("(no marker fits in %s %d)\n", room.name, room.workspace);
      continue;
    }
    pack.markers = {*marker};
    const RegistrationModel engine(pack, RegistrationOptions{});
    const RayScene scene(room.model->mesh);
    SimulationOptions sim;
    sim.workspace = room.workspace;
    sim.seed = 7 + std::uint64_t(room.workspace);
    const Simulation sweep = simulateSweep(*room.model, pack, sim);
    const FusedScan fused = fuseRecording(sweep.recording);
    const PreparedScan scan = prepareScan(fused, pack.parameters);
    const RegistrationResult geometry = engine.registerScan(scan, RegistrationOptions{});
    const Eigen::Matrix4d& truth = sweep.truth.T_bim_from_world;
    std::printf(
        "  %s %d: geometry %s in workspace %d (fitness %.3f, score %.3f, margin %.3f over "
        "%s %d), %.3f m from the truth\n",
        room.name, room.workspace, registrationStatusName(geometry.status), geometry.workspace,
        geometry.fitness, geometry.score, geometry.margin, runnerUpKindName(geometry.runnerUpKind),
        geometry.runnerUpWorkspace,
        (geometry.T_bim_from_world.topRightCorner<3, 1>() - truth.topRightCorner<3, 1>()).norm());
    const Vec3d along = pack.markers[0].T_bim_from_marker.block<3, 1>(0, 0);
    for (double angle : {0.0, 45.0, 60.0}) {
      for (double distance : {1.0, 2.0}) {
        std::mt19937_64 rng(std::uint64_t(room.workspace * 100 + angle + 10 * distance));
        PvRenderOptions render;
        render.supersample = 2;
        render.seed = rng();
        const MarkerSighting s = sightMarker(&scene, room.model->origin, pack.markers,
                                             pack.markers[0], truth, distance, angle, {}, render);
        if (std::getenv("PLUMB_BENCH_FRAMES")) {
          const std::string path = std::string(std::getenv("PLUMB_BENCH_FRAMES")) + "/room" +
                                   std::to_string(room.workspace) + "-" +
                                   std::to_string(int(angle)) + "-" +
                                   std::to_string(int(distance * 10)) + ".pgm";
          std::FILE* f = std::fopen(path.c_str(), "wb");
          if (f) {
            std::fprintf(f, "P5\n%d %d\n255\n", s.frame.width, s.frame.height);
            std::fwrite(s.frame.pixels.data(), 1, s.frame.pixels.size(), f);
            std::fclose(f);
          }
        }
        if (!s.inSight) {
          std::printf("  %s %2d, %2.0f deg %.1f m: the code is not in sight from there\n",
                      room.name, room.workspace, angle, distance);
          continue;
        }
        const Vec3d standing = (truth * s.T_world_from_camera).topRightCorner<3, 1>();
        const Eigen::Matrix4d drift = walkDrift(rng, standing);
        ++geometryOnly.trials;
        ++qrOnly.trials;
        ++hybrid.trials;
        ++driftOnly.trials;
        // The floor under every method: the true pose, with only the walk's drift.
        driftOnly.add(contentError(truth, truth, standing, along, drift));
        View view;
        if (geometry.status == RegistrationStatus::Registered) {
          view.geometry = contentError(geometry.T_bim_from_world, truth, standing, along, drift);
          geometryOnly.add(*view.geometry);
        }
        const MarkerPose qr = poseFromMarkers(pack.markers, s.detections);
        if (qr.found) {
          view.qr = contentError(qr.T_bim_from_world, truth, standing, along, drift);
          qrOnly.add(*view.qr);
        }
        const HybridPose h = combineWithMarkers(pack, scan, geometry, qr);
        if (h.method != PoseMethod::None) {
          const Error e = contentError(h.T_bim_from_world, truth, standing, along, drift);
          view.hybrid = e;
          hybrid.add(e);
          if (geometry.status != RegistrationStatus::Registered) {
            ++ambiguous;
            ambiguousResolved += e.lateral < 0.05 && e.vertical < 0.05;
          }
        }
        views.push_back(view);
        std::printf("  %s %2d, %2.0f deg %.1f m: geometry %s; QR %s; %s (%s)\n", room.name,
                    room.workspace, angle, distance, registrationStatusName(geometry.status),
                    qr.found ? "found" : "none", poseMethodName(h.method), h.reason.c_str());
      }
    }
  }
  std::printf(
      "\n| method | poses given | right (within 10 cm) | wrong | lateral cm (right ones) "
      "| vertical cm (right ones) |\n|---|---|---|---|---|---|\n");
  geometryOnly.print("geometry only");
  qrOnly.print("QR only");
  hybrid.print("hybrid");
  driftOnly.print("the true pose, after the walk's drift alone");
  // Paired: on the views where the other method was right, the hybrid's error beside it.
  for (const bool againstGeometry : {true, false}) {
    double mine[2] = {0, 0}, theirs[2] = {0, 0};
    int n = 0;
    for (const View& v : views) {
      const std::optional<Error>& other = againstGeometry ? v.geometry : v.qr;
      if (!other || !Tally::right(*other) || !v.hybrid) continue;
      ++n;
      mine[0] += v.hybrid->lateral;
      mine[1] += v.hybrid->vertical;
      theirs[0] += other->lateral;
      theirs[1] += other->vertical;
    }
    if (n > 0)
      std::printf(
          "On the %d views where %s was right: hybrid %.2f / %.2f cm, %s %.2f / %.2f cm "
          "(lateral / vertical; ratios %.2f, %.2f)\n",
          n, againstGeometry ? "geometry only" : "QR only", 100 * mine[0] / n, 100 * mine[1] / n,
          againstGeometry ? "geometry" : "QR", 100 * theirs[0] / n, 100 * theirs[1] / n,
          mine[0] / theirs[0], mine[1] / theirs[1]);
  }
  std::printf(
      "\nViews where geometry alone gave no confident pose: %d; the hybrid placed %d of "
      "them within 5 cm.\n",
      ambiguous, ambiguousResolved);
}

}  // namespace

int main() {
  const auto start = std::chrono::steady_clock::now();
  if (!std::getenv("PLUMB_BENCH_SKIP_QR_TABLE")) qrOnly();
  methodsCompared();
  std::printf("\n%.0f s\n",
              std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  return 0;
}
