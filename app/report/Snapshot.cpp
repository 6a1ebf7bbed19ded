#include "report/Snapshot.h"

#include "report/ReviewPresentation.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace plumb {
namespace {

constexpr double kNearM = 0.05;
/// Points this far behind a surface still show: the review band, so that an element built
/// behind its design is drawn where it was found.
constexpr float kPointDepthSlackM = 0.16f;

struct Camera {
  Vec3d eye, right, up, forward;
  double focal = 1, halfW = 0, halfH = 0;
  bool ortho = false;
  double orthoScale = 1;  ///< Pixels per metre.

  explicit Camera(const SnapshotView& v) : eye(v.eye) {
    forward = v.direction.normalized();
    right = forward.cross(v.up).normalized();
    up = right.cross(forward);
    halfW = v.width * 0.5;
    halfH = v.height * 0.5;
    ortho = v.orthographicHeightM > 0;
    if (ortho) orthoScale = v.height / v.orthographicHeightM;
    focal = halfH / std::tan(v.fieldOfViewDeg * M_PI / 360.0);
  }
  Vec3d toCamera(const Vec3d& p) const {
    const Vec3d d = p - eye;
    return {d.dot(right), d.dot(up), d.dot(forward)};
  }
  /// Screen x, y and the depth along the view direction.
  Vec3d project(const Vec3d& c) const {
    if (ortho) return {halfW + c.x() * orthoScale, halfH - c.y() * orthoScale, c.z()};
    return {halfW + c.x() / c.z() * focal, halfH - c.y() / c.z() * focal, c.z()};
  }
};

struct DepthImage {
  int width, height;
  std::vector<float> depth;
  QImage image;
  DepthImage(int w, int h)
      : width(w),
        height(h),
        depth(std::size_t(w) * std::size_t(h), std::numeric_limits<float>::infinity()),
        image(w, h, QImage::Format_RGB32) {
    image.fill(QColor(246, 246, 244));
  }
};

void rasterize(DepthImage& target, const std::array<Vec3d, 3>& s, bool ortho, QRgb colour) {
  const double minX = std::max(0.0, std::floor(std::min({s[0].x(), s[1].x(), s[2].x()})));
  const double maxX =
      std::min(double(target.width - 1), std::ceil(std::max({s[0].x(), s[1].x(), s[2].x()})));
  const double minY = std::max(0.0, std::floor(std::min({s[0].y(), s[1].y(), s[2].y()})));
  const double maxY =
      std::min(double(target.height - 1), std::ceil(std::max({s[0].y(), s[1].y(), s[2].y()})));
  const double area =
      (s[1].x() - s[0].x()) * (s[2].y() - s[0].y()) - (s[2].x() - s[0].x()) * (s[1].y() - s[0].y());
  if (std::fabs(area) < 1e-12 || minX > maxX || minY > maxY) return;
  // Perspective-correct depth: 1/z is linear on screen.
  const std::array<double, 3> w = {ortho ? s[0].z() : 1.0 / s[0].z(),
                                   ortho ? s[1].z() : 1.0 / s[1].z(),
                                   ortho ? s[2].z() : 1.0 / s[2].z()};
  for (int y = int(minY); y <= int(maxY); ++y) {
    QRgb* row = reinterpret_cast<QRgb*>(target.image.scanLine(y));
    for (int x = int(minX); x <= int(maxX); ++x) {
      const double px = x + 0.5, py = y + 0.5;
      const double b0 =
          ((s[1].x() - px) * (s[2].y() - py) - (s[2].x() - px) * (s[1].y() - py)) / area;
      const double b1 =
          ((s[2].x() - px) * (s[0].y() - py) - (s[0].x() - px) * (s[2].y() - py)) / area;
      const double b2 = 1 - b0 - b1;
      if (b0 < 0 || b1 < 0 || b2 < 0) continue;
      const double interpolated = b0 * w[0] + b1 * w[1] + b2 * w[2];
      const float z = float(ortho ? interpolated : 1.0 / interpolated);
      float& d = target.depth[std::size_t(y) * std::size_t(target.width) + std::size_t(x)];
      if (z >= d) continue;
      d = z;
      row[x] = colour;
    }
  }
}

}  // namespace

