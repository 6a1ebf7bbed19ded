#include "studio/SceneView.h"

#include <QVTKOpenGLNativeWidget.h>
#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCellPicker.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkImageData.h>
#include <vtkLookupTable.h>
#include <vtkPlane.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkSmartPointer.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>
#include <vtkVersion.h>
#include <vtkVertexGlyphFilter.h>
#include <vtkWindowToImageFilter.h>
#include <QMouseEvent>
#include <QSurfaceFormat>
#include <QTimer>
#include <QVBoxLayout>

#include <cmath>
#include <cstring>
#include <functional>

#include "report/ReviewPresentation.h"

namespace plumb::studio {
namespace {

template <typename T>
using Ptr = vtkSmartPointer<T>;

}  // namespace

// A calm colour per element type (walls light, slabs darker, openings warm).
std::array<unsigned char, 3> SceneView::typeColour(const std::string& type) {
  if (type.find("Wall") != std::string::npos) return {215, 215, 210};
  if (type.find("Slab") != std::string::npos || type.find("Floor") != std::string::npos)
    return {170, 170, 165};
  if (type.find("Door") != std::string::npos) return {181, 140, 100};
  if (type.find("Window") != std::string::npos) return {150, 190, 215};
  if (type.find("Column") != std::string::npos || type.find("Beam") != std::string::npos)
    return {190, 180, 160};
  const std::size_t h = std::hash<std::string>{}(type);
  return {static_cast<unsigned char>(150 + h % 80), static_cast<unsigned char>(150 + (h >> 8) % 80),
          static_cast<unsigned char>(150 + (h >> 16) % 80)};
}

namespace {

std::array<unsigned char, 3> workspaceColour(int workspace) {
  if (workspace < 0) return {90, 90, 90};
  // Golden-angle hues: neighbours differ.
  const QColor c = QColor::fromHsvF(std::fmod(0.618034 * workspace, 1.0), 0.75, 0.95);
  return {static_cast<unsigned char>(c.red()), static_cast<unsigned char>(c.green()),
          static_cast<unsigned char>(c.blue())};
}

Ptr<vtkPolyData> pointCloud(
    const std::vector<Vec3f>& points,
    const std::function<std::array<unsigned char, 3>(std::size_t)>& colour) {
  auto vertices = Ptr<vtkPoints>::New();
  vertices->SetDataTypeToFloat();
  vertices->SetNumberOfPoints(vtkIdType(points.size()));
  auto colours = Ptr<vtkUnsignedCharArray>::New();
  colours->SetNumberOfComponents(3);
  colours->SetNumberOfTuples(vtkIdType(points.size()));
  for (std::size_t i = 0; i < points.size(); ++i) {
    vertices->SetPoint(vtkIdType(i), points[i].x(), points[i].y(), points[i].z());
    const auto c = colour(i);
    colours->SetTypedTuple(vtkIdType(i), c.data());
  }
  auto cloud = Ptr<vtkPolyData>::New();
  cloud->SetPoints(vertices);
  auto glyphs = Ptr<vtkVertexGlyphFilter>::New();
  glyphs->SetInputData(cloud);
  glyphs->Update();
  Ptr<vtkPolyData> out = glyphs->GetOutput();
  out->GetPointData()->SetScalars(colours);
  return out;
}

// Lines through consecutive points of `chain` (or one segment per pair when `pairs`).
Ptr<vtkPolyData> lines(const std::vector<Vec3f>& points, bool pairs) {
  auto vertices = Ptr<vtkPoints>::New();
  for (const Vec3f& p : points) vertices->InsertNextPoint(p.x(), p.y(), p.z());
  auto cells = Ptr<vtkCellArray>::New();
  for (std::size_t i = 0; i + 1 < points.size(); i += pairs ? 2 : 1) {
    const vtkIdType ids[2] = {vtkIdType(i), vtkIdType(i + 1)};
    cells->InsertNextCell(2, ids);
  }
  auto poly = Ptr<vtkPolyData>::New();
  poly->SetPoints(vertices);
  poly->SetLines(cells);
  return poly;
}

}  // namespace

struct SceneView::Impl {
  QVTKOpenGLNativeWidget* widget = nullptr;
  Ptr<vtkGenericOpenGLRenderWindow> window = Ptr<vtkGenericOpenGLRenderWindow>::New();
  Ptr<vtkRenderer> renderer = Ptr<vtkRenderer>::New();
  Ptr<vtkActor> modelActor, highlightActor, overlayActor;
  Ptr<vtkScalarBarActor> legend;
  std::shared_ptr<const Model> model;
  QPoint pressedAt;
  std::vector<bool> visible;              ///< Per element; empty: all.
  std::vector<std::size_t> cellTriangle;  ///< The model actor's cells -> mesh triangles.
  std::optional<double> section;
  std::optional<std::array<double, 6>> sectionBox;
  Ptr<vtkActor> cellsActor, linksActor, markersActor;
  bool placingMarker = false;
  bool measuring = false;
  std::vector<Vec3d> measurePoints;
  Ptr<vtkActor> measureActor, pathActor, frustumActor, frameActor;

