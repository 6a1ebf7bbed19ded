#include "headset/registration/WorkspaceIndex.h"

#include <algorithm>

#include <tbb/parallel_for.h>

#include "headset/common/Error.h"
#include "headset/registration/ScanPreparation.h"

namespace plumb {
namespace {

void requireDescriptors(const PackWorkspace& ws, bool coarseDescriptorsUsed) {
  const PackLevel& fine = ws.level(PackLevelId::Fine);
  const PackLevel& coarse = ws.level(PackLevelId::Coarse);
  const bool coarseMissing = coarseDescriptorsUsed && coarse.fpfh.empty() && !coarse.points.empty();
  if (fine.fpfh.empty() != fine.points.empty() || coarseMissing) {
    throw Error(ErrorCode::InvalidArgument, {},
                "workspace '" + ws.name + "' lacks the descriptors registration needs");
  }
}

}  // namespace

std::vector<std::unique_ptr<WorkspaceIndex>> buildWorkspaceIndices(
    const Pack& pack, const RegistrationOptions& options) {
  std::vector<std::unique_ptr<WorkspaceIndex>> out(pack.workspaces.size());
  const bool coarseDescriptorsUsed = usesCoarseDescriptors(options);
  // One projection per level of the pack's descriptors, shared by every workspace's index.
  std::vector<const QuantizedFpfh*> fineDescriptors, coarseDescriptors;
  for (const PackWorkspace& ws : pack.workspaces) {
    fineDescriptors.push_back(&ws.level(PackLevelId::Fine).fpfh);
    coarseDescriptors.push_back(&ws.level(PackLevelId::Coarse).fpfh);
    requireDescriptors(ws, coarseDescriptorsUsed);
  }
  const FeatureProjection fineAxes = principalAxes(fineDescriptors, options.featureDimensions);
  const FeatureProjection coarseAxes =
      coarseDescriptorsUsed ? principalAxes(coarseDescriptors, options.featureDimensions)
                            : FeatureProjection{};
  tbb::parallel_for(std::size_t(0), pack.workspaces.size(), [&](std::size_t w) {
    const PackWorkspace& ws = pack.workspaces[w];
    auto index = std::make_unique<WorkspaceIndex>();
    index->coarse = &ws.level(PackLevelId::Coarse);
    index->fine = &ws.level(PackLevelId::Fine);
    index->coarseGrid = std::make_unique<RadiusGrid>(index->coarse->points,
                                                     options.inlierFactor * index->coarse->voxelM);
    index->fineGrid = std::make_unique<RadiusGrid>(index->fine->points,
                                                   options.inlierFactor * index->fine->voxelM);
    if (coarseDescriptorsUsed)
      index->coarseIndex =
          std::make_unique<FeatureIndex>(std::vector<const QuantizedFpfh*>{&index->coarse->fpfh},
                                         coarseAxes, options.featureRerank);
    index->fineIndex = std::make_unique<FeatureIndex>(
        std::vector<const QuantizedFpfh*>{&index->fine->fpfh}, fineAxes, options.featureRerank);
    out[w] = std::move(index);
  });
  return out;
}

std::unique_ptr<WorkspaceBase> loadWorkspaceBase(const Pack& pack, const PackFile* file,
                                                 std::size_t workspace, float gridCellM) {
  auto out = std::make_unique<WorkspaceBase>();
  const PackLevel& inMemory = pack.workspaces[workspace].level(PackLevelId::Base);
  if (inMemory.points.empty() && file != nullptr) {
    out->read = file->readLevel(workspace, PackLevelId::Base);
    out->level = &out->read;
  } else {
    out->level = &inMemory;
  }
  out->grid = std::make_unique<RadiusGrid>(out->level->points, gridCellM);
  return out;
}

std::size_t WorkspaceBase::memoryBytes() const {
  return read.points.capacity() * sizeof(Vec3f) + read.normals.capacity() * sizeof(Vec3f) +
         read.elements.capacity() * sizeof(std::uint32_t) + read.fpfh.capacity() +
         (grid ? grid->memoryBytes() : 0);
}

std::size_t WorkspaceBaseCache::heldBytes() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return heldBytesLocked();
}

std::size_t WorkspaceBaseCache::heldBytesLocked() const {
  std::size_t bytes = 0;
  for (const Entry& e : entries_) bytes += e.base->memoryBytes();
  return bytes;
}

std::shared_ptr<const WorkspaceBase> WorkspaceBaseCache::get(const Pack& pack, const PackFile* file,
                                                             std::size_t workspace,
                                                             float gridCellM) {
  const auto same = [&](const Entry& e) {
    return e.workspace == workspace && e.gridCellM == gridCellM;
  };
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    const auto it = std::find_if(entries_.begin(), entries_.end(), same);
    if (it != entries_.end()) {
      entries_.splice(entries_.begin(), entries_, it);
      return entries_.front().base;
    }
  }
  std::shared_ptr<const WorkspaceBase> base =
      loadWorkspaceBase(pack, file, workspace, gridCellM);  // outside the lock: it is slow
  const std::lock_guard<std::mutex> lock(mutex_);
  const auto it = std::find_if(entries_.begin(), entries_.end(), same);
  if (it != entries_.end()) return it->base;  // another thread read it meanwhile
  entries_.push_front({workspace, gridCellM, base});
  while (entries_.size() > 1 && heldBytesLocked() > budgetBytes_) entries_.pop_back();
  return base;
}

}  // namespace plumb
