#pragma once
// A walk's frames fused, each placed by its own pose. Along a walk the headset's tracking
// drifts and jumps, so one T_bim_from_world cannot place the whole recording: each frame takes
// the pose its moment has (a walk registration's review pose, or the truth's), and the frames
// are fused in one frame of reference, the first placed frame's world, where each frame's
// points land as its own pose puts them on the model. Frames without a pose are left out.
//
// The fusion is ScanFusion's (closest sample per merge voxel), so memory follows the surface
// the walk saw, not its length.

#include <cstdint>
#include <functional>
#include <optional>

#include "headset/capture/RecordingReader.h"
#include "headset/capture/ScanFusion.h"
#include "headset/common/Progress.h"

namespace plumb {

/// The pose of frame `frame` (T_bim_from_world), or none when the frame is not to be used.
using FramePose = std::function<std::optional<Eigen::Matrix4d>(std::size_t frame)>;

struct PosedScan {
  /// Points and viewpoints in the reference world: the first placed frame's world.
  FusedScan fused;
  /// Places the reference world in the BIM frame (the first placed frame's pose).
  Eigen::Matrix4d T_bim_from_world = Eigen::Matrix4d::Identity();
  std::size_t framesPlaced = 0;
  std::size_t framesWithoutPose = 0;
};

/// Fuses every frame of `reader` that `pose` places. Reports "fusing the walk's frames" per
/// frame and throws Error(Cancelled) when `progress` is cancelled.
PosedScan fusePosed(const RecordingReader& reader, const FramePose& pose,
                    const FusionOptions& options = {}, const Progress& progress = {});

/// The same for frames [firstFrame, endFrame) only, without progress.
PosedScan fusePosed(const RecordingReader& reader, std::size_t firstFrame, std::size_t endFrame,
                    const FramePose& pose, const FusionOptions& options = {});

}  // namespace plumb