  void replace(Ptr<vtkActor>& slot, Ptr<vtkPolyData> data, const std::array<double, 3>& colour,
               float width) {
    if (slot) renderer->RemoveActor(slot);
    slot = nullptr;
    if (!data) return;
    auto mapper = Ptr<vtkPolyDataMapper>::New();
    mapper->SetInputData(data);
    mapper->ScalarVisibilityOff();
    slot = Ptr<vtkActor>::New();
    slot->SetMapper(mapper);
    slot->GetProperty()->SetColor(colour[0], colour[1], colour[2]);
    slot->GetProperty()->SetLineWidth(width);
    slot->GetProperty()->SetPointSize(width);
    renderer->AddActor(slot);
  }

  bool renderPending = false;
  // Renders once the current event has been handled: the several changes one action makes
  // (a new overlay, no highlight, a path) cost one frame, not one each.
  void render() {
    if (renderPending) return;
    renderPending = true;
    QTimer::singleShot(0, widget, [this] {
      renderPending = false;
      window->Render();
    });
  }

  Ptr<vtkPolyData> elementMesh(int element, bool onlyElement) const {
    const TriangleMesh& mesh = model->mesh;
    auto points = Ptr<vtkPoints>::New();
    points->SetDataTypeToFloat();
    points->SetNumberOfPoints(vtkIdType(mesh.vertices.size()));
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i)
      points->SetPoint(vtkIdType(i), mesh.vertices[i].x(), mesh.vertices[i].y(),
                       mesh.vertices[i].z());
    auto triangles = Ptr<vtkCellArray>::New();
    auto colours = Ptr<vtkUnsignedCharArray>::New();
    colours->SetNumberOfComponents(3);
    std::vector<std::size_t>* cells =
        onlyElement ? nullptr : &const_cast<Impl*>(this)->cellTriangle;
    if (cells) cells->clear();
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
      const std::uint32_t e = model->triangleElement[t];
      if (onlyElement && int(e) != element) continue;
      if (!onlyElement && e < visible.size() && !visible[e]) continue;
      if (cells) cells->push_back(t);
      const vtkIdType ids[3] = {mesh.triangles[t][0], mesh.triangles[t][1], mesh.triangles[t][2]};
      triangles->InsertNextCell(3, ids);
      const auto c = e < model->elements.size() ? SceneView::typeColour(model->elements[e].type)
                                                : std::array<unsigned char, 3>{200, 200, 200};
      colours->InsertNextTypedTuple(c.data());
    }
    auto poly = Ptr<vtkPolyData>::New();
    poly->SetPoints(points);
    poly->SetPolys(triangles);
    if (!onlyElement) poly->GetCellData()->SetScalars(colours);
    return poly;
  }

  void clip(vtkActor* actor) const {
    if (!actor) return;
    vtkMapper* mapper = actor->GetMapper();
    mapper->RemoveAllClippingPlanes();
    const auto keep = [&](double x, double y, double z, double nx, double ny, double nz) {
      auto plane = Ptr<vtkPlane>::New();
      plane->SetOrigin(x, y, z);
      plane->SetNormal(nx, ny, nz);  // keeps the side the normal points to
      mapper->AddClippingPlane(plane);
    };
    if (section) keep(0, 0, *section, 0, 0, -1);  // what lies below the height
    if (sectionBox) {
      const std::array<double, 6>& b = *sectionBox;
      keep(b[0], 0, 0, 1, 0, 0);
      keep(b[1], 0, 0, -1, 0, 0);
      keep(0, b[2], 0, 0, 1, 0);
      keep(0, b[3], 0, 0, -1, 0);
      keep(0, 0, b[4], 0, 0, 1);
      keep(0, 0, b[5], 0, 0, -1);
    }
  }

  void clipAll() {
    for (vtkActor* actor : {modelActor.Get(), overlayActor.Get(), highlightActor.Get(),
                            cellsActor.Get(), linksActor.Get(), markersActor.Get()})
      clip(actor);
    render();
  }

  void setOverlay(Ptr<vtkPolyData> cloud, float pointSize) {
    if (overlayActor) renderer->RemoveActor(overlayActor);
    overlayActor = nullptr;
    if (!cloud) return;
    auto mapper = Ptr<vtkPolyDataMapper>::New();
    mapper->SetInputData(cloud);
    overlayActor = Ptr<vtkActor>::New();
    overlayActor->SetMapper(mapper);
    overlayActor->GetProperty()->SetPointSize(pointSize);
    clip(overlayActor);
    renderer->AddActor(overlayActor);
  }

  std::array<double, 6> elementBounds(int element) const {
    std::array<double, 6> b = {1e30, -1e30, 1e30, -1e30, 1e30, -1e30};
    for (std::size_t t = 0; t < model->mesh.triangles.size(); ++t) {
      if (int(model->triangleElement[t]) != element) continue;
      for (std::uint32_t v : model->mesh.triangles[t])
        for (int k = 0; k < 3; ++k) {
          b[std::size_t(2 * k)] =
              std::min(b[std::size_t(2 * k)], double(model->mesh.vertices[v][k]));
          b[std::size_t(2 * k + 1)] =
              std::max(b[std::size_t(2 * k + 1)], double(model->mesh.vertices[v][k]));
        }
    }
    return b;
  }
};

