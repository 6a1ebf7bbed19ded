// Findings of a review, their cameras and snapshots, and the BCF issues made of them.

#include <QBuffer>
#include <QFileInfo>
#include <cmath>
#include <map>

#include "report/ReviewPresentation.h"
#include "report/ReviewReport.h"
#include "report/Snapshot.h"

namespace plumb {
namespace {

std::string mm(double metres, int digits = 1) {
  return QString::number(metres * 1000, 'f', digits).toStdString();
}

std::string elementLabel(const ModelElement& m) {
  return (m.type.empty() ? std::string("Element") : m.type) + " '" + m.name + "'";
}

/// The centre of what was captured of element e, or of its geometry when nothing was.
Vec3d elementTarget(const ReviewOutcome& review, std::uint32_t e) {
  Vec3d sum = Vec3d::Zero();
  std::size_t n = 0;
  for (std::size_t i = 0; i < review.points.size(); ++i)
    if (review.deviations[i].element == e) sum += review.points[i].cast<double>(), ++n;
  if (n > 0) return sum / double(n);
  Vec3d lo = Vec3d::Constant(1e30), hi = Vec3d::Constant(-1e30);
  const TriangleMesh& mesh = review.model.mesh;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    if (review.model.triangleElement[t] != e) continue;
    for (std::uint32_t v : mesh.triangles[t]) {
      lo = lo.cwiseMin(mesh.vertices[v].cast<double>());
      hi = hi.cwiseMax(mesh.vertices[v].cast<double>());
    }
  }
  return lo.x() <= hi.x() ? Vec3d(0.5 * (lo + hi)) : review.sensorCentre.cast<double>();
}

std::string elementDescription(const ReviewOutcome& review, std::uint32_t e) {
  const ModelElement& m = review.model.elements[e];
  const ElementReview& r = review.elements[e];
  std::string d = elementLabel(m) + " (GlobalId " + m.globalId +
                  (m.storey.empty() ? "" : ", " + m.storey) + "): " + elementStatusName(r.status) +
                  ".\n";
  if (r.status == ElementStatus::Missing) {
    d += "Of " + std::to_string(r.expectedRays) + " sight lines that should have ended on it, " +
         std::to_string(r.throughRays) + " passed through where it is designed to be.\n";
  } else {
    d += "Position deviation " + mm(r.positionDeviationM) + " mm (tolerance +-" +
         mm(r.toleranceM, 0) + " mm, " + r.toleranceBasis + "; registration uncertainty " +
         mm(r.uncertaintyM) + " mm).\n";
    d += "Displacement x/y/z " + mm(r.displacementM.x()) + " / " + mm(r.displacementM.y()) + " / " +
         mm(r.displacementM.z()) + " mm (model frame).\n";
    d += "Signed deviation median " + mm(r.medianSignedM) + " mm, bias " + mm(r.figures.biasM) +
         " mm; |deviation| mean " + mm(r.figures.meanAbsM) + ", median " +
         mm(r.figures.medianAbsM) + ", p95 " + mm(r.figures.p95AbsM) + ", max " +
         mm(r.figures.maxAbsM) + " mm over " + std::to_string(r.figures.points) + " points.\n";
    if (r.flatness.gapM >= 0)
      d += "Flatness (straightedge, 1 m supports) " + mm(r.flatness.gapM) + " mm" +
           (r.flatnessLimitM > 0 ? " (limit " + mm(r.flatnessLimitM, 0) + " mm)" : std::string()) +
           ", measurement noise " + mm(r.flatness.noiseM) + " mm.\n";
  }
  d += "Observed " + QString::number(r.observedShare * 100, 'f', 0).toStdString() + " % of its " +
       QString::number(r.visibleAreaM2, 'f', 1).toStdString() + " m2 visible area.\n";
  const std::string rooms = seenFrom(review, e);
  if (!rooms.empty()) d += "Seen from " + rooms + " along the walk.\n";
  d += "Positive deviations stand out into the room (in front of the designed surface).";
  return d;
}

}  // namespace

std::vector<ReviewFinding> reviewFindings(const ReviewOutcome& review) {
  std::vector<ReviewFinding> out;
  for (std::uint32_t e = 0; e < review.elements.size(); ++e) {
    const ElementReview& r = review.elements[e];
    if (r.status != ElementStatus::OutOfTolerance && r.status != ElementStatus::Missing) continue;
    ReviewFinding f;
    f.element = e;
    const ModelElement& m = review.model.elements[e];
    f.title = r.status == ElementStatus::Missing
                  ? elementLabel(m) + " missing"
                  : elementLabel(m) + " off by " + mm(r.positionDeviationM, 0) + " mm";
    f.description = elementDescription(review, e);
    f.targetMesh = elementTarget(review, e);
    out.push_back(std::move(f));
  }
  for (std::size_t k = 0; k < review.unexpected.size(); ++k) {
    const UnexpectedCluster& c = review.unexpected[k];
    ReviewFinding f;
    f.kind = ReviewFinding::Kind::Unexpected;
    f.cluster = k;
    // A topic needs a linked element (Procore): the one the object stands on or against.
    f.element = c.nearestElement < review.model.elements.size() ? c.nearestElement : 0;
    const Vec3f size = c.boundsMax - c.boundsMin;
    const ModelElement& m = review.model.elements[f.element];
    const Vec3d centre = c.centroid.cast<double>() + review.model.origin;
    f.title = "Unexpected object, " + QString::number(size.z(), 'f', 1).toStdString() + " m tall";
    f.description =
        "Captured points far from every model element: clutter, or work the model does not "
        "show.\n" +
        std::to_string(c.points) + " points, " + QString::number(size.x(), 'f', 2).toStdString() +
        " x " + QString::number(size.y(), 'f', 2).toStdString() + " x " +
        QString::number(size.z(), 'f', 2).toStdString() + " m, centred at (" +
        QString::number(centre.x(), 'f', 2).toStdString() + ", " +
        QString::number(centre.y(), 'f', 2).toStdString() + ", " +
        QString::number(centre.z(), 'f', 2).toStdString() + ") in the model frame.\nIt stands by " +
        elementLabel(m) + " (GlobalId " + m.globalId + ").";
    f.targetMesh = c.centroid.cast<double>();
    out.push_back(std::move(f));
  }
  return out;
}

