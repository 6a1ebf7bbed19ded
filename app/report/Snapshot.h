#pragma once
// Software rendering of review pictures: the model's triangles, flat-shaded with a z-buffer,
// one element highlighted, and the captured points coloured by their deviation. It needs no
// display and no GPU (reports render headless), and it draws exactly what a BCF viewpoint
// describes, so a snapshot matches its viewpoint.bcfv.

#include <QColor>
#include <QImage>
#include <QPainter>
#include <cstdint>
#include <limits>
#include <vector>

#include "desktop/model/Model.h"

namespace plumb {

struct SnapshotView {
  Vec3d eye = Vec3d::Zero();  ///< Mesh frame (BIM minus the model origin).
  Vec3d direction = Vec3d::UnitX();
  Vec3d up = Vec3d::UnitZ();
  double fieldOfViewDeg = 55;  ///< Vertical.
  /// When > 0, an orthographic view this many metres high instead of a perspective one.
  double orthographicHeightM = 0;
  int width = 800, height = 600;
};

struct SnapshotLayers {
  const TriangleMesh* mesh = nullptr;
  const std::vector<std::uint32_t>* triangleElement = nullptr;
  std::uint32_t highlight = std::numeric_limits<std::uint32_t>::max();
  const std::vector<Vec3f>* points = nullptr;  ///< Mesh frame.
  const std::vector<float>* deviationM = nullptr;
  double colourRangeM = 0.05;  ///< The colour scale runs from -range (blue) to +range (red).
  /// Geometry and points above this height are left out (plan views look under the ceiling).
  float clipAboveZ = std::numeric_limits<float>::infinity();
  int pointSizePx = 2;
};

QImage renderSnapshot(const SnapshotLayers& layers, const SnapshotView& view);

/// A view from `eye` toward `target` (up is Z unless looking nearly straight up or down).
SnapshotView lookAt(const Vec3d& eye, const Vec3d& target, double fieldOfViewDeg, int width,
                    int height);

}  // namespace plumb
