#pragma once
// The work the engine does, counted by kind where it is done: depth pixels fused, points
// described (normals, FPFH), neighbour queries on a grid, descriptor queries, RANSAC
// hypotheses scored. Time on a device cannot be measured on the desktop (nor under qemu), but
// the work can: a stage's cost on a device is its work times the device CPU's time per unit,
// which this machine's time per unit scaled by CPU class estimates (README, "The engine on
// ARM64").
//
// Each thread counts into its own counters (no shared cache line, no atomic read-modify-write),
// and workSoFar() sums every thread's. The counts are the process's: a caller takes the
// difference across what it measures, one registration at a time.

#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>

namespace plumb {

enum class Work : std::size_t {
  FusedPixels,       ///< Depth pixels that became points (ScanFusion, PosedFusion).
  DescribedPoints,   ///< Points given a normal or an FPFH descriptor.
  NeighbourQueries,  ///< Queries on a RadiusGrid (ICP pairs, scores, normals, FPFH).
  FeatureQueries,    ///< Nearest-descriptor queries (FeatureIndex).
  Hypotheses,        ///< RANSAC hypotheses scored.
};
constexpr std::size_t kWorkKinds = 5;

/// "fusedPixels", "describedPoints", ... (the JSON keys).
const char* workName(Work kind);

/// Counts per kind; a difference of two is the work between them.
struct WorkTally {
  std::array<std::uint64_t, kWorkKinds> counts{};
  std::uint64_t operator[](Work kind) const { return counts[std::size_t(kind)]; }
  WorkTally operator-(const WorkTally& before) const;
  WorkTally& operator+=(const WorkTally& other);
};

namespace detail {
struct ThreadWork {
  std::array<std::atomic<std::uint64_t>, kWorkKinds> counts{};
};
/// The calling thread's counters, registered on its first count and kept for the process's
/// life, so that a finished thread's work still counts.
ThreadWork& registerThreadWork();
inline ThreadWork& threadWork() {
  static thread_local ThreadWork* mine = &registerThreadWork();
  return *mine;
}
}  // namespace detail

/// Adds `amount` of `kind` to the calling thread's count: a load and a store, no lock.
inline void countWork(Work kind, std::uint64_t amount) {
  std::atomic<std::uint64_t>& c = detail::threadWork().counts[std::size_t(kind)];
  c.store(c.load(std::memory_order_relaxed) + amount, std::memory_order_relaxed);
}

/// Every thread's counts so far, summed.
WorkTally workSoFar();

}  // namespace plumb
