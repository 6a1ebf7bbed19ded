#pragma once
// Registration's model side, one workspace at a time: the search structures built once when a
// pack is loaded (WorkspaceIndex), and a room's dense base level read and gridded for one
// registration (WorkspaceBase). Internal to registration.

#include <cstddef>
#include <list>
#include <memory>
#include <mutex>
#include <vector>

#include "headset/pack/Pack.h"
#include "headset/pack/PackReader.h"
#include "headset/registration/FeatureIndex.h"
#include "headset/registration/RegistrationOptions.h"
#include "headset/spatial/RadiusGrid.h"

namespace plumb {

/// A workspace's coarse and fine levels (owned by the pack), their search grids (cells of
/// inlierFactor x the level's voxel) and feature indices.
struct WorkspaceIndex {
  const PackLevel* coarse = nullptr;
  const PackLevel* fine = nullptr;
  std::unique_ptr<RadiusGrid> coarseGrid, fineGrid;
  std::unique_ptr<FeatureIndex> coarseIndex;  ///< Only for the reference coarse stage.
  std::unique_ptr<FeatureIndex> fineIndex;
};

/// Every workspace's index, built in parallel; the fine (and coarse) descriptors of all
/// workspaces share one projection. Throws InvalidArgument when a workspace lacks the
/// descriptors `options` need.
std::vector<std::unique_ptr<WorkspaceIndex>> buildWorkspaceIndices(
    const Pack& pack, const RegistrationOptions& options);

/// A workspace's dense base level and its search grid, for one registration.
struct WorkspaceBase {
  PackLevel read;  ///< Filled when the level came from the file.
  const PackLevel* level = nullptr;
  std::unique_ptr<RadiusGrid> grid;
  /// Heap bytes it holds of its own: the level read from the file and the grid.
  std::size_t memoryBytes() const;
};

/// The base level of `workspace`: the pack's copy when it is in memory, otherwise read from
/// `file` (when given); gridded with cells of `gridCellM`.
std::unique_ptr<WorkspaceBase> loadWorkspaceBase(const Pack& pack, const PackFile* file,
                                                 std::size_t workspace, float gridCellM);

/// The last workspaces' base levels, kept from one registration to the next: a walk registers
/// in the same few rooms again and again, and reading and gridding a room's dense level is a
/// tenth of a registration. What it keeps is bounded in bytes, not in rooms (a corridor's level
/// is ten times a bathroom's): the least recently used go first, and the last one read is
/// always kept. Safe to use from several threads.
class WorkspaceBaseCache {
 public:
  static constexpr std::size_t kDefaultBudgetBytes = std::size_t(16) << 20;
  explicit WorkspaceBaseCache(std::size_t budgetBytes = kDefaultBudgetBytes)
      : budgetBytes_(budgetBytes) {}
  /// loadWorkspaceBase's, from the cache when it holds it.
  std::shared_ptr<const WorkspaceBase> get(const Pack& pack, const PackFile* file,
                                           std::size_t workspace, float gridCellM);

  /// Heap bytes the cached bases hold together.
  std::size_t heldBytes() const;

 private:
  struct Entry {
    std::size_t workspace;
    float gridCellM;
    std::shared_ptr<const WorkspaceBase> base;
  };
  std::size_t heldBytesLocked() const;  ///< heldBytes with mutex_ held.

  std::size_t budgetBytes_;
  mutable std::mutex mutex_;
  std::list<Entry> entries_;  ///< Most recently used first.
};

}  // namespace plumb
