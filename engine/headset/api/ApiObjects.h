#pragma once
// What the C API's opaque handles hold (plumb/plumb.h), and the guard every entry point runs
// its work in: no exception crosses the C boundary; it becomes a PlumbError and this thread's
// message. Internal to the engine.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "headset/capture/ScanFusion.h"
#include "headset/common/WorkCount.h"
#include "headset/pack/PackReader.h"
#include "headset/registration/Registration.h"
#include "headset/registration/WalkTracker.h"
#include "headset/session/SessionLog.h"
#include "plumb/plumb.h"

struct PlumbPackObject {
  std::unique_ptr<plumb::PackFile> file;  ///< Opened from a path: base levels read on demand.
  std::optional<plumb::Pack> inMemory;    ///< Opened from bytes: every level in memory.
  plumb::RegistrationOptions options;
  std::unique_ptr<plumb::RegistrationModel> model;
  const plumb::Pack& pack() const { return file ? file->pack() : *inMemory; }
};

struct PlumbCaptureObject {
  bool hasCamera = false;
  std::vector<Eigen::Vector3f> lut;
  Eigen::Matrix4d rig2cam = Eigen::Matrix4d::Identity();
  plumb::ScanFusion fusion;
  std::optional<std::uint64_t> lastTimestamp;  ///< The last depth frame's, once one came.
  double fuseSeconds = 0;
  plumb::WorkTally fuseWork;
  std::string guidance;  ///< The last plumbCaptureGetGuidance's.
};

struct PlumbResultObject {
  plumb::RegistrationResult result;
  std::vector<plumb::RegistrationStage> stages;  ///< "fuse", "features", then the result's.
};

struct PlumbWalkObject {
  const PlumbPackObject* pack = nullptr;
  std::unique_ptr<plumb::WalkTracker> tracker;
  std::optional<plumb::WalkRegistration> finished;
  const std::vector<plumb::WalkAttempt>& attempts() const {
    return finished ? finished->attempts : tracker->attempts();
  }
};

struct PlumbSessionLogObject {
  std::unique_ptr<plumb::SessionLogWriter> writer;
};

namespace plumb::api {

/// Throws Error(InvalidArgument) naming `what` when `pointer` is null.
void require(const void* pointer, const char* what);
/// Throws Error(InvalidArgument) unless `index` is below `count` of what `what` names.
void requireIndex(std::size_t index, std::size_t count, const char* what);

Eigen::Matrix4d matrixFromRowMajor(const double m[16]);
void rowMajorFromMatrix(const Eigen::Matrix4d& m, double out[16]);

/// The camera's ray table and extrinsics, checked.
void takeCamera(const PlumbDepthCamera& camera, std::vector<Eigen::Vector3f>& lut,
                Eigen::Matrix4d& rig2cam);
/// A C depth frame as the engine's, its size checked.
DepthFrame depthFrameOf(const PlumbDepthFrame& frame);

/// The pack's registration options with what `prior` (may be null) knows, checked.
RegistrationOptions registrationOptions(const PlumbPackObject& pack, const PlumbPrior* prior);

/// What the last failure on this thread was (guarded() sets it).
void setLastError(const std::string& message);
PlumbError errorOf(const std::exception& e);

/// Runs `work`, turning what it throws into a PlumbError and this thread's message (a call
/// that succeeds leaves the message of the last that failed).
template <typename Work>
PlumbError guarded(Work&& work) {
  try {
    work();
    return PLUMB_OK;
  } catch (const std::bad_alloc&) {
    setLastError("out of memory");
    return PLUMB_ERROR_OUT_OF_MEMORY;
  } catch (const std::exception& e) {
    const PlumbError error = errorOf(e);
    setLastError(e.what());
    return error;
  } catch (...) {
    setLastError("an unknown fault in the engine");
    return PLUMB_ERROR_INTERNAL;
  }
}

}  // namespace plumb::api
