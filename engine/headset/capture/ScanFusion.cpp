#include "headset/capture/ScanFusion.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "headset/common/WorkCount.h"

namespace plumb {
namespace {

std::uint64_t voxelKey(const Vec3f& p, float inverse) {
  constexpr std::int64_t kBias = 1 << 20;
  const auto c = [&](float v) {
    return std::uint64_t(std::int64_t(std::floor(v * inverse)) + kBias) & 0x1FFFFF;
  };
  return (c(p.x()) << 42) | (c(p.y()) << 21) | c(p.z());
}

/// Where a brick's probe starts (before the table's mask): its key's bits mixed, so that bricks
/// along any axis spread over the table.
std::uint64_t slotOf(std::uint64_t key) {
  key ^= key >> 33;
  key *= 0xFF51AFD7ED558CCDull;
  return key ^ (key >> 33);
}

/// The brick of 8 x 8 x 8 voxels that holds voxel `key`, and the voxel's place in it.
std::uint64_t brickOf(std::uint64_t key) {
  constexpr std::uint64_t kHigh = 0x1FFFF8;  // a coordinate's 21 bits but the lowest 3
  return key & ((kHigh << 42) | (kHigh << 21) | kHigh);
}
std::size_t voxelInBrick(std::uint64_t key) {
  return std::size_t(((key >> 42) & 7) << 6 | ((key >> 21) & 7) << 3 | (key & 7));
}

}  // namespace

std::vector<double> FusedScan::missingHeadingsDeg(std::size_t minPoints) const {
  std::vector<double> out;
  const double step = pointsPerSector.empty() ? 0.0 : 360.0 / double(pointsPerSector.size());
  for (std::size_t s = 0; s < pointsPerSector.size(); ++s)
    if (pointsPerSector[s] < minPoints) out.push_back(double(s) * step);
  return out;
}

ScanFusion::ScanFusion(const FusionOptions& options)
    : options_(options), sectors_(std::size_t(std::max(1, options.headingSectors)), 0) {}

void ScanFusion::addFrame(const DepthFrame& frame, const std::vector<Eigen::Vector3f>& lut,
                          const Eigen::Matrix4d& rig2cam) {
  const std::size_t pixels = std::size_t(kLongThrowWidth) * kLongThrowHeight;
  if (frame.depthMm.size() != pixels || lut.size() != pixels) return;
  const Eigen::Matrix4d cam2world = frame.rig2world * rig2cam.inverse();
  const Eigen::Matrix3f rotation = cam2world.topLeftCorner<3, 3>().cast<float>();
  const Vec3f sensor = cam2world.topRightCorner<3, 1>().cast<float>();
  // Gaze heading: the camera's forward axis about world +Y, 0 along -Z.
  const double wrapped = headingOf(rotation.col(2));
  std::size_t& sector = sectors_[sectorOf(wrapped)];
  lastGazeHeadingDeg_ = wrapped;
  if (!voxelFromWorld_) anchorVoxels(wrapped, cam2world.topRightCorner<3, 1>());
  // Voxel coordinates from the sensor's, in double where the world's magnitudes are: the
  // voxels do not move with the world origin, to float rounding near the headset.
  const Eigen::Matrix4d voxelFromCam = *voxelFromWorld_ * cam2world;
  const Eigen::Matrix3f keyRotation = voxelFromCam.topLeftCorner<3, 3>().cast<float>();
  const Vec3f keyOffset = voxelFromCam.topRightCorner<3, 1>().cast<float>();
  const float inverse = 1.0f / options_.mergeVoxelM;
  std::uint64_t fused = 0;
  for (std::size_t i = 0; i < pixels; ++i) {
    const std::uint16_t mm = frame.depthMm[i];
    if (mm == 0) continue;
    const float range = float(mm) * 0.001f;
    if (range < options_.minRangeM || range > options_.maxRangeM) continue;
    if (options_.minAgreeingNeighbours > 0 && !agreesWithNeighbours(frame.depthMm, i)) continue;
    const Vec3f inCamera = range * lut[i];
    const Vec3f p = rotation * inCamera + sensor;
    ++sector;
    ++fused;
    keep(voxelKey(keyRotation * inCamera + keyOffset, inverse), Sample{p, sensor, range});
  }
  ++frames_;
  countWork(Work::FusedPixels, fused);
}

double ScanFusion::headingOf(const Vec3f& direction) {
  // About world +Y, 0 along -Z, in [0, 360).
  const double heading = std::atan2(-direction.x(), -direction.z()) * 180.0 / M_PI;
  return heading < 0 ? heading + 360.0 : heading;
}

std::size_t ScanFusion::sectorOf(double headingDeg) const {
  const double step = 360.0 / double(sectors_.size());
  return std::size_t(std::fmod(headingDeg + step / 2, 360.0) / step) % sectors_.size();
}

void ScanFusion::anchorVoxels(double headingDeg, const Vec3d& position) {
  firstGazeHeadingDeg_ = headingDeg;
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.topLeftCorner<3, 3>() =
      Eigen::AngleAxisd(-headingDeg * M_PI / 180.0, Eigen::Vector3d::UnitY()).toRotationMatrix();
  m.topRightCorner<3, 1>() = -(m.topLeftCorner<3, 3>() * position);
  voxelFromWorld_ = m;
}

void ScanFusion::addPoints(const Vec3f* points, const Vec3f* viewpoints, std::size_t count) {
  if (count == 0) return;
  // The view's gaze: the mean of its sight lines, levelled.
  Vec3f gaze = Vec3f::Zero();
  for (std::size_t i = 0; i < count; ++i) {
    const Vec3f sight = points[i] - viewpoints[i];
    const float range = sight.norm();
    if (range >= options_.minRangeM && range <= options_.maxRangeM) gaze += sight / range;
  }
  gaze.y() = 0;
  // Seen all round (a whole room's mesh) or straight down, the view has no heading of its own:
  // any anchors the voxels.
  const double gazeDeg = gaze.squaredNorm() > 1e-12f ? headingOf(gaze) : 0.0;
  lastGazeHeadingDeg_ = gazeDeg;
  if (!voxelFromWorld_) anchorVoxels(gazeDeg, viewpoints[0].cast<double>());
  const Eigen::Matrix3f keyRotation = voxelFromWorld_->topLeftCorner<3, 3>().cast<float>();
  const Vec3f keyOffset = voxelFromWorld_->topRightCorner<3, 1>().cast<float>();
  const float inverse = 1.0f / options_.mergeVoxelM;
  std::uint64_t fused = 0;
  for (std::size_t i = 0; i < count; ++i) {
    const Vec3f sight = points[i] - viewpoints[i];
    const float range = sight.norm();
    if (range < options_.minRangeM || range > options_.maxRangeM) continue;
    ++sectors_[sectorOf(headingOf(sight))];
    ++fused;
    keep(voxelKey(keyRotation * points[i] + keyOffset, inverse),
         Sample{points[i], viewpoints[i], range});
  }
  ++frames_;
  countWork(Work::FusedPixels, fused);
}

void ScanFusion::keep(std::uint64_t key, const Sample& sample) {
  // Neighbouring pixels mostly fall in the brick of the pixel before: no probe for them.
  const std::uint64_t brick = brickOf(key);
  if (brick != lastBrick_) {
    lastBlock_ = blockOf(brick);
    lastBrick_ = brick;
  }
  std::uint32_t& index = blocks_[lastBlock_ + voxelInBrick(key)];
  if (index == kNoSample) {
    index = std::uint32_t(samples_.size());
    samples_.push_back(sample);
  } else if (sample.range < samples_[index].range) {
    samples_[index] = sample;
  }
}

std::size_t ScanFusion::blockOf(std::uint64_t brick) {
  if (2 * (brickCount_ + 1) > bricks_.size()) growBricks();
  const std::size_t mask = bricks_.size() - 1;
  for (std::uint64_t h = slotOf(brick);; ++h) {
    Brick& b = bricks_[h & mask];
    if (b.key == brick) return b.block;
    if (b.key == kEmpty) {
      b = Brick{brick, blocks_.size()};
      ++brickCount_;
      blocks_.resize(blocks_.size() + kBrickVoxels, kNoSample);
      return b.block;
    }
  }
}

void ScanFusion::growBricks() {
  std::vector<Brick> old(std::max<std::size_t>(1024, 2 * bricks_.size()));
  old.swap(bricks_);
  const std::size_t mask = bricks_.size() - 1;
  for (const Brick& b : old) {
    if (b.key == kEmpty) continue;
    std::uint64_t h = slotOf(b.key);
    while (bricks_[h & mask].key != kEmpty) ++h;
    bricks_[h & mask] = b;
  }
}

bool ScanFusion::agreesWithNeighbours(const std::vector<std::uint16_t>& depthMm,
                                      std::size_t i) const {
  const int x = int(i % kLongThrowWidth), y = int(i / kLongThrowWidth);
  const auto range = float(depthMm[i]);
  const float tolerance = 1000.0f * options_.agreeM + options_.agreeShare * range;
  int agreeing = 0;
  for (int dy = -1; dy <= 1; ++dy) {
    for (int dx = -1; dx <= 1; ++dx) {
      const int nx = x + dx, ny = y + dy;
      if ((dx == 0 && dy == 0) || nx < 0 || ny < 0 || nx >= kLongThrowWidth ||
          ny >= kLongThrowHeight)
        continue;
      const std::uint16_t n = depthMm[std::size_t(ny) * kLongThrowWidth + std::size_t(nx)];
      if (n != 0 && std::fabs(float(n) - range) <= tolerance) ++agreeing;
    }
  }
  return agreeing >= options_.minAgreeingNeighbours;
}

FusedScan ScanFusion::coverage() const {
  FusedScan out;
  out.framesUsed = frames_;
  out.pointsPerSector = sectors_;
  out.firstGazeHeadingDeg = firstGazeHeadingDeg_;
  out.lastGazeHeadingDeg = lastGazeHeadingDeg_;
  return out;
}

FusedScan ScanFusion::result() const {
  FusedScan out = coverage();
  out.points.reserve(samples_.size());
  out.viewpoints.reserve(samples_.size());
  for (const Sample& s : samples_) {
    out.points.push_back(s.point);
    out.viewpoints.push_back(s.viewpoint);
  }
  return out;
}

FusedScan fuseRecording(const Recording& recording, const FusionOptions& options) {
  ScanFusion fusion(options);
  for (const DepthFrame& frame : recording.frames)
    fusion.addFrame(frame, recording.lut, recording.rig2cam);
  return fusion.result();
}

FusedScan fuseRecording(const RecordingReader& reader, const FusionOptions& options,
                        const Progress& progress) {
  ScanFusion fusion(options);
  const std::size_t frames = reader.frameCount();
  for (std::size_t i = 0; i < frames; ++i) {
    progress.update("fusing depth frames", double(i) / double(frames));
    fusion.addFrame(reader.frame(i), reader.lut(), reader.rig2cam());
  }
  progress.update("fusing depth frames", 1.0);
  return fusion.result();
}

}  // namespace plumb
