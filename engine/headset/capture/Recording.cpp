#include "headset/capture/Recording.h"

#include <Eigen/LU>

#include "headset/capture/RecordingReader.h"
#include "headset/common/Error.h"

namespace plumb {

Eigen::Matrix4d Recording::cameraToWorld(std::size_t frame) const {
  if (frame >= frames.size())
    throw Error(ErrorCode::InvalidArgument, {},
                "frame " + std::to_string(frame) + " of a recording with " +
                    std::to_string(frames.size()) + " frames");
  return frames[frame].rig2world * rig2cam.inverse();
}

Recording readRecording(const std::string& folder, const Progress& progress) {
  progress.throwIfCancelled();
  return RecordingReader(folder).readAll(progress);
}

}  // namespace plumb
