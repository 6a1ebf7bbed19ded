// Element verdicts against the simulator's ground truth: a generated lab is swept as built with
// a wall moved 3 cm, a column missing and a duct hung 10 cm low, and the capture (under the
// true pose, so that registration does not blur the check) is reviewed element by element.
// The elements flagged (out of tolerance or missing) must be the changed ones: precision and
// recall >= 0.9; and a sweep of the unchanged building flags nothing.

#include <gtest/gtest.h>

#include <set>

#include "desktop/deviation/ElementReview.h"
#include "desktop/prep/SitePreparation.h"
#include "desktop/sim/SensorSimulator.h"
#include "desktop/synth/BuildingSynth.h"
#include "headset/capture/ScanFusion.h"

namespace plumb {
namespace {

struct Site {
  SynthBuilding building;
  SitePreparation prep;
};

const Site& lab() {
  static const Site site = [] {
    SynthOptions options;
    options.kind = SynthKind::Lab;
    Site s{synthesizeBuilding(options), {}};
    s.prep = prepareSite(s.building.model, PackParameters{});
    return s;
  }();
  return site;
}

std::vector<ElementReview> sweepAndReview(const Site& site, int room, const DeviationSpec& spec) {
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
  return reviewElements(model, scene, points, viewpoints);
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
  const std::vector<ElementReview> built = sweepAndReview(site, room, spec);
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
}

}  // namespace
}  // namespace plumb
