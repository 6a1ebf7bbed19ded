// The C API's library calls (plumb/plumb.h): its version, errors and worker threads, and the
// conversions every other call shares.
#include <mutex>
#include <new>

#include <tbb/global_control.h>

#include "headset/api/ApiObjects.h"
#include "headset/common/Error.h"

namespace plumb::api {
namespace {

thread_local std::string lastErrorMessage;

std::mutex threadLimitMutex;
std::unique_ptr<tbb::global_control> threadLimit;

}  // namespace

void setLastError(const std::string& message) {
  lastErrorMessage = message;
}

PlumbError errorOf(const std::exception& e) {
  const auto* error = dynamic_cast<const Error*>(&e);
  if (error == nullptr) return PLUMB_ERROR_INTERNAL;
  switch (error->code()) {
    case ErrorCode::InvalidArgument:
      return PLUMB_ERROR_INVALID_ARGUMENT;
    case ErrorCode::FileNotFound:
      return PLUMB_ERROR_FILE_NOT_FOUND;
    case ErrorCode::FileUnreadable:
      return PLUMB_ERROR_FILE_UNREADABLE;
    case ErrorCode::Truncated:
      return PLUMB_ERROR_TRUNCATED;
    case ErrorCode::Corrupt:
      return PLUMB_ERROR_CORRUPT;
    case ErrorCode::UnsupportedVersion:
      return PLUMB_ERROR_UNSUPPORTED_VERSION;
    case ErrorCode::UnsupportedFormat:
      return PLUMB_ERROR_UNSUPPORTED_FORMAT;
    case ErrorCode::WriteFailed:
      return PLUMB_ERROR_WRITE_FAILED;
    case ErrorCode::Cancelled:
      return PLUMB_ERROR_CANCELLED;
    case ErrorCode::NotABuilding:
    case ErrorCode::ExternalTool:
      break;
  }
  return PLUMB_ERROR_INTERNAL;
}

void require(const void* pointer, const char* what) {
  if (pointer == nullptr)
    throw Error(ErrorCode::InvalidArgument, "", std::string(what) + " is NULL");
}

void requireIndex(std::size_t index, std::size_t count, const char* what) {
  if (index >= count)
    throw Error(ErrorCode::InvalidArgument, "",
                std::string(what) + " " + std::to_string(index) + " of " + std::to_string(count));
}

Eigen::Matrix4d matrixFromRowMajor(const double m[16]) {
  Eigen::Matrix4d out;
  for (int k = 0; k < 16; ++k) out(k / 4, k % 4) = m[k];
  return out;
}

void rowMajorFromMatrix(const Eigen::Matrix4d& m, double out[16]) {
  for (int k = 0; k < 16; ++k) out[k] = m(k / 4, k % 4);
}

void takeCamera(const PlumbDepthCamera& camera, std::vector<Eigen::Vector3f>& lut,
                Eigen::Matrix4d& rig2cam) {
  require(camera.rays, "the camera's ray table");
  const std::size_t pixels = std::size_t(PLUMB_DEPTH_WIDTH) * PLUMB_DEPTH_HEIGHT;
  lut.resize(pixels);
  for (std::size_t i = 0; i < pixels; ++i)
    lut[i] = Eigen::Vector3f(camera.rays[3 * i], camera.rays[3 * i + 1], camera.rays[3 * i + 2]);
  rig2cam = matrixFromRowMajor(camera.rig_to_camera);
  if (std::abs(rig2cam.determinant()) < 1e-9)
    throw Error(ErrorCode::InvalidArgument, "", "the camera's rig_to_camera is not a pose");
}

DepthFrame depthFrameOf(const PlumbDepthFrame& frame) {
  require(frame.depth_mm, "the frame's depth_mm");
  const std::size_t pixels = std::size_t(PLUMB_DEPTH_WIDTH) * PLUMB_DEPTH_HEIGHT;
  DepthFrame out;
  out.timestamp = frame.timestamp;
  out.depthMm.assign(frame.depth_mm, frame.depth_mm + pixels);
  out.rig2world = matrixFromRowMajor(frame.rig_to_world);
  return out;
}

}  // namespace plumb::api

extern "C" {

uint32_t plumbApiVersion(void) {
  return PLUMB_API_VERSION;
}

const char* plumbErrorName(PlumbError error) {
  switch (error) {
    case PLUMB_OK:
      return "ok";
    case PLUMB_ERROR_INVALID_ARGUMENT:
      return "invalid argument";
    case PLUMB_ERROR_FILE_NOT_FOUND:
      return "file not found";
    case PLUMB_ERROR_FILE_UNREADABLE:
      return "file unreadable";
    case PLUMB_ERROR_TRUNCATED:
      return "truncated";
    case PLUMB_ERROR_CORRUPT:
      return "corrupt";
    case PLUMB_ERROR_UNSUPPORTED_VERSION:
      return "unsupported version";
    case PLUMB_ERROR_UNSUPPORTED_FORMAT:
      return "unsupported format";
    case PLUMB_ERROR_WRITE_FAILED:
      return "write failed";
    case PLUMB_ERROR_CANCELLED:
      return "cancelled";
    case PLUMB_ERROR_OUT_OF_MEMORY:
      return "out of memory";
    case PLUMB_ERROR_INTERNAL:
      return "internal fault";
  }
  return "unknown error";
}

const char* plumbLastErrorMessage(void) {
  return plumb::api::lastErrorMessage.c_str();
}

PlumbError plumbSetWorkerThreads(int32_t threads) {
  return plumb::api::guarded([&] {
    if (threads < 0)
      throw plumb::Error(plumb::ErrorCode::InvalidArgument, "",
                         "worker threads " + std::to_string(threads) + " is negative");
    const std::lock_guard<std::mutex> lock(plumb::api::threadLimitMutex);
    plumb::api::threadLimit.reset();
    if (threads > 0)
      plumb::api::threadLimit = std::make_unique<tbb::global_control>(
          tbb::global_control::max_allowed_parallelism, std::size_t(threads));
  });
}

}  // extern "C"
