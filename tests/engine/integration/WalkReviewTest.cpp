// A walk's frames placed for its review (PosedFusion.h, WalkRefinement.h) on a simulated lab
// walk that drifts 1 % and jumps: each frame placed by its own pose lands on the model where one
// pose for the whole walk does not, and the review poses refined along the walk come closer to
// the truth than the walk registration's, with no frame moved off by the refinement.

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <memory>

#include "LabSite.h"
#include "SimulatedWalk.h"
#include "desktop/pack/PackWriter.h"
#include "headset/capture/PosedFusion.h"
#include "headset/capture/RecordingReader.h"
#include "headset/registration/WalkRefinement.h"
#include "headset/registration/WalkRegistration.h"
#include "headset/spatial/RadiusGrid.h"

namespace plumb {
namespace {

using test::headError;
using test::lab;
using test::quantileOf;

/// The lab walk of the registration test, simulated once.
const test::SimulatedWalk& labWalk() {
  static const std::unique_ptr<test::SimulatedWalk> walk = [] {
    auto w = std::make_unique<test::SimulatedWalk>();
    test::simulate(lab().building.model, lab().prep.pack, test::labWalkOptions(), *w);
    return w;
  }();
  return *walk;
}

/// Of `scan`'s points, the share within 2 cm of a shell of the pack along its normal (pack
/// frame), among those within 30 cm of one (the rest are clutter and people).
double shareOnShells(const PosedScan& scan, const Pack& pack) {
  std::vector<Vec3f> shells, normals;
  for (const PackWorkspace& w : pack.workspaces) {
    const PackLevel& base = w.level(PackLevelId::Base);
    shells.insert(shells.end(), base.points.begin(), base.points.end());
    normals.insert(normals.end(), base.normals.begin(), base.normals.end());
  }
  const RadiusGrid grid(shells, 0.3f);
  Eigen::Matrix4d toPack = scan.T_bim_from_world;
  toPack.topRightCorner<3, 1>() -= pack.origin;
  std::size_t near = 0, on = 0;
  std::vector<Neighbor> nearest;
  for (std::size_t i = 0; i < scan.fused.points.size(); i += 7) {
    const Vec3f p =
        (toPack * scan.fused.points[i].cast<double>().homogeneous()).head<3>().cast<float>();
    if (!grid.anyWithin(p, 0.3f)) continue;
    ++near;
    grid.search(p, 0.1f, 1, nearest);
    if (!nearest.empty() &&
        std::fabs((p - shells[nearest[0].index]).dot(normals[nearest[0].index])) < 0.02f)
      ++on;
  }
  return near ? double(on) / double(near) : 0.0;
}

TEST(WalkReview, EachFramePlacedByItsOwnPoseLiesOnTheModel) {
  const test::SimulatedWalk& walk = labWalk();
  const Pack& pack = lab().prep.pack;
  const RecordingReader reader(walk.folder());
  const auto truthPose = [&](std::size_t f) -> std::optional<Eigen::Matrix4d> {
    return walk.truth.framePoses[f].T_bim_from_world;
  };
  const auto firstPose = [&](std::size_t) -> std::optional<Eigen::Matrix4d> {
    return walk.truth.framePoses.front().T_bim_from_world;
  };
  const PosedScan own = fusePosed(reader, truthPose);
  const PosedScan one = fusePosed(reader, firstPose);
  EXPECT_EQ(own.framesPlaced, reader.frameCount());
  EXPECT_EQ(own.framesWithoutPose, 0u);
  const double ownShare = shareOnShells(own, pack), oneShare = shareOnShells(one, pack);
  std::cout << "on the shells: " << ownShare << " placed frame by frame, " << oneShare
            << " placed by the first frame's pose\n";
  EXPECT_GT(ownShare, 0.8);
  EXPECT_LT(oneShare, ownShare - 0.2) << "tracking's drift smears a walk placed by one pose";

  // Frames without a pose are left out and counted.
  const PosedScan half = fusePosed(reader, [&](std::size_t f) -> std::optional<Eigen::Matrix4d> {
    if (f % 2) return std::nullopt;
    return walk.truth.framePoses[f].T_bim_from_world;
  });
  EXPECT_EQ(half.framesPlaced + half.framesWithoutPose, reader.frameCount());
  EXPECT_EQ(half.framesWithoutPose, reader.frameCount() / 2);
}

TEST(WalkReview, RefinedPosesComeCloserToTheTruthThanTheWalksOwn) {
  const test::SimulatedWalk& walk = labWalk();
  const Pack& pack = lab().prep.pack;
  const RecordingReader reader(walk.folder());
  const RegistrationOptions options;
  const RegistrationModel engine(pack, options);
  const WalkRegistration registered = registerWalk(reader, engine, options);
  const test::TempDir dir;
  writePackFile(pack, dir.file("lab.plumbpack"));
  const PackFile file(dir.file("lab.plumbpack"));
  const RefinedWalk refined = refineWalk(reader, file, registered);
  EXPECT_GT(refined.windowsUsed, refined.windows / 2);
  std::vector<double> before, after;
  for (std::size_t f = 0; f < reader.frameCount(); ++f) {
    const std::optional<Eigen::Matrix4d> review = registered.review(f), mine = refined.at(f);
    ASSERT_EQ(review.has_value(), mine.has_value()) << "frame " << f;
    if (!review) continue;
    before.push_back(headError(*review, walk.truth, registered.odometry, f));
    after.push_back(headError(*mine, walk.truth, registered.odometry, f));
  }
  ASSERT_GT(after.size(), reader.frameCount() / 2);
  std::cout << "review pose error at the head: median " << quantileOf(before, 0.5) << " m, p95 "
            << quantileOf(before, 0.95) << " m; refined: median " << quantileOf(after, 0.5)
            << " m, p95 " << quantileOf(after, 0.95) << " m\n";
  EXPECT_LT(quantileOf(after, 0.5), 0.012);
  EXPECT_LE(quantileOf(after, 0.5), quantileOf(before, 0.5));
  EXPECT_LT(quantileOf(after, 0.95), 0.5 * quantileOf(before, 0.95));
}

}  // namespace
}  // namespace plumb
