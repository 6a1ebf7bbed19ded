// A wall built off its design is what a review exists to find, so it must be an outlier to the
// registration, not a force on it. In rooms of the generated lab whose sweep registers as
// designed, a wall that other surfaces fix in place is built 4 cm off; the sweep must still
// register, the pose stay within 1 cm at the headset, and the review from the registered pose
// measure and flag the wall as the review from the true pose does (at 3 cm or more: a wall
// the sensor sees through a coincident face of another element reads less, whatever the pose).
//
// Only a wall that others fix can be told from a wrong pose: in a room seen only on two walls
// across, a room 4 cm narrower than designed does not say which of the two was built off (the
// review then calls both uncertain, DeviationReviewTest).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "AsBuiltChoice.h"
#include "LabSite.h"
#include "desktop/deviation/ElementReview.h"
#include "desktop/raycast/RayScene.h"
#include "desktop/sim/SensorSimulator.h"
#include "headset/capture/ScanFusion.h"
#include "headset/registration/Registration.h"

namespace plumb {
namespace {

using test::lab;

/// A wall's share of the pose along its normal, below which other surfaces fix it.
constexpr double kFixedByOthers = 0.35;

struct Captured {
  Simulation sim;
  FusedScan fused;
  PreparedScan scan;
  RegistrationResult result;
  double errorM = 0;  ///< Of the registered pose, at the headset.
};

Captured captureAndRegister(int room, std::uint64_t seed, const DeviationSpec& spec,
                            const RegistrationModel& engine) {
  const test::LabSite& site = lab();
  SimulationOptions options;
  options.workspace = room;
  options.seed = seed;
  options.deviations = spec;
  Captured c{simulateSweep(site.building.model, site.prep.pack, options), {}, {}, {}, 0};
  c.fused = fuseRecording(c.sim.recording);
  c.scan = prepareScan(c.fused, site.prep.pack.parameters);
  c.result = engine.registerScan(c.scan, RegistrationOptions{});
  const Eigen::Vector4d headset = c.scan.headsetWorld.homogeneous();
  c.errorM = (c.result.T_bim_from_world * headset - c.sim.truth.T_bim_from_world * headset).norm();
  return c;
}

/// The review of `fused` placed in the building by `T_bim_from_world`.
CaptureReview reviewAt(const FusedScan& fused, const Eigen::Matrix4d& T_bim_from_world,
                       const RayScene& scene) {
  const Model& model = lab().building.model;
  const auto toMesh = [&](const Vec3f& world) {
    const Eigen::Vector4d bim = T_bim_from_world * world.cast<double>().homogeneous();
    return Vec3f((bim.head<3>() - model.origin).cast<float>());
  };
  std::vector<Vec3f> points(fused.points.size()), viewpoints(fused.points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    points[i] = toMesh(fused.points[i]);
    viewpoints[i] = toMesh(fused.viewpoints[i]);
  }
  return reviewCapture(model, scene, points, viewpoints);
}

/// The best-observed wall that other surfaces fix in place, in the as-designed sweep reviewed
/// at its true pose; -1 when there is none.
int wallOthersFix(const Captured& clean, const RayScene& scene) {
  const CaptureReview review = reviewAt(clean.fused, clean.sim.truth.T_bim_from_world, scene);
  for (std::uint32_t wall : test::wellObserved(lab().building.model, review.elements, "IfcWall", 8))
    if (review.elements[wall].absorbedShare < kFixedByOthers) return int(wall);
  return -1;
}

TEST(MovedWall, AWallBuiltFourCentimetresOffIsMeasuredNotFollowed) {
  const test::LabSite& site = lab();
  const Model& model = site.building.model;
  const RayScene scene(model.mesh);
  const RegistrationModel engine(site.prep.pack, RegistrationOptions{});
  int cases = 0, measurable = 0, registered = 0;
  for (int room = 1; room < int(site.prep.pack.workspaces.size()); ++room) {
    for (std::uint64_t seed : {11u, 23u, 37u}) {
      const Captured clean = captureAndRegister(room, seed, {}, engine);
      const bool cleanRight = clean.result.status == RegistrationStatus::Registered &&
                              clean.result.workspace == room && clean.errorM < 0.01;
      const int wall = cleanRight ? wallOthersFix(clean, scene) : -1;
      std::printf("room %d seed %llu as designed: %s in %d, %.1f mm off%s\n", room,
                  static_cast<unsigned long long>(seed),
                  registrationStatusName(clean.result.status), clean.result.workspace,
                  clean.errorM * 1e3, wall < 0 ? "; no case" : "");
      if (wall < 0) continue;
      ++cases;
      DeviationSpec spec;
      const Vec3f offset = 0.04f * test::wallNormal(model, std::uint32_t(wall));
      spec.move.push_back({model.elements[std::size_t(wall)].globalId, offset});
      const Captured built = captureAndRegister(room, seed, spec, engine);
      const CaptureReview review = reviewAt(built.fused, built.result.T_bim_from_world, scene);
      const ElementReview& r = review.elements[std::size_t(wall)];
      const ElementReview truth = reviewAt(built.fused, built.sim.truth.T_bim_from_world, scene)
                                      .elements[std::size_t(wall)];
      std::printf(
          "  %s built 4 cm off: %s in %d (score %.3f), %.1f mm off at the headset; the wall "
          "measured %.1f mm (%s, tolerance %.0f mm); from the true pose %.1f mm (%s)\n",
          model.elements[std::size_t(wall)].name.c_str(),
          registrationStatusName(built.result.status), built.result.workspace, built.result.score,
          built.errorM * 1e3, r.positionDeviationM * 1e3, elementStatusName(r.status),
          r.toleranceM * 1e3, truth.positionDeviationM * 1e3, elementStatusName(truth.status));
      if (truth.positionDeviationM < 0.03) continue;
      ++measurable;
      // A refusal is honest (the score still loses a room whose wall is far off: the closing
      // note of issue 16 counts them); a registration must be right, and must not follow the wall.
      if (built.result.status != RegistrationStatus::Registered) continue;
      ++registered;
      EXPECT_EQ(built.result.workspace, room) << room << "/" << seed;
      EXPECT_LT(built.errorM, 0.01) << room << "/" << seed;
      EXPECT_NEAR(r.positionDeviationM, truth.positionDeviationM, 0.008) << room << "/" << seed;
      EXPECT_EQ(r.status, ElementStatus::OutOfTolerance) << room << "/" << seed;
    }
  }
  std::printf(
      "%d sweeps with a wall that others fix, %d of them show it moved, %d of those "
      "registered\n",
      cases, measurable, registered);
  EXPECT_GE(registered, 3) << "too few lab sweeps with a wall built off registered";
}

}  // namespace
}  // namespace plumb