QString SceneView::vtkVersion() {
  return QString::fromLatin1(vtkVersion::GetVTKVersion());
}

void SceneView::useVtkSurfaceFormat() {
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
}

SceneView::SceneView(QWidget* parent) : QWidget(parent), impl_(std::make_unique<Impl>()) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  impl_->widget = new QVTKOpenGLNativeWidget(this);
  impl_->widget->setRenderWindow(impl_->window);
  impl_->window->AddRenderer(impl_->renderer);
  impl_->renderer->SetBackground(0.17, 0.19, 0.22);
  impl_->renderer->SetBackground2(0.32, 0.35, 0.40);
  impl_->renderer->GradientBackgroundOn();
  impl_->widget->installEventFilter(this);
  layout->addWidget(impl_->widget);
  setMinimumSize(320, 240);
}

SceneView::~SceneView() = default;

void SceneView::showModel(std::shared_ptr<const Model> model) {
  impl_->model = std::move(model);
  for (Ptr<vtkActor>* slot : {&impl_->pathActor, &impl_->frustumActor, &impl_->frameActor,
                              &impl_->cellsActor, &impl_->linksActor, &impl_->markersActor})
    impl_->replace(*slot, nullptr, {}, 1);
  impl_->visible.clear();
  highlightElement(-1);
  clearOverlay();
  rebuildModel();
  resetCamera();
}

void SceneView::rebuildModel() {
  const double opacity = impl_->modelActor ? impl_->modelActor->GetProperty()->GetOpacity() : 1.0;
  if (impl_->modelActor) impl_->renderer->RemoveActor(impl_->modelActor);
  auto mapper = Ptr<vtkPolyDataMapper>::New();
  mapper->SetInputData(impl_->elementMesh(-1, false));
  mapper->SetScalarModeToUseCellData();
  impl_->modelActor = Ptr<vtkActor>::New();
  impl_->modelActor->SetMapper(mapper);
  impl_->modelActor->GetProperty()->SetOpacity(opacity);
  impl_->clip(impl_->modelActor);
  impl_->renderer->AddActor(impl_->modelActor);
  impl_->render();
}

void SceneView::setElementVisibility(const std::vector<bool>& visible) {
  if (!impl_->model) return;
  impl_->visible = visible;
  rebuildModel();
}

void SceneView::setSection(std::optional<double> heightM) {
  impl_->section = heightM;
  impl_->clipAll();
}

void SceneView::setSectionBox(std::optional<std::array<double, 6>> box) {
  impl_->sectionBox = box;
  impl_->clipAll();
}

std::optional<std::array<double, 6>> SceneView::elementBounds(int element) const {
  if (!impl_->model || element < 0 || std::size_t(element) >= impl_->model->elements.size())
    return std::nullopt;
  const std::array<double, 6> b = impl_->elementBounds(element);
  if (b[0] > b[1]) return std::nullopt;  // an element without triangles
  return b;
}

