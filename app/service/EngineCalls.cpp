#include "service/EngineCalls.h"

#include "headset/capture/Recording.h"
#include "headset/common/Error.h"

namespace plumb::service {
namespace {

ErrorCode codeOf(PlumbError error) {
  switch (error) {
    case PLUMB_ERROR_FILE_NOT_FOUND:
      return ErrorCode::FileNotFound;
    case PLUMB_ERROR_FILE_UNREADABLE:
      return ErrorCode::FileUnreadable;
    case PLUMB_ERROR_TRUNCATED:
      return ErrorCode::Truncated;
    case PLUMB_ERROR_CORRUPT:
      return ErrorCode::Corrupt;
    case PLUMB_ERROR_UNSUPPORTED_VERSION:
      return ErrorCode::UnsupportedVersion;
    case PLUMB_ERROR_UNSUPPORTED_FORMAT:
      return ErrorCode::UnsupportedFormat;
    case PLUMB_ERROR_WRITE_FAILED:
      return ErrorCode::WriteFailed;
    case PLUMB_ERROR_CANCELLED:
      return ErrorCode::Cancelled;
    default:
      return ErrorCode::InvalidArgument;
  }
}

void toRowMajor(const Eigen::Matrix4d& m, double out[16]) {
  for (int k = 0; k < 16; ++k) out[k] = m(k / 4, k % 4);
}

/// The depth camera of `lut` and `rig2cam`, its rays kept in `rays`.
PlumbDepthCamera cameraOf(const std::vector<Eigen::Vector3f>& lut, const Eigen::Matrix4d& rig2cam,
                          std::vector<float>& rays) {
  rays.clear();
  rays.reserve(3 * lut.size());
  for (const Eigen::Vector3f& r : lut) rays.insert(rays.end(), {r.x(), r.y(), r.z()});
  if (rays.size() != std::size_t(3) * PLUMB_DEPTH_WIDTH * PLUMB_DEPTH_HEIGHT)
    throw Error(
        ErrorCode::FileUnreadable, "",
        "the recording's ray table has " + std::to_string(lut.size()) + " rays, not 320 x 288");
  PlumbDepthCamera camera{};
  camera.rays = rays.data();
  toRowMajor(rig2cam, camera.rig_to_camera);
  return camera;
}

}  // namespace

void check(PlumbError error) {
  if (error == PLUMB_OK) return;
  // The engine's message already names the file ("path: detail").
  throw Error(codeOf(error), "", plumbLastErrorMessage());
}

OwnedPack openPack(const std::string& path) {
  OwnedPack pack;
  check(plumbPackOpen(path.c_str(), pack.out()));
  return pack;
}

OwnedCapture captureFor(const Recording& recording) {
  std::vector<float> rays;
  const PlumbDepthCamera camera = cameraOf(recording.lut, recording.rig2cam, rays);
  OwnedCapture capture;
  check(plumbCaptureNew(&camera, capture.out()));
  return capture;
}

OwnedWalk walkFor(PlumbPack pack, const std::vector<Eigen::Vector3f>& lut,
                  const Eigen::Matrix4d& rig2cam) {
  std::vector<float> rays;
  const PlumbDepthCamera camera = cameraOf(lut, rig2cam, rays);
  OwnedWalk walk;
  check(plumbWalkNew(pack, &camera, nullptr, walk.out()));
  return walk;
}

PlumbDepthFrame cFrameOf(const DepthFrame& frame, std::size_t index) {
  if (frame.depthMm.size() != std::size_t(PLUMB_DEPTH_WIDTH) * PLUMB_DEPTH_HEIGHT)
    throw Error(ErrorCode::FileUnreadable, "",
                "frame " + std::to_string(index) + " is not 320 x 288");
  PlumbDepthFrame f{};
  f.timestamp = frame.timestamp;
  f.depth_mm = frame.depthMm.data();
  toRowMajor(frame.rig2world, f.rig_to_world);
  return f;
}

OwnedResult registerCapture(PlumbPack pack, PlumbCapture capture) {
  OwnedResult result;
  check(plumbRegister(pack, capture, nullptr, nullptr, nullptr, result.out()));
  return result;
}

void logRegistration(const std::string& path, PlumbResult result) {
  OwnedSessionLog log;
  check(plumbSessionLogOpen(path.c_str(), log.out()));
  check(plumbSessionLogAppendResult(log.get(), result));
}

const char* statusName(std::int32_t status) {
  switch (status) {
    case PLUMB_REGISTERED:
      return "registered";
    case PLUMB_AMBIGUOUS:
      return "ambiguous";
    default:
      return "failed";
  }
}

}  // namespace plumb::service
