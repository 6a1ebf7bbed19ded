// QR marker maths: the code frame on a wall, the pose from one or several detections made
// from known poses, and the rejection of a marker that moved after it was surveyed.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>

#include "headset/common/Error.h"
#include "headset/markers/MarkerPose.h"

namespace plumb {
namespace {

Eigen::Matrix4d pose(double yawDeg, double pitchDeg, const Vec3d& t) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.topLeftCorner<3, 3>() = (Eigen::AngleAxisd(yawDeg * M_PI / 180, Vec3d::UnitZ()) *
                             Eigen::AngleAxisd(pitchDeg * M_PI / 180, Vec3d::UnitX()))
                                .toRotationMatrix();
  m.topRightCorner<3, 1>() = t;
  return m;
}

PackMarker markerAt(const std::string& id, const Vec3d& centre, const Vec3d& normal) {
  PackMarker m;
  m.id = id;
  m.sizeM = 0.15;
  m.T_bim_from_marker = markerFrameOnSurface(centre, normal, m.sizeM);
  return m;
}

/// What the headset reports for `marker` when its world is `T_bim_from_world` away.
MarkerDetection seen(const PackMarker& m, const Eigen::Matrix4d& T_bim_from_world) {
  return {m.id, T_bim_from_world.inverse() * m.T_bim_from_marker};
}

double translationError(const Eigen::Matrix4d& a, const Eigen::Matrix4d& b) {
  return (a.topRightCorner<3, 1>() - b.topRightCorner<3, 1>()).norm();
}

TEST(MarkerFrame, FollowsTheHoloLensConventionOnAWall) {
  // A wall facing +X (its normal points into the room, towards the viewer).
  const Eigen::Matrix4d m = markerFrameOnSurface(Vec3d(2, 3, 1.5), Vec3d(1, 0, 0), 0.2);
  const Vec3d x = m.block<3, 1>(0, 0), y = m.block<3, 1>(0, 1), z = m.block<3, 1>(0, 2);
  EXPECT_TRUE(z.isApprox(Vec3d(-1, 0, 0)));  // into the paper
  EXPECT_TRUE(y.isApprox(Vec3d(0, 0, -1)));  // down the left edge
  EXPECT_TRUE(x.isApprox(Vec3d(0, 1, 0)));   // along the top edge, to the viewer's right
  const Eigen::Matrix3d rotation = m.topLeftCorner<3, 3>();
  EXPECT_NEAR(rotation.determinant(), 1.0, 1e-12);
  PackMarker marker;
  marker.sizeM = 0.2;
  marker.T_bim_from_marker = m;
  EXPECT_TRUE(marker.centreBim().isApprox(Vec3d(2, 3, 1.5)));
  // The origin is the top-left corner: up and to the viewer's left of the centre.
  EXPECT_TRUE(marker.cornersBim()[0].isApprox(Vec3d(2, 2.9, 1.6)));
  EXPECT_TRUE(marker.cornersBim()[2].isApprox(Vec3d(2, 3.1, 1.4)));
}

TEST(MarkerPose, OneOrSeveralMarkersGiveTheKnownPose) {
  const Eigen::Matrix4d truth = pose(37, 0, Vec3d(512340.0, 5401230.0, 310.5)) *
                                pose(0, 90, Vec3d::Zero());  // WinRT Y up -> BIM Z up
  const std::vector<PackMarker> markers = {
      markerAt("M01", truth.topRightCorner<3, 1>() + Vec3d(2, 0, 1.4), Vec3d(-1, 0, 0)),
      markerAt("M02", truth.topRightCorner<3, 1>() + Vec3d(0, 3, 1.5), Vec3d(0, -1, 0)),
      markerAt("M03", truth.topRightCorner<3, 1>() + Vec3d(-2, 1, 1.2), Vec3d(1, 0, 0))};
  const MarkerPose one = poseFromMarkers(markers, {seen(markers[0], truth)});
  ASSERT_TRUE(one.found) << one.reason;
  EXPECT_EQ(one.used, 1);
  EXPECT_LT(translationError(one.T_bim_from_world, truth), 1e-6);
  const Eigen::Matrix3d found = one.T_bim_from_world.topLeftCorner<3, 3>();
  const Eigen::Matrix3d expected = truth.topLeftCorner<3, 3>();
  EXPECT_TRUE(found.isApprox(expected, 1e-9));
  const MarkerPose all = poseFromMarkers(markers, {seen(markers[0], truth),
                                                   seen(markers[1], truth),
                                                   seen(markers[2], truth),
                                                   {"XYZ", Eigen::Matrix4d::Identity()}});
  ASSERT_TRUE(all.found) << all.reason;
  EXPECT_EQ(all.used, 3);
  EXPECT_LT(translationError(all.T_bim_from_world, truth), 1e-6);
  EXPECT_NE(all.reason.find("'XYZ'"), std::string::npos);  // named, and ignored
  for (const MarkerResidual& r : all.residuals) EXPECT_LT(r.residualM, 1e-6);

  // With jitter of a few millimetres on each detection, three markers do better than the
  // worst of them alone.
  std::mt19937 rng(5);
  std::normal_distribution<double> jitter(0, 0.003);
  double alone = 0, together = 0;
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<MarkerDetection> noisy;
    double worst = 0;
    for (const PackMarker& m : markers) {
      MarkerDetection d = seen(m, truth);
      d.T_world_from_code.topRightCorner<3, 1>() += Vec3d(jitter(rng), jitter(rng), jitter(rng));
      d.T_world_from_code =
          d.T_world_from_code * pose(jitter(rng) * 20, jitter(rng) * 20, Vec3d::Zero());
      worst =
          std::max(worst, translationError(poseFromMarkers(markers, {d}).T_bim_from_world, truth));
      noisy.push_back(d);
    }
    alone += worst;
    together += translationError(poseFromMarkers(markers, noisy).T_bim_from_world, truth);
  }
  EXPECT_LT(together, alone);
}