void SceneView::showLayout(const std::vector<Vec3f>& cellCorners, float cellM,
                           const std::vector<Vec3f>& sightLines) {
  std::vector<Vec3f> edges;
  edges.reserve(cellCorners.size() * 24);
  for (const Vec3f& c : cellCorners) {
    const auto corner = [&](int k) {
      return Vec3f(c.x() + (k & 1 ? cellM : 0), c.y() + (k & 2 ? cellM : 0),
                   c.z() + (k & 4 ? cellM : 0));
    };
    for (int k = 0; k < 8; ++k)
      for (int axis : {1, 2, 4})
        if (!(k & axis)) edges.insert(edges.end(), {corner(k), corner(k | axis)});
  }
  impl_->replace(impl_->cellsActor, edges.empty() ? nullptr : lines(edges, true), {0.55, 0.6, 0.7},
                 1);
  impl_->replace(impl_->linksActor, sightLines.empty() ? nullptr : lines(sightLines, true),
                 {1.0, 0.95, 0.75}, 1);
  if (impl_->linksActor) impl_->linksActor->GetProperty()->SetOpacity(0.25);
  impl_->clip(impl_->cellsActor);
  impl_->clip(impl_->linksActor);
  impl_->render();
}

void SceneView::startMeasuring() {
  impl_->measuring = true;
  impl_->measurePoints.clear();
  if (impl_->measureActor) impl_->renderer->RemoveActor(impl_->measureActor);
  impl_->measureActor = nullptr;
  impl_->render();
}

void SceneView::startPlacingMarker() {
  impl_->placingMarker = true;
  impl_->measuring = false;
}

void SceneView::showMarkers(const std::vector<std::array<Vec3f, 4>>& squares) {
  std::vector<Vec3f> edges;
  for (const std::array<Vec3f, 4>& q : squares) {
    for (std::size_t k = 0; k < 4; ++k) edges.insert(edges.end(), {q[k], q[(k + 1) % 4]});
    // The code's origin (its top-left corner): a stroke across it.
    edges.insert(edges.end(), {q[0] + 0.25f * (q[1] - q[0]), q[0] + 0.25f * (q[3] - q[0])});
    // A pin out of the surface, so that a 15 cm code is found in a view of the whole site.
    const Vec3f centre = 0.25f * (q[0] + q[1] + q[2] + q[3]);
    const Vec3f out = (q[3] - q[0]).cross(q[1] - q[0]).normalized();  // -(x cross y) = -z
    edges.insert(edges.end(), {centre, centre + 0.6f * out});
  }
  impl_->replace(impl_->markersActor, edges.empty() ? nullptr : lines(edges, true),
                 {1.0, 0.2, 0.85}, 4);
  impl_->clip(impl_->markersActor);
  impl_->render();
}

void SceneView::highlightElement(int element) {
  if (impl_->highlightActor) impl_->renderer->RemoveActor(impl_->highlightActor);
  impl_->highlightActor = nullptr;
  if (impl_->model && element >= 0) {
    auto mapper = Ptr<vtkPolyDataMapper>::New();
    mapper->SetInputData(impl_->elementMesh(element, true));
    mapper->ScalarVisibilityOff();
    impl_->highlightActor = Ptr<vtkActor>::New();
    impl_->highlightActor->SetMapper(mapper);
    impl_->highlightActor->GetProperty()->SetColor(1.0, 0.62, 0.1);
    impl_->highlightActor->GetProperty()->SetEdgeVisibility(true);
    impl_->highlightActor->GetProperty()->SetEdgeColor(0.9, 0.35, 0.0);
    impl_->clip(impl_->highlightActor);
    impl_->renderer->AddActor(impl_->highlightActor);
  }
  impl_->render();
}

void SceneView::flyToElement(int element) {
  if (!impl_->model || element < 0) return;
  const auto b = impl_->elementBounds(element);
  if (b[0] > b[1]) return;
  frameBox(b);
  highlightElement(element);
}

