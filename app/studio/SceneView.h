#pragma once
// The 3D view of Plumb Studio (VTK in a Qt widget): the model coloured by element type, one
// element highlighted, and an overlay of points (probes coloured by workspace, or captured
// points coloured by their deviation, with a colour legend). Picking an element emits its
// index. VTK stays behind this header.

#include <QImage>
#include <QWidget>
#include <array>
#include <memory>
#include <optional>
#include <vector>

#include "desktop/model/Model.h"

namespace plumb::studio {

class SceneView : public QWidget {
  Q_OBJECT
 public:
  /// The OpenGL surface format VTK needs; call before the QApplication is made.
  static void useVtkSurfaceFormat();
  /// The VTK version in use, for the About box.
  static QString vtkVersion();

  explicit SceneView(QWidget* parent = nullptr);
  ~SceneView() override;

  void showModel(std::shared_ptr<const Model> model);
  /// -1: none.
  void highlightElement(int element);
  void flyToElement(int element);
  /// Looks at a box (mesh frame: xmin, xmax, ymin, ymax, zmin, zmax) from above at an angle,
  /// the box filling the view.
  void frameBox(const std::array<double, 6>& box);
  /// Points in the model's mesh frame, one colour per workspace.
  void showProbes(const std::vector<Vec3f>& points, const std::vector<int>& workspace);
  /// The preparation's layout: the kept grid cells (lowest corners, edge `cellM`) as
  /// wireframe boxes, and the visible sight lines between probes (pairs of points), drawn
  /// with the probes (showProbes). Empty vectors clear them.
  void showLayout(const std::vector<Vec3f>& cellCorners, float cellM,
                  const std::vector<Vec3f>& sightLines);
  /// Points in the mesh frame, each with its colour (RGB).
  void showColouredPoints(const std::vector<Vec3f>& points,
                          const std::vector<std::array<unsigned char, 3>>& colours, float size);
  /// A calm colour per element type, as the model is drawn.
  static std::array<unsigned char, 3> typeColour(const std::string& type);
  /// Points in the mesh frame coloured by signed deviation, -range blue .. +range red.
  void showDeviations(const std::vector<Vec3f>& points, const std::vector<float>& signedM,
                      double rangeM);
  void clearOverlay();
  /// The headset's path (mesh frame) as a line.
  void showPath(const std::vector<Vec3f>& positions);
  /// One depth frame: the sensor's frustum (its eye and the far corners) and what it saw.
  void showFrame(const Vec3f& eye, const std::array<Vec3f, 4>& corners,
                 const std::vector<Vec3f>& points);
  /// Per element of the model: whether it is drawn (and pickable).
  void setElementVisibility(const std::vector<bool>& visible);
  /// A horizontal section: everything above `heightM` (mesh frame Z) is cut away; nothing:
  /// no section.
  void setSection(std::optional<double> heightM);
  /// A section box (mesh frame: xmin, xmax, ymin, ymax, zmin, zmax): everything outside is
  /// cut away; nothing: no box. It combines with the horizontal section.
  void setSectionBox(std::optional<std::array<double, 6>> box);
  /// The bounds of an element in the mesh frame (xmin, xmax, ...); nothing for none.
  std::optional<std::array<double, 6>> elementBounds(int element) const;
  /// The next two clicks on the model measure the distance between the points picked.
  void startMeasuring();
  /// The next click on the model picks where a QR marker goes (surfacePicked).
  void startPlacingMarker();
  /// QR markers: each code's square (corners in the mesh frame, its top-left first) outlined,
  /// with a stroke across its top-left corner and a pin out of its surface.
  void showMarkers(const std::vector<std::array<Vec3f, 4>>& squares);
  void resetCamera();
  /// What the view shows now, rendered offscreen at the widget's size.
  QImage snapshot();

 signals:
  void elementPicked(int element);
  /// A measurement ended: the straight distance between the two points, metres.
  void measured(double distanceM);
  /// A click after startPlacingMarker: the element and the point (mesh frame) picked.
  void surfacePicked(int element, const Vec3d& pointMesh);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 public:
  /// What a click at `pixel` (widget coordinates) does: pick an element, or a point of a
  /// measurement.
  void clickAt(const QPoint& pixel);

 private:
  void rebuildModel();
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace plumb::studio
