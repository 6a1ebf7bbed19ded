#include "headset/common/WorkCount.h"

#include <memory>
#include <mutex>
#include <vector>

namespace plumb {
namespace {

std::mutex& registryMutex() {
  static std::mutex mutex;
  return mutex;
}

std::vector<std::unique_ptr<detail::ThreadWork>>& registry() {
  static std::vector<std::unique_ptr<detail::ThreadWork>> threads;
  return threads;
}

}  // namespace

const char* workName(Work kind) {
  switch (kind) {
    case Work::FusedPixels:
      return "fusedPixels";
    case Work::DescribedPoints:
      return "describedPoints";
    case Work::NeighbourQueries:
      return "neighbourQueries";
    case Work::FeatureQueries:
      return "featureQueries";
    case Work::Hypotheses:
      return "hypotheses";
  }
  return "?";
}

WorkTally WorkTally::operator-(const WorkTally& before) const {
  WorkTally out;
  for (std::size_t k = 0; k < kWorkKinds; ++k) out.counts[k] = counts[k] - before.counts[k];
  return out;
}

WorkTally& WorkTally::operator+=(const WorkTally& other) {
  for (std::size_t k = 0; k < kWorkKinds; ++k) counts[k] += other.counts[k];
  return *this;
}

detail::ThreadWork& detail::registerThreadWork() {
  const std::lock_guard<std::mutex> lock(registryMutex());
  registry().push_back(std::make_unique<ThreadWork>());
  return *registry().back();
}

WorkTally workSoFar() {
  WorkTally out;
  const std::lock_guard<std::mutex> lock(registryMutex());
  for (const std::unique_ptr<detail::ThreadWork>& t : registry())
    for (std::size_t k = 0; k < kWorkKinds; ++k)
      out.counts[k] += t->counts[k].load(std::memory_order_relaxed);
  return out;
}

}  // namespace plumb