void SceneView::frameBox(const std::array<double, 6>& b) {
  vtkCamera* camera = impl_->renderer->GetActiveCamera();
  const double centre[3] = {(b[0] + b[1]) / 2, (b[2] + b[3]) / 2, (b[4] + b[5]) / 2};
  const double size = std::max({b[1] - b[0], b[3] - b[2], b[5] - b[4], 1.0});
  camera->SetFocalPoint(centre);
  camera->SetPosition(centre[0] - 1.2 * size, centre[1] - 1.6 * size, centre[2] + 1.1 * size);
  camera->SetViewUp(0, 0, 1);
  impl_->renderer->ResetCameraClippingRange();
  impl_->render();
}

void SceneView::showProbes(const std::vector<Vec3f>& points, const std::vector<int>& workspace) {
  highlightElement(-1);  // an opaque highlight would hide the probes behind it
  if (impl_->legend) impl_->renderer->RemoveViewProp(impl_->legend);
  impl_->legend = nullptr;
  impl_->setOverlay(
      pointCloud(points, [&](std::size_t i) { return workspaceColour(workspace[i]); }), 4);
  if (impl_->modelActor) impl_->modelActor->GetProperty()->SetOpacity(0.25);
  impl_->render();
}

void SceneView::showPath(const std::vector<Vec3f>& positions) {
  impl_->replace(impl_->pathActor, positions.size() > 1 ? lines(positions, false) : nullptr,
                 {1.0, 0.85, 0.3}, 3);
  impl_->render();
}

void SceneView::showFrame(const Vec3f& eye, const std::array<Vec3f, 4>& corners,
                          const std::vector<Vec3f>& points) {
  std::vector<Vec3f> edges;
  for (std::size_t k = 0; k < 4; ++k) {
    edges.insert(edges.end(), {eye, corners[k]});
    edges.insert(edges.end(), {corners[k], corners[(k + 1) % 4]});
  }
  impl_->replace(impl_->frustumActor, lines(edges, true), {1.0, 1.0, 1.0}, 2);
  impl_->replace(impl_->frameActor,
                 pointCloud(points,
                            [](std::size_t) {
                              return std::array<unsigned char, 3>{0, 220, 255};
                            }),
                 {0.0, 0.86, 1.0}, 2);
  impl_->render();
}

void SceneView::showColouredPoints(const std::vector<Vec3f>& points,
                                   const std::vector<std::array<unsigned char, 3>>& colours,
                                   float size) {
  highlightElement(-1);
  if (impl_->legend) impl_->renderer->RemoveViewProp(impl_->legend);
  impl_->legend = nullptr;
  impl_->setOverlay(pointCloud(points, [&](std::size_t i) { return colours[i]; }), size);
  if (impl_->modelActor) impl_->modelActor->GetProperty()->SetOpacity(0.25);
  impl_->render();
}

void SceneView::showDeviations(const std::vector<Vec3f>& points, const std::vector<float>& signedM,
                               double rangeM) {
  highlightElement(-1);
  impl_->replace(impl_->cellsActor, nullptr, {}, 1);  // the preparation's layout gives way
  impl_->replace(impl_->linksActor, nullptr, {}, 1);
  if (impl_->measureActor) impl_->renderer->RemoveActor(impl_->measureActor);
  impl_->measureActor = nullptr;
  impl_->setOverlay(pointCloud(points,
                               [&](std::size_t i) {
                                 const QColor c = deviationColour(signedM[i], rangeM);
                                 return std::array<unsigned char, 3>{
                                     static_cast<unsigned char>(c.red()),
                                     static_cast<unsigned char>(c.green()),
                                     static_cast<unsigned char>(c.blue())};
                               }),
                    2.5f);
  if (impl_->modelActor) impl_->modelActor->GetProperty()->SetOpacity(0.35);
  // The legend uses the same colours as the reports.
  auto table = Ptr<vtkLookupTable>::New();
  table->SetNumberOfTableValues(64);
  table->SetTableRange(-rangeM * 1000, rangeM * 1000);
  for (int i = 0; i < 64; ++i) {
    const QColor c = deviationColour((i / 63.0 * 2 - 1) * rangeM, rangeM);
    table->SetTableValue(i, c.redF(), c.greenF(), c.blueF(), 1.0);
  }
  table->Build();
  if (impl_->legend) impl_->renderer->RemoveViewProp(impl_->legend);
  impl_->legend = Ptr<vtkScalarBarActor>::New();
  impl_->legend->SetLookupTable(table);
  impl_->legend->SetTitle(tr("Deviation (mm)").toUtf8().constData());
  impl_->legend->SetNumberOfLabels(5);
  impl_->legend->SetWidth(0.08);
  impl_->legend->SetHeight(0.5);
  impl_->legend->SetPosition(0.9, 0.25);
  impl_->legend->GetTitleTextProperty()->SetFontSize(12);
  impl_->renderer->AddViewProp(impl_->legend);
  impl_->render();
}

