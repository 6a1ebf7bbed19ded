#include "headset/capture/PosedFusion.h"

#include <algorithm>

namespace plumb {
namespace {

/// Fuses frames [first, end) of `reader` that `pose` places into `fusion`, counting in `out`.
void addPosedFrames(const RecordingReader& reader, std::size_t first, std::size_t end,
                    const FramePose& pose, ScanFusion& fusion, PosedScan& out,
                    const Progress* progress) {
  std::optional<Eigen::Matrix4d> worldFromBim;  // the reference world's, once a frame is placed
  for (std::size_t f = first; f < end; ++f) {
    if (progress)
      progress->update("fusing the walk's frames", double(f - first) / double(end - first));
    const std::optional<Eigen::Matrix4d> placed = pose(f);
    if (!placed) {
      ++out.framesWithoutPose;
      continue;
    }
    if (!worldFromBim) {
      out.T_bim_from_world = *placed;
      worldFromBim = placed->inverse();
    }
    DepthFrame frame = reader.frame(f);
    // The frame's world moved onto the reference world as the two poses put them on the model.
    frame.rig2world = *worldFromBim * *placed * frame.rig2world;
    fusion.addFrame(frame, reader.lut(), reader.rig2cam());
    ++out.framesPlaced;
  }
}

}  // namespace

PosedScan fusePosed(const RecordingReader& reader, const FramePose& pose,
                    const FusionOptions& options, const Progress& progress) {
  PosedScan out;
  ScanFusion fusion(options);
  addPosedFrames(reader, 0, reader.frameCount(), pose, fusion, out, &progress);
  progress.update("fusing the walk's frames", 1.0);
  out.fused = fusion.result();
  return out;
}

PosedScan fusePosed(const RecordingReader& reader, std::size_t firstFrame, std::size_t endFrame,
                    const FramePose& pose, const FusionOptions& options) {
  PosedScan out;
  ScanFusion fusion(options);
  addPosedFrames(reader, firstFrame, std::min(endFrame, reader.frameCount()), pose, fusion, out,
                 nullptr);
  out.fused = fusion.result();
  return out;
}

}  // namespace plumb
