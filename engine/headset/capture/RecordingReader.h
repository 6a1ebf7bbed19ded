#pragma once
// A StreamRecorder recording (layout in Recording.h) opened for reading frame by frame.
//
// Opening reads the small files (the ray table, the extrinsics, the poses) and lists the depth
// archive's entries by their headers alone; a frame's images are read when it is asked for. So
// memory follows the frame count by a few hundred bytes a frame, not by the images: an hour's
// walk at 5 fps holds about 5 MB, and an archive that declares gigabytes is never read whole.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "headset/capture/ByteSource.h"
#include "headset/capture/Recording.h"
#include "headset/capture/StreamRecorderTar.h"
#include "headset/common/Progress.h"

namespace plumb {

/// The four files of a recording held in memory (fuzzing, tests). Errors name them as files of
/// `folder`.
struct RecordingBytes {
  std::string_view lut, extrinsics, rig2world, depthTar;
  std::string folder = "recording";
};

class RecordingReader {
 public:
  /// Opens the recording folder `folder`. Throws Error as readRecording does for everything but
  /// a damaged image, which frame() reports when it reads it.
  explicit RecordingReader(const std::string& folder);
  /// The same from bytes held in memory; the caller keeps them alive as long as the reader.
  explicit RecordingReader(const RecordingBytes& bytes);
  ~RecordingReader();
  RecordingReader(RecordingReader&&) noexcept;
  RecordingReader& operator=(RecordingReader&&) noexcept;

  /// 320 x 288 unit rays, as Recording::lut.
  const std::vector<Eigen::Vector3f>& lut() const { return lut_; }
  /// Rig -> camera, as Recording::rig2cam.
  const Eigen::Matrix4d& rig2cam() const { return rig2cam_; }
  /// Frames with a depth image and a pose, in timestamp order.
  std::size_t frameCount() const { return frames_.size(); }
  /// Frame `frame`'s timestamp and pose, without reading its images. These and frame() throw
  /// Error(InvalidArgument) when `frame` is out of range.
  std::uint64_t timestamp(std::size_t frame) const;
  const Eigen::Matrix4d& rig2world(std::size_t frame) const;
  /// Reads frame `frame`'s images from the archive. Throws Error naming the archive and the
  /// entry for an image that is damaged, truncated or larger than a Long Throw image can be.
  DepthFrame frame(std::size_t frame) const;
  /// Frames left out because no pose has their timestamp, as Recording::skippedFrames.
  std::size_t skippedFrames() const { return skippedFrames_; }
  /// What opening tolerated, as Recording::warnings.
  const std::vector<std::string>& warnings() const { return warnings_; }
  /// Every frame read, in order: the whole recording in memory. Reports "reading depth frames"
  /// per frame through `progress` and throws Error(Cancelled) when it is cancelled.
  Recording readAll(const Progress& progress = {}) const;

 private:
  struct FrameIndex {
    std::uint64_t timestamp = 0;
    Eigen::Matrix4d rig2world;
    TarEntry depth;
    std::optional<TarEntry> activeBrightness;
  };
  void open(const ByteSource& lut, const ByteSource& extrinsics, const ByteSource& rig2world);
  const FrameIndex& indexOf(std::size_t frame) const;
  std::vector<std::uint16_t> readImage(const TarEntry& entry) const;

  std::unique_ptr<ByteSource> tar_;
  std::vector<Eigen::Vector3f> lut_;
  Eigen::Matrix4d rig2cam_ = Eigen::Matrix4d::Identity();
  std::vector<FrameIndex> frames_;
  std::size_t skippedFrames_ = 0;
  std::vector<std::string> warnings_;
};

}  // namespace plumb