SnapshotView lookAt(const Vec3d& eye, const Vec3d& target, double fieldOfViewDeg, int width,
                    int height) {
  SnapshotView v;
  v.eye = eye;
  v.direction = (target - eye).normalized();
  v.up = std::fabs(v.direction.z()) > 0.95 ? Vec3d::UnitY() : Vec3d::UnitZ();
  v.fieldOfViewDeg = fieldOfViewDeg;
  v.width = width;
  v.height = height;
  return v;
}

QImage renderSnapshot(const SnapshotLayers& layers, const SnapshotView& view) {
  const Camera camera(view);
  DepthImage target(view.width, view.height);
  if (layers.mesh != nullptr) {
    const TriangleMesh& mesh = *layers.mesh;
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
      const Triangle& tri = mesh.triangles[t];
      std::array<Vec3d, 3> world;
      bool above = true;
      for (int k = 0; k < 3; ++k) {
        world[std::size_t(k)] = mesh.vertices[tri[std::size_t(k)]].cast<double>();
        above = above && world[std::size_t(k)].z() > layers.clipAboveZ;
      }
      if (above) continue;
      const Vec3d normal = (world[1] - world[0]).cross(world[2] - world[0]).normalized();
      const double light = 0.35 + 0.6 * std::fabs(normal.dot(camera.forward));
      const bool highlighted = layers.triangleElement != nullptr &&
                               t < layers.triangleElement->size() &&
                               (*layers.triangleElement)[t] == layers.highlight;
      const QColor base = highlighted ? QColor(232, 120, 40) : QColor(205, 205, 200);
      const QRgb colour =
          qRgb(int(base.red() * light), int(base.green() * light), int(base.blue() * light));
      // Clip against the near plane (a polygon of up to four corners), then fan it.
      std::array<Vec3d, 3> c;
      for (int k = 0; k < 3; ++k) c[std::size_t(k)] = camera.toCamera(world[std::size_t(k)]);
      std::array<Vec3d, 4> polygon;  // a triangle cut by one plane keeps at most four corners
      std::size_t corners = 0;
      for (int k = 0; k < 3; ++k) {
        const Vec3d& a = c[std::size_t(k)];
        const Vec3d& b = c[std::size_t((k + 1) % 3)];
        const bool aIn = camera.ortho || a.z() >= kNearM, bIn = camera.ortho || b.z() >= kNearM;
        if (aIn) polygon[corners++] = a;
        if (aIn != bIn) polygon[corners++] = a + (b - a) * ((kNearM - a.z()) / (b.z() - a.z()));
      }
      for (std::size_t k = 1; k + 1 < corners; ++k)
        rasterize(target,
                  {camera.project(polygon[0]), camera.project(polygon[k]),
                   camera.project(polygon[k + 1])},
                  camera.ortho, colour);
    }
  }
  if (layers.points != nullptr) {
    const int size = std::max(1, layers.pointSizePx);
    for (std::size_t i = 0; i < layers.points->size(); ++i) {
      const Vec3f& p = (*layers.points)[i];
      if (p.z() > layers.clipAboveZ) continue;
      const Vec3d c = camera.toCamera(p.cast<double>());
      if (!camera.ortho && c.z() < kNearM) continue;
      const Vec3d s = camera.project(c);
      const int x0 = int(s.x()) - size / 2, y0 = int(s.y()) - size / 2;
      const double deviation = layers.deviationM != nullptr ? (*layers.deviationM)[i] : 0.0;
      const QRgb colour = deviationColour(deviation, layers.colourRangeM).rgb();
      for (int y = std::max(0, y0); y < std::min(view.height, y0 + size); ++y) {
        QRgb* row = reinterpret_cast<QRgb*>(target.image.scanLine(y));
        for (int x = std::max(0, x0); x < std::min(view.width, x0 + size); ++x) {
          float& d = target.depth[std::size_t(y) * std::size_t(view.width) + std::size_t(x)];
          if (float(c.z()) > d + kPointDepthSlackM) continue;
          d = std::min(d, float(c.z()));
          row[x] = colour;
        }
      }
    }
  }
  return target.image;
}

}  // namespace plumb
