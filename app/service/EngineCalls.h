#pragma once
// The headset app's calls into its engine, through the engine's C API (plumb/plumb.h) as a
// device app makes them: handles owned here and released when they go, and a failed call
// turned back into a plumb::Error (its code and message), which the app reports as for any
// other error.
#include <string>
#include <utility>

#include <plumb/plumb.h>

#include <Eigen/Core>
#include <vector>

namespace plumb {
struct DepthFrame;
struct Recording;
}  // namespace plumb

namespace plumb::service {

/// An engine handle, released when this goes.
template <typename Handle, void (*Release)(Handle)>
class Owned {
 public:
  Owned() = default;
  explicit Owned(Handle handle) : handle_(handle) {}
  ~Owned() { Release(handle_); }
  Owned(Owned&& other) noexcept : handle_(std::exchange(other.handle_, nullptr)) {}
  Owned& operator=(Owned&& other) noexcept {
    std::swap(handle_, other.handle_);
    return *this;
  }
  Owned(const Owned&) = delete;
  Owned& operator=(const Owned&) = delete;
  Handle get() const { return handle_; }
  Handle* out() { return &handle_; }

 private:
  Handle handle_ = nullptr;
};

using OwnedPack = Owned<PlumbPack, plumbPackRelease>;
using OwnedCapture = Owned<PlumbCapture, plumbCaptureRelease>;
using OwnedResult = Owned<PlumbResult, plumbResultRelease>;
using OwnedSessionLog = Owned<PlumbSessionLog, plumbSessionLogRelease>;
using OwnedWalk = Owned<PlumbWalk, plumbWalkRelease>;

/// Throws plumb::Error with the engine's message (and the code it maps to) unless `error` is
/// PLUMB_OK.
void check(PlumbError error);

OwnedPack openPack(const std::string& path);
/// A capture with `recording`'s depth camera (its ray table and extrinsics).
OwnedCapture captureFor(const Recording& recording);
/// A walk against `pack` with the depth camera of `lut` and `rig2cam`.
OwnedWalk walkFor(PlumbPack pack, const std::vector<Eigen::Vector3f>& lut,
                  const Eigen::Matrix4d& rig2cam);
/// `frame` as the C API takes it (its depth image borrowed, not copied); throws Error naming
/// `index` when it is not 320 x 288.
PlumbDepthFrame cFrameOf(const DepthFrame& frame, std::size_t index);
/// Registers what `capture` has fused against `pack`, kidnapped.
OwnedResult registerCapture(PlumbPack pack, PlumbCapture capture);
/// Appends `result`'s registration record to the session log at `path`.
void logRegistration(const std::string& path, PlumbResult result);
/// "registered", "ambiguous" or "failed".
const char* statusName(std::int32_t status);

}  // namespace plumb::service
