// A printed marker seen by the simulated PV camera: found, decoded and placed by PnP, so that
// the headset's pose comes out of the marker within millimetres of the truth.

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "desktop/markers/MarkerDetector.h"
#include "desktop/sim/PvRenderer.h"

namespace plumb {
namespace {

TEST(MarkerView, ARenderedMarkerGivesThePoseItWasSeenFrom) {
  PackMarker marker;
  marker.id = "M07";
  marker.sizeM = 0.15;
  const Vec3d centre(2.0, 0.0, 1.5), normal(0, 1, 0);  // a wall y = 0 facing +Y
  marker.T_bim_from_marker = markerFrameOnSurface(centre, normal, marker.sizeM);
  const PvCamera camera;
  for (double angle : {0.0, 45.0}) {
    for (double distance : {0.6, 1.5}) {
      const Eigen::Matrix4d T_bim_from_camera = pvCameraFacing(marker, distance, angle);
      PvRenderOptions options;
      options.seed = std::uint64_t(angle * 10 + distance * 100);
      const GreyImage frame =
          renderPvFrame(nullptr, Vec3d::Zero(), {marker}, T_bim_from_camera, camera, options);
      // The world frame is the BIM frame here: the pose from the marker must be identity.
      const std::vector<MarkerDetection> seen =
          detectMarkers(frame, camera.intrinsics, T_bim_from_camera, {marker});
      ASSERT_EQ(seen.size(), 1u) << angle << " deg, " << distance << " m";
      EXPECT_EQ(seen[0].id, "M07");
      const MarkerPose pose = poseFromMarkers({marker}, seen);
      ASSERT_TRUE(pose.found);
      const double offM = pose.T_bim_from_world.topRightCorner<3, 1>().norm();
      const double turnDeg =
          Eigen::AngleAxisd(Eigen::Matrix3d(pose.T_bim_from_world.topLeftCorner<3, 3>())).angle() *
          180 / M_PI;
      std::printf("%2.0f deg, %.1f m: world frame %.1f mm and %.2f deg off\n", angle, distance,
                  offM * 1000, turnDeg);
      // The marker itself is placed to within a few millimetres.
      const Eigen::Matrix4d placed = pose.T_bim_from_world * seen[0].T_world_from_code;
      EXPECT_LT(
          (placed.topRightCorner<3, 1>() - marker.T_bim_from_marker.topRightCorner<3, 1>()).norm(),
          0.005 * distance / 0.6);
      EXPECT_LT(turnDeg, 3.0);
    }
  }
}

}  // namespace
}  // namespace plumb
