#pragma once
// A StreamRecorder recording (layout in Recording.h) written frame by frame, as a headset or a
// walk simulator makes it: each frame's images go to the depth archive and its pose to the
// pose file as it comes, so memory holds one frame however long the recording is.
//
// Both files grow as temporaries beside their targets and are renamed in by finish(), with the
// ray table and the extrinsics: a reader never sees a half-written file, and a writer
// abandoned (destroyed before finish, or after an error) leaves the folder as it was.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "headset/capture/Recording.h"
#include "headset/capture/StreamRecorderTar.h"
#include "headset/common/AtomicFile.h"

namespace plumb {

class RecordingWriter {
 public:
  /// Creates `folder` when needed and opens the recording. Throws Error(InvalidArgument) for a
  /// ray table that is not 320 x 288 or extrinsics that are not finite, and Error(WriteFailed)
  /// naming the folder or file when it cannot be written.
  RecordingWriter(const std::string& folder, std::vector<Eigen::Vector3f> lut,
                  const Eigen::Matrix4d& rig2cam);
  ~RecordingWriter();
  RecordingWriter(const RecordingWriter&) = delete;
  RecordingWriter& operator=(const RecordingWriter&) = delete;

  /// Appends a frame. Throws Error(InvalidArgument) for an image that is not 320 x 288, a pose
  /// that is not finite, or a timestamp not after the last frame's; Error(WriteFailed) when
  /// writing fails (the recording is then abandoned).
  void add(const DepthFrame& frame);
  std::size_t frameCount() const { return frames_; }
  /// Bytes the depth archive holds so far.
  std::uint64_t archiveBytes() const { return tarFile_.size(); }
  /// Completes the archive and renames the four files in. Throws Error(InvalidArgument) for a
  /// recording without frames, Error(WriteFailed) when writing fails.
  void finish();

 private:
  std::string folder_;
  std::vector<Eigen::Vector3f> lut_;
  Eigen::Matrix4d rig2cam_;
  AtomicFileWriter tarFile_;
  AtomicFileWriter poseFile_;
  TarWriter tar_;
  std::size_t frames_ = 0;
  std::uint64_t lastTimestamp_ = 0;
};

}  // namespace plumb
