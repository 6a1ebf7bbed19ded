#include "desktop/sim/PvRenderer.h"

#include "desktop/markers/MarkerDetector.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>

namespace plumb {
namespace {

constexpr float kPaperWhite = 225, kInk = 25, kBackground = 40;

struct PrintedMarker {
  Eigen::Matrix3d rotation;  ///< Code frame -> BIM.
  Vec3d corner;              ///< Its origin, BIM frame.
  double sizeM, moduleM;
  QrModules modules;
};

/// Grey level of the paper at code coordinates (x, y) in metres; negative when off the sheet.
float paperAt(const PrintedMarker& m, double x, double y) {
  const double quiet = 4 * m.moduleM;
  if (x < -quiet || y < -quiet || x > m.sizeM + quiet || y > m.sizeM + quiet) return -1;
  if (x < 0 || y < 0 || x >= m.sizeM || y >= m.sizeM) return kPaperWhite;
  const int column = std::min(m.modules.side - 1, int(x / m.moduleM));
  const int row = std::min(m.modules.side - 1, int(y / m.moduleM));
  return m.modules.at(row, column) ? kInk : kPaperWhite;
}

void blur(std::vector<float>& image, int width, int height, double sigma) {
  if (sigma <= 0) return;
  const int radius = int(std::ceil(3 * sigma));
  std::vector<float> kernel(std::size_t(2 * radius + 1));
  float sum = 0;
  for (int k = -radius; k <= radius; ++k)
    sum += kernel[std::size_t(k + radius)] = float(std::exp(-0.5 * k * k / (sigma * sigma)));
  for (float& k : kernel) k /= sum;
  std::vector<float> tmp(image.size());
  for (int pass = 0; pass < 2; ++pass) {
    const bool rows = pass == 0;
    tbb::parallel_for(0, height, [&](int y) {
      for (int x = 0; x < width; ++x) {
        float acc = 0;
        for (int k = -radius; k <= radius; ++k) {
          const int xx = rows ? std::clamp(x + k, 0, width - 1) : x;
          const int yy = rows ? y : std::clamp(y + k, 0, height - 1);
          acc += kernel[std::size_t(k + radius)] * image[std::size_t(yy * width + xx)];
        }
        tmp[std::size_t(y * width + x)] = acc;
      }
    });
    image.swap(tmp);
  }
}

}  // namespace

Eigen::Matrix4d pvCameraFacing(const PackMarker& marker, double distanceM, double angleDeg) {
  const Vec3d target = marker.centreBim();
  const Vec3d normal = -marker.T_bim_from_marker.block<3, 1>(0, 2);  // out of the wall
  const Vec3d away = Eigen::AngleAxisd(angleDeg * M_PI / 180, Vec3d::UnitZ()) * normal;
  const Vec3d eye = target + distanceM * away;
  const Vec3d forward = (target - eye).normalized();
  const Vec3d right = forward.cross(Vec3d::UnitZ()).normalized();
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<3, 1>(0, 0) = right;
  m.block<3, 1>(0, 1) = forward.cross(right);
  m.block<3, 1>(0, 2) = forward;
  m.topRightCorner<3, 1>() = eye;
  return m;
}

GreyImage renderPvFrame(const RayScene* scene, const Vec3d& origin,
                        const std::vector<PackMarker>& markers,
                        const Eigen::Matrix4d& T_bim_from_camera, const PvCamera& camera,
                        const PvRenderOptions& options) {
  std::vector<PrintedMarker> printed;
  for (const PackMarker& m : markers) {
    PrintedMarker p{m.T_bim_from_marker.topLeftCorner<3, 3>(),
                    m.T_bim_from_marker.topRightCorner<3, 1>(), m.sizeM, 0, encodeQr(m.id)};
    p.moduleM = m.sizeM / p.modules.side;
    printed.push_back(std::move(p));
  }
  const Eigen::Matrix3d toBim = T_bim_from_camera.topLeftCorner<3, 3>();
  const Vec3d eye = T_bim_from_camera.topRightCorner<3, 1>();
  const int w = camera.width, h = camera.height, s = std::max(1, options.supersample);
  const PinholeCamera& k = camera.intrinsics;
  std::vector<float> image(std::size_t(w) * std::size_t(h));
  tbb::parallel_for(tbb::blocked_range<int>(0, h, 4), [&](const tbb::blocked_range<int>& range) {
    for (int y = range.begin(); y != range.end(); ++y) {
      for (int x = 0; x < w; ++x) {
        float sum = 0;
        for (int sy = 0; sy < s; ++sy) {
          for (int sx = 0; sx < s; ++sx) {
            const double u = x + (sx + 0.5) / s, v = y + (sy + 0.5) / s;
            const Vec3d d = (toBim * Vec3d((u - k.cx) / k.fx, (v - k.cy) / k.fy, 1)).normalized();
            float grey = kBackground;
            double nearest = std::numeric_limits<double>::infinity();
            if (scene) {
              const RayHit hit = scene->intersect((eye - origin).cast<float>(), d.cast<float>());
              if (hit.hit()) {
                nearest = hit.distance;
                // Diffuse walls, lit from the viewer's side, a little texture by surface.
                grey = 70 + 110 * std::abs(hit.normal.cast<double>().dot(d));
              }
            }
            for (const PrintedMarker& m : printed) {
              const Vec3d n = m.rotation.col(2);  // into the wall
              const double facing = d.dot(n);
              if (facing <= 1e-6) continue;  // seen from behind
              const double t = (m.corner - eye).dot(n) / facing;
              if (!(t > 0) || t > nearest + 0.01) continue;  // behind something else
              const Vec3d local = m.rotation.transpose() * (eye + t * d - m.corner);
              const float paper = paperAt(m, local.x(), local.y());
              if (paper < 0) continue;
              grey = paper * float(0.55 + 0.45 * facing);  // paper lit like its wall
              nearest = t;
            }
            sum += grey;
          }
        }
        image[std::size_t(y * w + x)] = sum / float(s * s);
      }
    }
  });
  blur(image, w, h, options.blurSigmaPx);
  std::mt19937_64 rng(options.seed);
  std::normal_distribution<float> noise(0, float(options.noiseGrey));
  GreyImage out;
  out.width = w;
  out.height = h;
  out.pixels.resize(image.size());
  for (std::size_t i = 0; i < image.size(); ++i)
    out.pixels[i] = std::uint8_t(std::clamp(std::lround(image[i] + noise(rng)), 0l, 255l));
  return out;
}

MarkerSighting sightMarker(const RayScene* scene, const Vec3d& origin,
                           const std::vector<PackMarker>& markers, const PackMarker& looked,
                           const Eigen::Matrix4d& T_bim_from_world, double distanceM,
                           double angleDeg, const PvCamera& camera,
                           const PvRenderOptions& options) {
  MarkerSighting out;
  const Eigen::Matrix4d T_bim_from_camera = pvCameraFacing(looked, distanceM, angleDeg);
  out.T_world_from_camera = T_bim_from_world.inverse() * T_bim_from_camera;
  if (scene) {
    const Vec3d eye = T_bim_from_camera.topRightCorner<3, 1>();
    const Vec3d toCode = looked.centreBim() - eye;
    const RayHit hit =
        scene->intersect((eye - origin).cast<float>(), toCode.normalized().cast<float>());
    out.inSight = !hit.hit() || hit.distance > toCode.norm() - 0.02;
  }
  out.frame = renderPvFrame(scene, origin, markers, T_bim_from_camera, camera, options);
  out.detections = detectMarkers(out.frame, camera.intrinsics, out.T_world_from_camera, markers);
  return out;
}

}  // namespace plumb
