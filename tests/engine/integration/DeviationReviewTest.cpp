// Element verdicts against the simulator's ground truth: a generated lab is swept as built with
// a wall moved 3 cm, a column missing and a duct hung 10 cm low, and the capture (under the
// true pose, so that registration does not blur the check) is reviewed element by element.
// The elements flagged (out of tolerance or missing) must be the changed ones: precision and
// recall >= 0.9; and a sweep of the unchanged building flags nothing.

#include <gtest/gtest.h>

#include <set>

#include "LabSite.h"
#include "desktop/deviation/ElementReview.h"
#include "desktop/prep/SitePreparation.h"
#include "desktop/sim/AsBuiltScene.h"
#include "desktop/sim/SensorSimulator.h"
#include "desktop/synth/BuildingSynth.h"
#include "headset/capture/ScanFusion.h"

namespace plumb {
namespace {

using Site = test::LabSite;
using test::lab;

struct Swept {
  CaptureReview review;
  AsBuiltScene::Summary truth;
  Vec3d standingBim = Vec3d::Zero();
};

Swept sweep(const Site& site, int room, const DeviationSpec& spec) {
  SimulationOptions options;
  options.workspace = room;
  options.seed = 11;
  options.deviations = spec;
  const Simulation sim = simulateSweep(site.building.model, site.prep.pack, options);
  const FusedScan fused = fuseRecording(sim.recording);
  const Model& model = site.building.model;
  const auto toMesh = [&](const Vec3f& world) {
    const Eigen::Vector4d bim = sim.truth.T_bim_from_world * world.cast<double>().homogeneous();
    return Vec3f((bim.head<3>() - model.origin).cast<float>());
  };
  std::vector<Vec3f> points(fused.points.size()), viewpoints(fused.points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    points[i] = toMesh(fused.points[i]);
    viewpoints[i] = toMesh(fused.viewpoints[i]);
  }
  const RayScene scene(model.mesh);
  return {reviewCapture(model, scene, points, viewpoints), sim.truth.deviations,
          sim.truth.standingBim};
}

std::vector<ElementReview> sweepAndReview(const Site& site, int room, const DeviationSpec& spec) {
  return sweep(site, room, spec).review.elements;
}

bool flagged(const ElementReview& r) {
  return r.status == ElementStatus::OutOfTolerance || r.status == ElementStatus::Missing;
}

/// The horizontal direction a wall faces: the normal of its largest vertical triangle.
Vec3f wallNormal(const Model& model, std::uint32_t element) {
  Vec3f best = Vec3f::UnitX();
  float area = 0;
  for (std::size_t t = 0; t < model.mesh.triangles.size(); ++t) {
    if (model.triangleElement[t] != element) continue;
    const Triangle& tri = model.mesh.triangles[t];
    const Vec3f& a = model.mesh.vertices[tri[0]];
    const Vec3f n = (model.mesh.vertices[tri[1]] - a).cross(model.mesh.vertices[tri[2]] - a);
    if (std::fabs(n.z()) < 0.1f * n.norm() && n.norm() > area) area = n.norm(), best = n;
  }
  return Vec3f(best.x(), best.y(), 0).normalized();
}

TEST(DeviationReview, FlagsTheChangedElementsAndNothingElse) {
  const Site& site = lab();
  const Model& model = site.building.model;
  // A room in which a wall, a column and a duct are all well observed as designed.
  int room = -1;
  std::uint32_t wall = kNoElement, column = kNoElement, duct = kNoElement;
  std::vector<ElementReview> clean;
  for (int w = 0; w < int(site.prep.pack.workspaces.size()) && room < 0; ++w) {
    clean = sweepAndReview(site, w, {});
    wall = column = duct = kNoElement;
    std::size_t wallRays = 0;
    for (std::uint32_t e = 0; e < model.elements.size(); ++e) {
      if (clean[e].status != ElementStatus::Within) continue;
      const std::string& type = model.elements[e].type;
      if (type == "IfcWall" && clean[e].expectedRays > wallRays)
        wall = e, wallRays = clean[e].expectedRays;
      if (type == "IfcColumn" && column == kNoElement) column = e;
      if (type == "IfcDuctSegment" && duct == kNoElement) duct = e;
    }
    if (wall != kNoElement && column != kNoElement && duct != kNoElement) room = w;
  }
  ASSERT_GE(room, 0) << "no lab room shows a wall, a column and a duct";
  std::size_t observed = 0, falseFlags = 0;
  for (const ElementReview& r : clean) {
    observed += r.status != ElementStatus::NotObserved ? 1 : 0;
    falseFlags += flagged(r) ? 1 : 0;
  }
  std::printf("room %d: %zu elements observed as designed, %zu flagged\n", room, observed,
              falseFlags);
  EXPECT_EQ(falseFlags, 0u);

  DeviationSpec spec;
  spec.move.push_back({model.elements[wall].globalId, 0.03f * wallNormal(model, wall)});
  spec.remove.push_back(model.elements[column].globalId);
  spec.move.push_back({model.elements[duct].globalId, Vec3f(0, 0, -0.10f)});
  // A machine on the floor 1.5 to 2.5 m from the standing point (well inside the 3.5 m range
  // gate): the clutter seed that puts it there.
  spec.clutter.push_back({"machine", 1, Vec3f::Zero()});
  const Swept asDesigned = sweep(site, room, {});
  EXPECT_TRUE(asDesigned.review.unexpected.empty()) << "unexpected points in an uncluttered room";
  const Vec3f standing = (asDesigned.standingBim - model.origin).cast<float>();
  bool placed = false;
  for (spec.seed = 1; spec.seed < 300 && !placed; ++spec.seed) {
    const AsBuiltScene trial = buildAsBuiltScene(
        model, spec, site.prep.pack.workspaces[std::size_t(room)].probes, standing);
    if (trial.summary.clutter.empty()) continue;
    const float d = (trial.summary.clutter[0].centreM - standing).head<2>().norm();
    placed = d > 1.5f && d < 2.5f;
    if (placed) break;
  }
  ASSERT_TRUE(placed) << "no clutter seed puts the machine near the standing point";
  const Swept swept = sweep(site, room, spec);
  const std::vector<ElementReview>& built = swept.review.elements;
  const std::set<std::uint32_t> changed = {wall, column, duct};
  std::size_t truePositives = 0, flags = 0;
  for (std::uint32_t e = 0; e < model.elements.size(); ++e) {
    if (!flagged(built[e])) continue;
    ++flags;
    truePositives += changed.count(e);
    std::printf("flagged %s %s: %s, median %.3f m, %zu of %zu sight lines through\n",
                model.elements[e].type.c_str(), model.elements[e].name.c_str(),
                elementStatusName(built[e].status), built[e].medianSignedM, built[e].throughRays,
                built[e].expectedRays);
  }
  const double precision = flags ? double(truePositives) / double(flags) : 0.0;
  const double recall = double(truePositives) / double(changed.size());
  std::printf("precision %.2f, recall %.2f\n", precision, recall);
  EXPECT_GE(precision, 0.9);
  EXPECT_GE(recall, 0.9);
  EXPECT_EQ(built[column].status, ElementStatus::Missing);
  EXPECT_EQ(built[wall].status, ElementStatus::OutOfTolerance);
  EXPECT_NEAR(std::fabs(built[wall].medianSignedM), 0.03, 0.01);
  EXPECT_EQ(built[duct].status, ElementStatus::OutOfTolerance);

  // The machine comes out as an unexpected cluster where it stands (the sensor sees its near
  // sides, so the cluster's centre lies within its footprint, not at its centre) and as tall.
  ASSERT_EQ(swept.truth.clutter.size(), 1u);
  const PlacedClutter& machine = swept.truth.clutter[0];
  ASSERT_FALSE(swept.review.unexpected.empty());
  const UnexpectedCluster* found = nullptr;
  for (const UnexpectedCluster& c : swept.review.unexpected)
    if (!found || (c.centroid - machine.centreM).head<2>().norm() <
                      (found->centroid - machine.centreM).head<2>().norm())
      found = &c;
  const float offset = (found->centroid - machine.centreM).head<2>().norm();
  std::printf(
      "%zu unexpected clusters; the machine's: %zu points, %.2f m from its centre, top "
      "%.2f m above its base\n",
      swept.review.unexpected.size(), found->points, offset,
      found->boundsMax.z() - machine.centreM.z());
  EXPECT_LT(offset, 0.5f * machine.sizeM.head<2>().norm());
  EXPECT_NEAR(found->boundsMax.z() - machine.centreM.z(), machine.sizeM.z(), 0.2f);
}

}  // namespace
}  // namespace plumb
