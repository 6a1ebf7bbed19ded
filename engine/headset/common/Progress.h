#pragma once
// Progress reporting and cooperative cancellation for long engine work.

#include <atomic>
#include <functional>
#include <string>

#include "headset/common/Error.h"

namespace plumb {

/// Passed by const reference into long operations. `report` may be empty. `cancel` may be null;
/// when it is set to true the operation throws Error(ErrorCode::Cancelled) at its next check.
struct Progress {
  std::function<void(const std::string& stage, double fraction)> report;
  const std::atomic<bool>* cancel = nullptr;

  void update(const std::string& stage, double fraction) const {
    throwIfCancelled();
    if (report) report(stage, fraction);
  }
  bool cancelled() const { return cancel != nullptr && cancel->load(std::memory_order_relaxed); }
  void throwIfCancelled() const {
    if (cancelled()) throw Error(ErrorCode::Cancelled, {}, "cancelled by the user");
  }
};

}  // namespace plumb
