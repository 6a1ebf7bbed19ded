// Element verdicts against the simulator's ground truth: rooms of a generated lab are swept as
// built in three scenarios (walls moved, a column missing or moved, a duct lowered or missing,
// clutter), and each capture (under the true pose, so that registration does not blur the
// check) is reviewed element by element. What is flagged (elements out of tolerance or missing,
// unexpected clusters) must be what changed: precision and recall >= 0.9 in every scenario; and
// the sweeps of the unchanged building flag nothing.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <set>

#include "AsBuiltChoice.h"
#include "LabSite.h"
#include "desktop/deviation/ElementReview.h"
#include "desktop/prep/SitePreparation.h"
#include "desktop/sim/AsBuiltScene.h"
#include "desktop/sim/SensorSimulator.h"
#include "desktop/synth/BuildingSynth.h"
#include "headset/capture/ScanFusion.h"
#include "headset/common/Error.h"

namespace plumb {
namespace {

using Site = test::LabSite;
using test::flagged;
using test::lab;
using test::wallNormal;
using test::wellObserved;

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

struct Scenario {
  const char* name;
  std::vector<std::pair<std::string, std::size_t>> needs;  ///< IFC type, how many.
  /// Turns the chosen elements (in the order of `needs`) into a deviation spec.
  std::function<DeviationSpec(const Model&, const std::vector<std::uint32_t>&)> spec;
  std::vector<std::uint32_t> expectMissing;  ///< Indices into the chosen elements.
};

struct Outcome {
  double precision = 0, recall = 0;
};

/// Sweeps the room as built, and scores what the review flagged (elements out of tolerance or
/// missing, and unexpected clusters) against what the spec changed (elements, and clutter).
Outcome runScenario(const Site& site, int room, const Scenario& scenario,
                    const std::vector<std::uint32_t>& chosen) {
  const Model& model = site.building.model;
  DeviationSpec spec = scenario.spec(model, chosen);
  const Swept asDesigned = sweep(site, room, {});
  const Vec3f standing = (asDesigned.standingBim - model.origin).cast<float>();
  if (!spec.clutter.empty()) {
    // Clutter well inside the sensor's 3.5 m range: the seed that puts every item there.
    bool placed = false;
    for (spec.seed = 1; spec.seed < 400 && !placed; ++spec.seed) {
      const AsBuiltScene trial = buildAsBuiltScene(
          model, spec, site.prep.pack.workspaces[std::size_t(room)].probes, standing);
      placed = !trial.summary.clutter.empty();
      for (const PlacedClutter& c : trial.summary.clutter) {
        const float d = (c.centreM - standing).head<2>().norm();
        placed = placed && d > 1.5f && d < 2.5f;
      }
      if (placed) break;
    }
    EXPECT_TRUE(placed) << scenario.name << ": no clutter seed puts the clutter in view";
  }
  const Swept swept = sweep(site, room, spec);
  const std::vector<ElementReview>& built = swept.review.elements;
  std::set<std::uint32_t> changed;
  for (const ElementMove& m : swept.truth.moved)
    for (std::uint32_t e : chosen)
      if (model.elements[e].globalId == m.globalId) changed.insert(e);
  for (const std::string& id : swept.truth.removed)
    for (std::uint32_t e : chosen)
      if (model.elements[e].globalId == id) changed.insert(e);
  std::size_t elementsFound = 0, flags = 0, rightFlags = 0;
  for (std::uint32_t e = 0; e < model.elements.size(); ++e) {
    if (!flagged(built[e])) continue;
    ++flags;
    rightFlags += changed.count(e);
    elementsFound += changed.count(e);
    const ElementReview& r = built[e];
    std::printf(
        "  flagged %s %s: %s, off by %.1f mm (tolerance %.0f, uncertainty %.1f), flatness %.1f "
        "mm (limit %.0f, noise %.1f), %zu of %zu sight lines through, %.0f %% of %.1f m2 "
        "observed\n",
        model.elements[e].type.c_str(), model.elements[e].name.c_str(), elementStatusName(r.status),
        r.positionDeviationM * 1e3, r.toleranceM * 1e3, r.uncertaintyM * 1e3, r.flatness.gapM * 1e3,
        r.flatnessLimitM * 1e3, r.flatness.noiseM * 1e3, r.throughRays, r.expectedRays,
        r.observedShare * 100, r.visibleAreaM2);
  }
  // Every cluster is a flag; it is right when it lies on a clutter item's footprint, and an
  // item is found when a cluster does.
  std::size_t clutterFound = 0;
  std::vector<bool> clusterRight(swept.review.unexpected.size(), false);
  for (const PlacedClutter& c : swept.truth.clutter) {
    bool found = false;
    for (std::size_t k = 0; k < swept.review.unexpected.size(); ++k) {
      const UnexpectedCluster& u = swept.review.unexpected[k];
      if ((u.centroid - c.centreM).head<2>().norm() < 0.5f * c.sizeM.head<2>().norm() + 0.1f) {
        clusterRight[k] = true;
        found = true;
      }
    }
    clutterFound += found ? 1 : 0;
    std::printf("  clutter %s (%.1f m tall): %s\n", c.kind.c_str(), c.sizeM.z(),
                found ? "found" : "not found");
  }
  for (bool right : clusterRight) {
    ++flags;
    rightFlags += right ? 1 : 0;
  }
  for (std::uint32_t k : scenario.expectMissing)
    EXPECT_EQ(built[chosen[k]].status, ElementStatus::Missing)
        << scenario.name << ": " << model.elements[chosen[k]].name;
  Outcome o;
  const std::size_t truths = changed.size() + swept.truth.clutter.size();
  o.precision = flags ? double(rightFlags) / double(flags) : 0.0;
  o.recall = truths ? double(elementsFound + clutterFound) / double(truths) : 0.0;
  std::printf("%s, room %d: %zu changes, %zu flags, precision %.2f, recall %.2f\n", scenario.name,
              room, truths, flags, o.precision, o.recall);
  return o;
}

TEST(DeviationReview, ThreeScenariosFlagWhatChangedAndTheUnchangedBuildingNothing) {
  const Site& site = lab();
  const Model& model = site.building.model;
  const auto along = [&](std::uint32_t wall, float metres) {
    return ElementMove{model.elements[wall].globalId, metres * wallNormal(model, wall)};
  };
  const std::vector<Scenario> scenarios = {
      {"wall 3 cm, column missing, duct 10 cm low, a machine",
       {{"IfcWall", 1}, {"IfcColumn", 1}, {"IfcDuctSegment", 1}},
       [&](const Model& m, const std::vector<std::uint32_t>& e) {
         DeviationSpec s;
         s.move.push_back(along(e[0], 0.03f));
         s.remove.push_back(m.elements[e[1]].globalId);
         s.move.push_back({m.elements[e[2]].globalId, Vec3f(0, 0, -0.10f)});
         s.clutter.push_back({"machine", 1, Vec3f::Zero()});
         return s;
       },
       {1}},
      {"two walls 5 and -4 cm, column 4 cm aside, two pallets",
       {{"IfcWall", 2}, {"IfcColumn", 1}},
       [&](const Model& m, const std::vector<std::uint32_t>& e) {
         DeviationSpec s;
         s.move.push_back(along(e[0], 0.05f));
         s.move.push_back(along(e[1], -0.04f));
         s.move.push_back({m.elements[e[2]].globalId, Vec3f(0.04f, 0, 0)});
         s.clutter.push_back({"pallet", 2, Vec3f::Zero()});
         return s;
       },
       {}},
      {"duct missing, wall -3 cm, a 1 m crate",
       {{"IfcDuctSegment", 1}, {"IfcWall", 1}},
       [&](const Model& m, const std::vector<std::uint32_t>& e) {
         DeviationSpec s;
         s.remove.push_back(m.elements[e[0]].globalId);
         s.move.push_back(along(e[1], -0.03f));
         s.clutter.push_back({"box", 1, Vec3f(1.0f, 0.8f, 1.0f)});
         return s;
       },
       {0}},
  };
  std::set<int> used;
  std::size_t falseFlags = 0, roomsChecked = 0;
  for (const Scenario& scenario : scenarios) {
    int room = -1;
    std::vector<std::uint32_t> chosen;
    for (int w = 0; w < int(site.prep.pack.workspaces.size()) && room < 0; ++w) {
      if (used.count(w)) continue;
      const Swept clean = sweep(site, w, {});
      ++roomsChecked;
      for (std::uint32_t e = 0; e < model.elements.size(); ++e) {
        if (!flagged(clean.review.elements[e])) continue;
        ++falseFlags;
        std::printf("  as designed, room %d: %s %s flagged %s, off by %.1f mm\n", w,
                    model.elements[e].type.c_str(), model.elements[e].name.c_str(),
                    elementStatusName(clean.review.elements[e].status),
                    clean.review.elements[e].positionDeviationM * 1e3);
      }
      EXPECT_TRUE(clean.review.unexpected.empty()) << "unexpected points in uncluttered room " << w;
      chosen.clear();
      bool enough = true;
      for (const auto& [type, count] : scenario.needs) {
        const std::vector<std::uint32_t> found =
            wellObserved(model, clean.review.elements, type, count);
        enough = enough && found.size() == count;
        chosen.insert(chosen.end(), found.begin(), found.end());
      }
      if (enough) room = w;
    }
    ASSERT_GE(room, 0) << scenario.name << ": no lab room shows what it changes";
    used.insert(room);
    const Outcome o = runScenario(site, room, scenario, chosen);
    EXPECT_GE(o.precision, 0.9) << scenario.name;
    EXPECT_GE(o.recall, 0.9) << scenario.name;
  }
  std::printf("as designed: %zu rooms swept, %zu elements flagged\n", roomsChecked, falseFlags);
  EXPECT_EQ(falseFlags, 0u);
}

TEST(DeviationReview, FlatnessSeesABowedWallThatKeepsItsPosition) {
  // Straightedge flatness on a face whose median stays on the design: a 1 m-wide bulge of 3 cm
  // in a 4 m wall sampled every 2 cm with 2 mm noise is out of the unfinished-wall limit; the
  // flat wall is within it.
  std::mt19937 rng(5);
  std::normal_distribution<float> noise(0, 0.002f);
  for (const float bulge : {0.0f, 0.03f}) {
    std::vector<Vec3f> points, normals;
    std::vector<float> deviation;
    for (float x = 0; x < 4.0f; x += 0.02f)
      for (float z = 0; z < 2.5f; z += 0.02f) {
        const float d = std::fabs(x - 2.0f) < 0.5f
                            ? bulge * 0.5f * (1 + std::cos(float(M_PI) * (x - 2.0f) / 0.5f))
                            : 0.0f;
        const float measured = d + noise(rng);
        points.emplace_back(x, measured, z);
        normals.emplace_back(0, 1, 0);
        deviation.push_back(measured);
      }
    const Flatness f = straightedgeFlatness(points, deviation, normals, 1.0);
    const double limit = flatnessLimitM(din18202UnfinishedWalls(), 1.0);
    std::printf(
        "bulge %.0f mm: flatness %.1f mm over %zu placements (noise %.1f mm, limit %.0f mm)\n",
        bulge * 1e3, f.gapM * 1e3, f.placements, f.noiseM * 1e3, limit * 1e3);
    if (bulge == 0) {
      EXPECT_LT(f.gapM, limit);
      EXPECT_EQ(flatnessVerdict(f, limit), FlatnessVerdict::Flat);
    } else {
      EXPECT_GT(f.gapM, limit + f.noiseM);
      EXPECT_EQ(flatnessVerdict(f, limit), FlatnessVerdict::NotFlat);
    }
  }
}

TEST(DeviationReview, AFlatnessTheScanCannotResolveIsDoubtfulNotAFlag) {
  // A far, grazing ceiling: cells scatter by 14 mm, more than its 4 mm limit. A 20 mm gap is
  // what that scatter can make of a flat face: doubtful. 33 mm clears it by twice the noise.
  Flatness far;
  far.noiseM = 0.014;
  far.placements = 50;
  far.gapM = 0.020;
  EXPECT_EQ(flatnessVerdict(far, 0.004), FlatnessVerdict::Doubtful);
  far.gapM = 0.033;
  EXPECT_EQ(flatnessVerdict(far, 0.004), FlatnessVerdict::NotFlat);
  far.gapM = 0.017;
  EXPECT_EQ(flatnessVerdict(far, 0.004), FlatnessVerdict::Flat);
  // A near wall resolves its 10 mm limit (noise 2 mm): 12.5 mm is a flag.
  Flatness near{0.0125, 0.002, 50};
  EXPECT_EQ(flatnessVerdict(near, 0.010), FlatnessVerdict::NotFlat);
  EXPECT_EQ(flatnessVerdict(near, 0.0), FlatnessVerdict::NotJudged);
  EXPECT_EQ(flatnessVerdict(Flatness{}, 0.010), FlatnessVerdict::NotJudged);
}

TEST(DeviationReview, AnElementThatAloneFixesADirectionWouldAbsorbItsOwnDeviation) {
  // A room seen on its floor, its ceiling, both walls across x but only one wall across y:
  // that wall alone fixes the pose along y (a deviation of it would move the registration),
  // the x walls share x, and the floor and ceiling share z.
  std::vector<Vec3f> points, normals;
  std::vector<float> residuals;
  std::vector<std::uint32_t> elements;
  const auto face = [&](std::uint32_t element, const Vec3f& normal, const Vec3f& origin,
                        const Vec3f& u, const Vec3f& v) {
    for (float a = 0; a < 1; a += 0.02f)
      for (float b = 0; b < 1; b += 0.02f) {
        points.emplace_back(origin + a * u + b * v);
        normals.push_back(normal);
        residuals.push_back(0.003f * std::sin(float(points.size())));
        elements.push_back(element);
      }
  };
  face(0, Vec3f(0, 0, 1), Vec3f(0, 0, 0), Vec3f(4, 0, 0), Vec3f(0, 3, 0));      // floor
  face(1, Vec3f(0, 0, -1), Vec3f(0, 0, 2.5f), Vec3f(4, 0, 0), Vec3f(0, 3, 0));  // ceiling
  face(2, Vec3f(1, 0, 0), Vec3f(0, 0, 0), Vec3f(0, 3, 0), Vec3f(0, 0, 2.5f));   // wall at x = 0
  face(3, Vec3f(-1, 0, 0), Vec3f(4, 0, 0), Vec3f(0, 3, 0), Vec3f(0, 0, 2.5f));  // wall at x = 4
  face(4, Vec3f(0, 1, 0), Vec3f(0, 0, 0), Vec3f(4, 0, 0), Vec3f(0, 0, 2.5f));   // wall at y = 0
  const PoseUncertainty u = poseUncertainty(points, normals, residuals, elements);
  const double lone = u.absorbedShare(4, Vec3d(2, 0, 1.25), Vec3d(0, 1, 0));
  const double shared = u.absorbedShare(2, Vec3d(0, 1.5, 1.25), Vec3d(1, 0, 0));
  const double floor = u.absorbedShare(0, Vec3d(2, 1.5, 0), Vec3d(0, 0, 1));
  std::printf("absorbed: lone y wall %.2f, one of two x walls %.2f, floor %.2f\n", lone, shared,
              floor);
  EXPECT_GT(lone, 0.9);
  EXPECT_NEAR(shared, 0.5, 0.1);
  EXPECT_NEAR(floor, 0.5, 0.1);
  EXPECT_GT(lone, ReviewOptions{}.maxAbsorbedShare);
  EXPECT_LT(shared, ReviewOptions{}.maxAbsorbedShare);
}

TEST(DeviationReview, TolerancePresetsFollowDin18202) {
  EXPECT_DOUBLE_EQ(din18202PlanLimitM(0.8), 0.010);
  EXPECT_DOUBLE_EQ(din18202PlanLimitM(4.0), 0.016);
  EXPECT_DOUBLE_EQ(din18202PlanLimitM(40.0), 0.030);
  EXPECT_DOUBLE_EQ(din18202ElevationLimitM(2.0), 0.016);
  EXPECT_NEAR(flatnessLimitM(din18202UnfinishedWalls(), 2.5), 0.0125, 1e-9);  // between 1 and 4 m
  const TolerancePreset high = tolerancePreset("din18202-high");
  const ElementTolerance wall = toleranceFor(high, "IfcWallStandardCase", 5.0);
  EXPECT_DOUBLE_EQ(wall.positionM, 0.016);
  EXPECT_DOUBLE_EQ(flatnessLimitM(wall.flatness, 1.0), 0.003);
  EXPECT_EQ(toleranceFor(high, "IfcSlab", 8.0).positionM, 0.020);
  EXPECT_EQ(toleranceFor(high, "IfcDuctSegment", 8.0).positionM, 0.020);
  EXPECT_THROW(tolerancePreset("din9999"), Error);
}

TEST(DeviationReview, CustomTolerancePresetsAreReadAndCheckedFromJson) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path();
  const std::string good = (dir / "plumb-preset-good.json").string();
  std::ofstream(good) << R"({"name": "strict walls",
    "rules": [{"type": "IfcWall", "positionM": 0.008, "flatness": [[1, 0.004], [0.1, 0.002]]},
              {"type": "IfcSlab", "position": "din18202-elevation"}],
    "default": {"positionM": 0.03}})";
  const TolerancePreset p = tolerancePreset(good);
  EXPECT_EQ(p.name, "strict walls");
  const ElementTolerance wall = toleranceFor(p, "IfcWallStandardCase", 5.0);
  EXPECT_DOUBLE_EQ(wall.positionM, 0.008);
  EXPECT_NEAR(flatnessLimitM(wall.flatness, 0.55), 0.003, 1e-12);  // rows sorted, interpolated
  EXPECT_DOUBLE_EQ(toleranceFor(p, "IfcSlab", 2.0).positionM, 0.016);
  EXPECT_DOUBLE_EQ(toleranceFor(p, "IfcDoor", 2.0).positionM, 0.03);
  // Bad presets name the file and the problem.
  for (const char* text :
       {"not json", R"({"rules": {}})", R"({"rules": [{"positionM": -1}]})",
        R"({"rules": [{"position": "din4108"}]})", R"({"rules": [{"flatness": [[1]]}]})"}) {
    const std::string bad = (dir / "plumb-preset-bad.json").string();
    std::ofstream(bad, std::ios::trunc) << text;
    try {
      tolerancePreset(bad);
      ADD_FAILURE() << "accepted: " << text;
    } catch (const Error& e) {
      EXPECT_EQ(e.path(), bad) << text;
    }
  }
  std::filesystem::remove(good);
  std::filesystem::remove(dir / "plumb-preset-bad.json");
}

}  // namespace
}  // namespace plumb
