#include "headset/capture/ScanFusion.h"

#include <cmath>

#include <Eigen/Geometry>

namespace plumb {
namespace {

std::uint64_t voxelKey(const Vec3f& p, float inverse) {
  constexpr std::int64_t kBias = 1 << 20;
  const auto c = [&](float v) {
    return std::uint64_t(std::int64_t(std::floor(v * inverse)) + kBias) & 0x1FFFFF;
  };
  return (c(p.x()) << 42) | (c(p.y()) << 21) | c(p.z());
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
  const Vec3f forward = rotation.col(2);
  const double heading = std::atan2(-forward.x(), -forward.z()) * 180.0 / M_PI;
  const double wrapped = heading < 0 ? heading + 360.0 : heading;
  const double step = 360.0 / double(sectors_.size());
  std::size_t& sector =
      sectors_[std::size_t(std::fmod(wrapped + step / 2, 360.0) / step) % sectors_.size()];
  lastGazeHeadingDeg_ = wrapped;
  if (!voxelFromWorld_) {
    firstGazeHeadingDeg_ = wrapped;
    Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
    m.topLeftCorner<3, 3>() =
        Eigen::AngleAxisd(-wrapped * M_PI / 180.0, Eigen::Vector3d::UnitY()).toRotationMatrix();
    m.topRightCorner<3, 1>() = -(m.topLeftCorner<3, 3>() * cam2world.topRightCorner<3, 1>());
    voxelFromWorld_ = m;
  }
  // Voxel coordinates from the sensor's, in double where the world's magnitudes are: the
  // voxels do not move with the world origin, to float rounding near the headset.
  const Eigen::Matrix4d voxelFromCam = *voxelFromWorld_ * cam2world;
  const Eigen::Matrix3f keyRotation = voxelFromCam.topLeftCorner<3, 3>().cast<float>();
  const Vec3f keyOffset = voxelFromCam.topRightCorner<3, 1>().cast<float>();
  const float inverse = 1.0f / options_.mergeVoxelM;
  for (std::size_t i = 0; i < pixels; ++i) {
    const std::uint16_t mm = frame.depthMm[i];
    if (mm == 0) continue;
    const float range = float(mm) * 0.001f;
    if (range < options_.minRangeM || range > options_.maxRangeM) continue;
    if (options_.minAgreeingNeighbours > 0 && !agreesWithNeighbours(frame.depthMm, i)) continue;
    const Vec3f inCamera = range * lut[i];
    const Vec3f p = rotation * inCamera + sensor;
    ++sector;
    const std::uint64_t key = voxelKey(keyRotation * inCamera + keyOffset, inverse);
    const auto [it, inserted] = samples_.try_emplace(key, Sample{p, sensor, range});
    if (inserted) {
      order_.push_back(key);
    } else if (range < it->second.range) {
      it->second = Sample{p, sensor, range};
    }
  }
  ++frames_;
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
  out.points.reserve(order_.size());
  out.viewpoints.reserve(order_.size());
  for (std::uint64_t key : order_) {
    const Sample& s = samples_.at(key);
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
