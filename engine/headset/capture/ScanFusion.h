#pragma once
// Fusing a depth sweep into one cloud in the headset's world frame (METHOD.md section 2).
//
// Each frame's valid pixels become points p_world = cam2world * (range * ray), kept when the
// range lies within [minRangeM, maxRangeM] (3.5 m by default: farther Long Throw samples are not
// reliable on site). Points are merged on a fine voxel grid as they arrive, keeping per voxel
// the sample seen from closest, so memory follows the scanned surface, not the frame count.
// Flying pixels (mixed returns across depth edges) are dropped first. Coverage counts the points
// per heading sector of the gaze, so that the user can be told which directions still need
// scanning.

#include <cstdint>
#include <optional>
#include <vector>

#include "headset/capture/Recording.h"
#include "headset/capture/RecordingReader.h"
#include "headset/common/Progress.h"
#include "headset/geometry/PointCloud.h"

namespace plumb {

struct FusionOptions {
  float minRangeM = 0.25f;
  float maxRangeM = 3.5f;
  float mergeVoxelM = 0.0375f;  ///< Half the base voxel.
  /// Flying-pixel filter: a pixel is kept only when at least `minAgreeingNeighbours` of its 8
  /// neighbours have a range within agreeM + agreeShare x range of its own. Pixels blended
  /// across a depth edge agree with neither side. 0 turns the filter off.
  int minAgreeingNeighbours = 3;
  float agreeM = 0.02f;
  float agreeShare = 0.01f;
  int headingSectors = 12;             ///< 30-degree sectors.
  std::size_t sectorMinPoints = 2000;  ///< A sector with fewer points still needs scanning.
};

struct FusedScan {
  std::vector<Vec3f> points;      ///< World frame.
  std::vector<Vec3f> viewpoints;  ///< Sensor position that saw each point, world frame.
  std::size_t framesUsed = 0;
  std::vector<std::size_t> pointsPerSector;  ///< By gaze heading, sector 0 centred on world -Z.
  /// The first frame's gaze heading (degrees, about world +Y from -Z). With the first frame's
  /// position, it anchors the merge voxels, so that the fused points do not depend on where
  /// the world origin is (where the app started).
  double firstGazeHeadingDeg = 0;
  double lastGazeHeadingDeg = 0;  ///< The last frame's, where the wearer looks now.
  /// Headings (degrees, about world +Y from -Z) of the sectors that still need scanning.
  std::vector<double> missingHeadingsDeg(std::size_t minPoints) const;
};

class ScanFusion {
 public:
  explicit ScanFusion(const FusionOptions& options = {});
  /// `lut` and `rig2cam` as in Recording.
  void addFrame(const DepthFrame& frame, const std::vector<Eigen::Vector3f>& lut,
                const Eigen::Matrix4d& rig2cam);
  /// One view of points already in the world frame, each with the sensor position that saw it
  /// (a device's own depth points, a scene mesh sampled along its sensor path): merged on the
  /// same voxels, kept within the range gate, the view's heading counted as a frame's.
  void addPoints(const Vec3f* points, const Vec3f* viewpoints, std::size_t count);
  FusedScan result() const;
  /// The result without its points: the frames, the points per heading sector and the gazes.
  /// Cheap, for telling the wearer while sweeping what is still missing.
  FusedScan coverage() const;
  std::size_t pointCount() const { return samples_.size(); }

 private:
  struct Sample {
    Vec3f point;
    Vec3f viewpoint;
    float range;
  };
  /// A brick of 8 x 8 x 8 voxels in the table: its key and its block's first index.
  struct Brick {
    std::uint64_t key = kEmpty;
    std::size_t block = 0;
  };
  static constexpr std::uint64_t kEmpty = ~std::uint64_t(0);
  static constexpr std::uint32_t kNoSample = ~std::uint32_t(0);
  static constexpr std::size_t kBrickVoxels = 512;

  static double headingOf(const Vec3f& direction);
  std::size_t sectorOf(double headingDeg) const;
  /// Fixes the merge voxels' frame at the first view: its heading and sensor position.
  void anchorVoxels(double headingDeg, const Vec3d& position);
  bool agreesWithNeighbours(const std::vector<std::uint16_t>& depthMm, std::size_t i) const;
  /// Keeps `sample` in voxel `key`: a new voxel's, or the voxel's when seen from closer.
  void keep(std::uint64_t key, const Sample& sample);
  /// The first index of `brick`'s block in blocks_, made when the brick is new.
  std::size_t blockOf(std::uint64_t brick);
  void growBricks();  ///< Doubles the brick table.

  FusionOptions options_;
  // The voxels seen, by brick: nearby pixels fall in nearby voxels, so the samples they update
  // are found in a block already in cache, not by a probe each into a table of every voxel.
  std::vector<Sample> samples_;  ///< One per voxel, in first-seen order (determinism).
  std::vector<Brick> bricks_;    ///< Open addressing, at most half full, a power of two.
  std::size_t brickCount_ = 0;
  std::vector<std::uint32_t> blocks_;  ///< kBrickVoxels per brick: each voxel's sample.
  std::uint64_t lastBrick_ = kEmpty;   ///< The brick kept in last, and its block.
  std::size_t lastBlock_ = 0;
  std::vector<std::size_t> sectors_;
  std::size_t frames_ = 0;
  /// The merge voxels' frame: the first frame's sensor position and gaze heading, levelled.
  std::optional<Eigen::Matrix4d> voxelFromWorld_;
  double firstGazeHeadingDeg_ = 0, lastGazeHeadingDeg_ = 0;
};

/// Fuses every frame of `recording`.
FusedScan fuseRecording(const Recording& recording, const FusionOptions& options = {});
/// Fuses every frame of `reader`, reading one frame at a time, so that memory follows the
/// scanned surface and not the recording's length. Reports "fusing depth frames" per frame and
/// throws Error(Cancelled) when `progress` is cancelled.
FusedScan fuseRecording(const RecordingReader& reader, const FusionOptions& options = {},
                        const Progress& progress = {});

}  // namespace plumb