BcfCamera findingCamera(const ReviewOutcome& review, const ReviewFinding& finding,
                        const ReviewReportOptions& options) {
  Vec3d eye = review.sensorCentre.cast<double>();
  Vec3d toward = finding.targetMesh - eye;
  if (toward.norm() < 1e-3) toward = Vec3d::UnitX();
  // Close findings are framed from a little farther back, along the same line.
  if (toward.norm() < 1.5) eye = finding.targetMesh - toward.normalized() * 1.5;
  const SnapshotView view = lookAt(eye, finding.targetMesh, options.fieldOfViewDeg,
                                   options.snapshotWidth, options.snapshotHeight);
  BcfCamera c;
  c.viewPoint = view.eye + review.model.origin;
  c.direction = view.direction;
  c.up = view.up;
  c.fieldOfViewDeg = options.fieldOfViewDeg;
  c.aspectRatio = double(options.snapshotWidth) / double(options.snapshotHeight);
  return c;
}

QImage findingSnapshot(const ReviewOutcome& review, const ReviewFinding& finding,
                       const ReviewReportOptions& options) {
  const BcfCamera c = findingCamera(review, finding, options);
  SnapshotView view;
  view.eye = c.viewPoint - review.model.origin;
  view.direction = c.direction;
  view.up = c.up;
  view.fieldOfViewDeg = c.fieldOfViewDeg;
  view.width = options.snapshotWidth;
  view.height = options.snapshotHeight;
  // Points far from every element are clutter: no deviation, drawn grey.
  const std::vector<float> deviation = shownDeviations(review.deviations);
  SnapshotLayers layers;
  layers.mesh = &review.model.mesh;
  layers.triangleElement = &review.model.triangleElement;
  layers.highlight = finding.kind == ReviewFinding::Kind::Element ? finding.element : kNoElement;
  layers.points = &review.points;
  layers.deviationM = &deviation;
  layers.colourRangeM = options.colourRangeM;
  layers.pointSizePx = 3;
  return renderSnapshot(layers, view);
}

std::string findingKey(const ReviewOutcome& review, const ReviewFinding& finding) {
  if (finding.kind == ReviewFinding::Kind::Element)
    return "element|" + review.model.elements[finding.element].globalId + "|" +
           elementStatusName(review.elements[finding.element].status);
  constexpr double kPlaceM = 0.5;
  const Vec3d centre =
      review.unexpected[finding.cluster].centroid.cast<double>() + review.model.origin;
  std::string key = "unexpected";
  for (int k = 0; k < 3; ++k) key += "|" + std::to_string(std::lround(centre[k] / kPlaceM));
  return key;
}

std::string projectKey(const ReviewReportOptions& options) {
  return "project|" +
         (options.siteName.empty()
              ? QFileInfo(QString::fromStdString(options.modelPath)).fileName().toStdString()
              : options.siteName);
}

std::vector<BcfTopic> reviewBcfTopics(const ReviewOutcome& review,
                                      const ReviewReportOptions& options) {
  std::vector<BcfTopic> topics;
  const std::string created = isoUtcNow();
  std::map<std::string, int> keysUsed;
  for (const ReviewFinding& f : reviewFindings(review)) {
    BcfTopic t;
    const ModelElement& m = review.model.elements[f.element];
    // The same finding keeps its GUID in a later session; two clusters in one place are told
    // apart by their order.
    std::string key = findingKey(review, f);
    if (const int seen = keysUsed[key]++; seen > 0) key += "|" + std::to_string(seen);
    t.guid = stableUuid(key);
    t.viewpointGuid = stableUuid(key + "|viewpoint");
    t.title = f.title;
    t.description = f.description;
    t.topicType = f.kind == ReviewFinding::Kind::Element ? "Fault" : "Issue";
    t.topicStatus = "Open";
    t.author = options.author;
    t.creationDate = created;
    t.labels = {"Plumb", f.kind == ReviewFinding::Kind::Element
                             ? std::string(elementStatusName(review.elements[f.element].status))
                             : std::string("unexpected")};
    t.ifcGuids = {m.globalId};
    if (f.kind == ReviewFinding::Kind::Unexpected)
      t.place = review.unexpected[f.cluster].centroid.cast<double>() + review.model.origin;
    t.camera = findingCamera(review, f, options);
    QByteArray png;
    QBuffer buffer(&png);
    buffer.open(QIODevice::WriteOnly);
    findingSnapshot(review, f, options).save(&buffer, "PNG");
    t.snapshotPng = png.toStdString();
    topics.push_back(std::move(t));
  }
  return topics;
}

void writeReviewBcf(const std::string& path, const ReviewOutcome& review,
                    const ReviewReportOptions& options, BcfVersion version) {
  BcfProject project;
  project.name = options.siteName.empty()
                     ? QFileInfo(QString::fromStdString(options.modelPath)).fileName().toStdString()
                     : options.siteName;
  project.projectId = stableUuid(projectKey(options));
  project.modelFilename =
      QFileInfo(QString::fromStdString(options.modelPath)).fileName().toStdString();
  writeBcf(path, project, reviewBcfTopics(review, options), version, options.bcf3Colouring);
}

}  // namespace plumb