TEST(MarkerPose, AMarkerMovedSinceTheSurveyIsRejected) {
  const Eigen::Matrix4d truth = pose(-12, 90, Vec3d(3, 4, 0.2));
  std::vector<PackMarker> markers;
  for (int k = 0; k < 4; ++k) {
    const double a = k * M_PI / 2;
    markers.push_back(markerAt("M0" + std::to_string(k + 1),
                               Vec3d(3 + 3 * std::cos(a), 4 + 3 * std::sin(a), 1.5),
                               Vec3d(-std::cos(a), -std::sin(a), 0)));
  }
  std::vector<MarkerDetection> detections;
  for (const PackMarker& m : markers) detections.push_back(seen(m, truth));
  // M03 was peeled off and stuck back 25 cm further along its wall.
  PackMarker moved = markers[2];
  moved.T_bim_from_marker.topRightCorner<3, 1>() +=
      0.25 * moved.T_bim_from_marker.block<3, 1>(0, 0);
  detections[2] = seen(moved, truth);
  const MarkerPose result = poseFromMarkers(markers, detections);
  ASSERT_TRUE(result.found) << result.reason;
  EXPECT_EQ(result.used, 3);
  EXPECT_LT(translationError(result.T_bim_from_world, truth), 1e-6);
  ASSERT_EQ(result.residuals.size(), 4u);
  EXPECT_TRUE(result.residuals[2].rejected);
  EXPECT_GT(result.residuals[2].residualM, 0.2);
  EXPECT_NE(result.reason.find("M03"), std::string::npos);
  for (int k : {0, 1, 3}) EXPECT_FALSE(result.residuals[std::size_t(k)].rejected);

  // Two markers alone that disagree give no pose: either could be the one that moved.
  const MarkerPose two = poseFromMarkers(markers, {detections[0], detections[2]});
  EXPECT_FALSE(two.found);
  EXPECT_NE(two.reason.find("disagree"), std::string::npos) << two.reason;
  // And nothing seen is said so.
  EXPECT_FALSE(poseFromMarkers(markers, {}).found);
}

TEST(MarkerSet, RefusesMarkersTheDeviceCannotUse) {
  std::vector<PackMarker> markers = {markerAt("M01", Vec3d(0, 0, 1.5), Vec3d(1, 0, 0))};
  EXPECT_NO_THROW(validateMarkers(markers, 1));
  markers[0].sizeM = 0.049;
  EXPECT_THROW(validateMarkers(markers, 1), Error);
  markers[0].sizeM = 0.15;
  markers[0].element = 3;
  EXPECT_THROW(validateMarkers(markers, 1), Error);
  markers[0].element = 0;
  markers[0].T_bim_from_marker(0, 0) = 2;  // not a rotation
  EXPECT_THROW(validateMarkers(markers, 1), Error);
}

}  // namespace
}  // namespace plumb
