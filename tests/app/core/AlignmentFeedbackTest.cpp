// Live feedback while a pose is nudged by hand (AlignmentFeedback): the scan's fit to the kept
// room at any T_bim_from_world, measured as registration measures it, the same wherever the
// headset's world origin was.

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "core/AlignmentFeedback.h"
#include "headset/common/Error.h"
#include "headset/registration/RegistrationFrames.h"

namespace plumb {
namespace {

constexpr double kBaseM = 0.05;

// A room 4 x 3 x 2.5 m in the pack frame, its floor, ceiling and two walls sampled at 5 cm.
std::shared_ptr<PackLevel> boxRoom() {
  auto level = std::make_shared<PackLevel>();
  level->voxelM = float(kBaseM);
  for (double a = 0; a <= 4.0; a += kBaseM)
    for (double b = 0; b <= 3.0; b += kBaseM) {
      level->points.emplace_back(float(a), float(b), 0.0f);
      level->points.emplace_back(float(a), float(b), 2.5f);
    }
  for (double a = 0; a <= 4.0; a += kBaseM)
    for (double z = 0; z <= 2.5; z += kBaseM) level->points.emplace_back(float(a), 0.0f, float(z));
  for (double b = 0; b <= 3.0; b += kBaseM)
    for (double z = 0; z <= 2.5; z += kBaseM) level->points.emplace_back(0.0f, float(b), float(z));
  level->normals.assign(level->points.size(), Vec3f::UnitZ());
  return level;
}

Eigen::Matrix4d bimFromWorldTruth(const Vec3d& packOrigin) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.topLeftCorner<3, 3>() = Eigen::AngleAxisd(0.4, Vec3d::UnitZ()).toRotationMatrix();
  m.topRightCorner<3, 1>() = packOrigin + Vec3d(1.0, -0.5, 0.0);
  return m * levelFromWorld().cast<double>();
}

// The outcome of a registration that kept `room`: its scan is the room's own points as a
// headset at `headsetWorld` saw them in the true pose.
RegisterOutcome keptRoom(const std::shared_ptr<PackLevel>& room, const Vec3d& packOrigin,
                         const Vec3d& headsetWorld) {
  RegisterOutcome outcome;
  outcome.keptBase = room;
  outcome.packOrigin = packOrigin;
  outcome.packParameters.baseM = kBaseM;
  PreparedScan& scan = outcome.registration.scan;
  scan.headsetWorld = headsetWorld;
  scan.scanFromWorld = scanFrameAt(headsetWorld, 20.0);
  const Eigen::Matrix4d scanFromPack =
      packFromScan(bimFromWorldTruth(packOrigin), packOrigin, scan.scanFromWorld)
          .cast<double>()
          .inverse();
  for (const Vec3f& p : room->points)
    scan.base.points.emplace_back(
        (scanFromPack * p.cast<double>().homogeneous()).head<3>().cast<float>());
  return outcome;
}

Eigen::Matrix4d shiftedInBim(const Eigen::Matrix4d& pose, const Vec3d& by) {
  Eigen::Matrix4d shift = Eigen::Matrix4d::Identity();
  shift.topRightCorner<3, 1>() = by;
  return shift * pose;
}

TEST(AlignmentFeedback, TheTruePoseFitsEveryPointAndANudgeAwayFitsFewer) {
  const Vec3d origin(1000.0, 2000.0, 50.0);
  const AlignmentFeedback feedback(keptRoom(boxRoom(), origin, Vec3d(2, 1.6, -1)));
  const Eigen::Matrix4d truth = bimFromWorldTruth(origin);
  const Fitness atTruth = feedback.at(truth);
  EXPECT_DOUBLE_EQ(atTruth.share, 1.0);
  EXPECT_DOUBLE_EQ(atTruth.tightShare, 1.0);
  EXPECT_LT(atTruth.rmse, 1e-3);
  // Up 40 cm: the floor and ceiling leave the model; the walls stay on it.
  const Fitness up = feedback.at(shiftedInBim(truth, Vec3d(0, 0, 0.4)));
  EXPECT_LT(up.share, 0.8);
  EXPECT_GT(up.share, 0.2);
  // Each further step away fits no better.
  double last = atTruth.share;
  for (double dx : {0.01, 0.05, 0.1, 0.2, 0.4}) {
    const Fitness f = feedback.at(shiftedInBim(truth, Vec3d(dx, dx, dx)));
    EXPECT_LE(f.share, last + 1e-12) << dx;
    last = f.share;
  }
  EXPECT_LT(last, 0.5);
}

TEST(AlignmentFeedback, TheFitDoesNotDependOnWhereTheWorldOriginWas) {
  const Vec3d origin(0, 0, 0);
  const auto room = boxRoom();
  const AlignmentFeedback near(keptRoom(room, origin, Vec3d(2, 1.6, -1)));
  const AlignmentFeedback far(keptRoom(room, origin, Vec3d(-29, 1.2, 24)));
  const Eigen::Matrix4d nudged = shiftedInBim(bimFromWorldTruth(origin), Vec3d(0.03, 0, 0.12));
  EXPECT_NEAR(near.at(nudged).share, far.at(nudged).share, 1e-3);
  EXPECT_NEAR(near.at(nudged).rmse, far.at(nudged).rmse, 1e-4);
}

TEST(AlignmentFeedback, WithoutAKeptRoomItSaysSo) {
  RegisterOutcome outcome;
  try {
    AlignmentFeedback feedback(outcome);
    FAIL() << "no kept room was accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::InvalidArgument);
    EXPECT_NE(std::string(e.what()).find("no registered workspace"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace plumb
