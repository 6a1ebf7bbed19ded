// The frames registration moves between (RegistrationFrames.h): the scan frame is levelled, has
// its origin at the headset and its +Y along the first gaze; the pack pose and T_bim_from_world
// convert both ways, wherever the world origin is.

#include <gtest/gtest.h>

#include <cmath>

#include <Eigen/Geometry>

#include "headset/registration/RegistrationFrames.h"

namespace plumb {
namespace {

Vec3d moved(const Eigen::Matrix4d& m, const Vec3d& p) {
  return (m * p.homogeneous()).head<3>();
}

// The gaze of heading `deg` as ScanFusion measures it: about world +Y, from world -Z.
Vec3d gazeAtHeading(double deg) {
  return Eigen::AngleAxisd(deg * M_PI / 180.0, Vec3d::UnitY()) * Vec3d(0, 0, -1);
}

Eigen::Matrix4d rigid(double yawRad, double pitchRad, const Vec3d& t) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.topLeftCorner<3, 3>() =
      (Eigen::AngleAxisd(yawRad, Vec3d::UnitZ()) * Eigen::AngleAxisd(pitchRad, Vec3d::UnitX()))
          .toRotationMatrix();
  m.topRightCorner<3, 1>() = t;
  return m;
}

TEST(RegistrationFrames, LevelFromWorldTurnsWorldUpToZUpAndKeepsHandedness) {
  const Eigen::Matrix4d level = levelFromWorld().cast<double>();
  EXPECT_LT((moved(level, Vec3d::UnitY()) - Vec3d::UnitZ()).norm(), 1e-12);
  EXPECT_LT((moved(level, Vec3d::UnitX()) - Vec3d::UnitX()).norm(), 1e-12);
  EXPECT_LT((moved(level, -Vec3d::UnitZ()) - Vec3d::UnitY()).norm(), 1e-12);
  EXPECT_NEAR(level.block(0, 0, 3, 3).determinant(), 1.0, 1e-12);
}

TEST(RegistrationFrames, TheScanFrameHasItsOriginAtTheHeadsetAndTheFirstGazeAlongPlusY) {
  const Vec3d headset(31.5, 1.6, -12.25);  // the app started 30 m away
  for (double heading : {-179.0, -90.0, -12.5, 0.0, 45.0, 90.0, 135.0, 180.0}) {
    SCOPED_TRACE(heading);
    const Eigen::Matrix4d scan = scanFrameAt(headset, heading);
    EXPECT_LT(moved(scan, headset).norm(), 1e-9);
    const Vec3d gaze = moved(scan, headset + gazeAtHeading(heading)) - moved(scan, headset);
    EXPECT_LT((gaze - Vec3d::UnitY()).norm(), 1e-9);
    const Vec3d up = moved(scan, headset + Vec3d::UnitY()) - moved(scan, headset);
    EXPECT_LT((up - Vec3d::UnitZ()).norm(), 1e-9);
    EXPECT_NEAR(scan.block(0, 0, 3, 3).determinant(), 1.0, 1e-12);
  }
}

TEST(RegistrationFrames, PackPoseAndBimPoseConvertBothWaysWhereverTheWorldOriginIs) {
  const Vec3d packOrigin(412345.25, 5612345.5, 101.75);  // georeferenced models sit far out
  const Eigen::Matrix4d bimFromWorldTruth =
      rigid(0.7, 0.0, packOrigin + Vec3d(3, -2, 0)) * levelFromWorld().cast<double>();
  for (const Vec3d& headset : {Vec3d(0, 1.6, 0), Vec3d(-28, 1.2, 17)}) {
    const Eigen::Matrix4d scanFromWorld = scanFrameAt(headset, 33.0);
    const Eigen::Matrix4f pack = packFromScan(bimFromWorldTruth, packOrigin, scanFromWorld);
    // A scan point at the headset lands where the headset is in the pack frame.
    const Vec3d headsetPack = moved(bimFromWorldTruth, headset) - packOrigin;
    const Vec3f atHeadset = (pack * Vec3f::Zero().homogeneous()).head<3>();
    EXPECT_LT((atHeadset.cast<double>() - headsetPack).norm(), 1e-3);
    const Eigen::Matrix4d back = bimFromWorld(pack, packOrigin, scanFromWorld);
    // Back to the BIM pose: exact to float precision where the headset was.
    EXPECT_LT((moved(back, headset) - moved(bimFromWorldTruth, headset)).norm(), 1e-3);
    EXPECT_LT((back.topLeftCorner<3, 3>() - bimFromWorldTruth.topLeftCorner<3, 3>()).norm(), 1e-5);
  }
}

}  // namespace
}  // namespace plumb