void SceneView::clearOverlay() {
  impl_->setOverlay(nullptr, 1);
  if (impl_->measureActor) impl_->renderer->RemoveActor(impl_->measureActor);
  impl_->measureActor = nullptr;
  if (impl_->legend) impl_->renderer->RemoveViewProp(impl_->legend);
  impl_->legend = nullptr;
  if (impl_->modelActor) impl_->modelActor->GetProperty()->SetOpacity(1.0);
  impl_->render();
}

void SceneView::resetCamera() {
  vtkCamera* camera = impl_->renderer->GetActiveCamera();
  camera->SetPosition(-1, -1.3, 1.2);
  camera->SetFocalPoint(0, 0, 0);
  camera->SetViewUp(0, 0, 1);
  impl_->renderer->ResetCamera();
  impl_->render();
}

QImage SceneView::snapshot() {
  impl_->renderPending = false;
  impl_->window->Render();
  auto grab = Ptr<vtkWindowToImageFilter>::New();
  grab->SetInput(impl_->window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->Update();
  vtkImageData* image = grab->GetOutput();
  int dims[3];
  image->GetDimensions(dims);
  QImage out(dims[0], dims[1], QImage::Format_RGB888);
  const auto* pixels = static_cast<const unsigned char*>(image->GetScalarPointer());
  for (int y = 0; y < dims[1]; ++y)  // VTK's rows run bottom-up
    std::memcpy(out.scanLine(dims[1] - 1 - y), pixels + std::size_t(y) * std::size_t(dims[0]) * 3,
                std::size_t(dims[0]) * 3);
  return out;
}

void SceneView::clickAt(const QPoint& pixel) {
  if (!impl_->model || !impl_->modelActor) return;
  auto picker = Ptr<vtkCellPicker>::New();
  picker->SetTolerance(0.0005);
  picker->PickFromListOn();
  picker->AddPickList(impl_->modelActor);
  const double ratio = impl_->widget->devicePixelRatioF();
  const int x = int(pixel.x() * ratio);
  const int y = int((impl_->widget->height() - pixel.y()) * ratio);
  if (!picker->Pick(x, y, 0, impl_->renderer) || picker->GetCellId() < 0) return;
  const std::size_t cell = std::size_t(picker->GetCellId());
  if (cell >= impl_->cellTriangle.size()) return;
  if (impl_->placingMarker) {
    impl_->placingMarker = false;
    Vec3d at;
    picker->GetPickPosition(at.data());
    const std::size_t triangle = impl_->cellTriangle[cell];
    if (triangle < impl_->model->triangleElement.size())
      emit surfacePicked(int(impl_->model->triangleElement[triangle]), at);
    return;
  }
  if (impl_->measuring) {
    Vec3d at;
    picker->GetPickPosition(at.data());
    impl_->measurePoints.push_back(at);
    if (impl_->measurePoints.size() == 2) {
      impl_->measuring = false;
      const Vec3d& a = impl_->measurePoints[0];
      const Vec3d& b = impl_->measurePoints[1];
      impl_->replace(impl_->measureActor, lines({a.cast<float>(), b.cast<float>()}, true),
                     {1.0, 0.9, 0.2}, 3);
      impl_->render();
      emit measured((a - b).norm());
    }
    return;
  }
  const std::size_t triangle = impl_->cellTriangle[cell];
  if (triangle < impl_->model->triangleElement.size())
    emit elementPicked(int(impl_->model->triangleElement[triangle]));
}

bool SceneView::eventFilter(QObject* watched, QEvent* event) {
  if (watched == impl_->widget && impl_->model) {
    if (event->type() == QEvent::MouseButtonPress)
      impl_->pressedAt = static_cast<QMouseEvent*>(event)->pos();
    if (event->type() == QEvent::MouseButtonRelease) {
      auto* mouse = static_cast<QMouseEvent*>(event);
      if (mouse->button() == Qt::LeftButton &&
          (mouse->pos() - impl_->pressedAt).manhattanLength() < 4) {
        clickAt(mouse->pos());  // a click, not a drag
      }
    }
  }
  return QWidget::eventFilter(watched, event);
}

}  // namespace plumb::studio
