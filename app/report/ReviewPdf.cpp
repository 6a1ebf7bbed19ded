// The PDF report of a review, drawn with QPainter on a QPdfWriter: A4 portrait, in points.

#include <QDateTime>
#include <QFileInfo>
#include <QJsonArray>
#include <QPageLayout>
#include <QPageSize>
#include <QPainter>
#include <QPdfWriter>
#include <QStringList>
#include <algorithm>
#include <cmath>
#include <functional>
#include <map>

#include "headset/common/Error.h"
#include "report/AtomicPdf.h"
#include "report/ReviewPresentation.h"
#include "report/ReviewReport.h"
#include "report/Snapshot.h"

namespace plumb {
namespace {

constexpr double kPageW = 595, kPageH = 842, kMargin = 42;

QString qs(const std::string& s) {
  return QString::fromStdString(s);
}
QString mmText(double metres, int digits = 1) {
  return QString::number(metres * 1000, 'f', digits);
}

QColor statusColour(ElementStatus s) {
  switch (s) {
    case ElementStatus::Within:
      return {40, 150, 60};
    case ElementStatus::OutOfTolerance:
      return {200, 40, 30};
    case ElementStatus::Missing:
      return {150, 30, 160};
    case ElementStatus::Uncertain:
      return {210, 140, 20};
    case ElementStatus::NotObserved:
      return {120, 120, 120};
  }
  return Qt::black;
}

class Pages {
 public:
  Pages(QPdfWriter& writer, QPainter& painter) : writer_(writer), p_(painter) {}
  double y = kMargin;
  void newPage() {
    writer_.newPage();
    y = kMargin;
  }
  void ensure(double height) {
    if (y + height > kPageH - kMargin) newPage();
  }
  void heading(const QString& text, int size = 14) {
    ensure(size * 2.2);
    QFont f = p_.font();
    f.setPointSizeF(size);
    f.setBold(true);
    p_.setFont(f);
    p_.setPen(Qt::black);
    p_.drawText(QRectF(kMargin, y, kPageW - 2 * kMargin, size * 1.6),
                Qt::AlignLeft | Qt::AlignVCenter, text);
    y += size * 1.9;
    body();
  }
  void body(double size = 9) {
    QFont f = p_.font();
    f.setPointSizeF(size);
    f.setBold(false);
    p_.setFont(f);
  }
  /// Label: value rows.
  void field(const QString& label, const QString& value) {
    const QRectF valueBox(kMargin + 150, y, kPageW - 2 * kMargin - 150, 400);
    const QRectF needed = p_.boundingRect(valueBox, Qt::TextWordWrap, value);
    ensure(needed.height() + 4);
    p_.setPen(QColor(90, 90, 90));
    p_.drawText(QRectF(kMargin, y, 145, 14), Qt::AlignLeft | Qt::AlignTop, label);
    p_.setPen(Qt::black);
    p_.drawText(QRectF(kMargin + 150, y, valueBox.width(), needed.height() + 2), Qt::TextWordWrap,
                value);
    y += std::max(13.0, needed.height() + 3);
  }
  void paragraph(const QString& text) {
    const QRectF box(kMargin, y, kPageW - 2 * kMargin, 600);
    const QRectF needed = p_.boundingRect(box, Qt::TextWordWrap, text);
    ensure(needed.height() + 6);
    p_.setPen(Qt::black);
    p_.drawText(QRectF(kMargin, y, box.width(), needed.height() + 2), Qt::TextWordWrap, text);
    y += needed.height() + 6;
  }
  QPainter& painter() { return p_; }

 private:
  QPdfWriter& writer_;
  QPainter& p_;
};

void drawHistogram(QPainter& p, const QRectF& area, const ReviewOutcome& review, double rangeM) {
  const DeviationBins bins = binDeviations(shownDeviations(review.deviations), rangeM);
  const QRectF plot(area.left() + 40, area.top() + 10, area.width() - 50, area.height() - 40);
  QFont f = p.font();
  f.setPointSizeF(7);
  p.setFont(f);
  p.setPen(QColor(60, 60, 60));
  p.drawLine(plot.bottomLeft(), plot.topLeft());
  drawDeviationHistogram(p, plot, bins, Qt::black);
  p.drawText(QRectF(area.left(), plot.top() - 2, 38, 10), Qt::AlignRight,
             QString::number(std::max<std::size_t>(1, bins.tallest())));
  p.drawText(
      QRectF(area.left(), plot.bottom() + 16, area.width(), 12), Qt::AlignCenter,
      QStringLiteral("signed deviation of the points on elements (%1 beyond +-%2 mm not shown)")
          .arg(bins.beyond)
          .arg(rangeM * 1000, 0, 'f', 0));
}

QImage planHeatmap(const ReviewOutcome& review, const ReviewReportOptions& options) {
  Vec3f lo = Vec3f::Constant(1e30f), hi = Vec3f::Constant(-1e30f);
  std::vector<Vec3f> points;
  std::vector<float> deviation;
  // Under the sensor's height: the walls and the floor, not the ceiling.
  const float clip = review.sensorCentre.z() + 0.3f;
  for (std::size_t i = 0; i < review.points.size(); ++i) {
    if (review.deviations[i].element == kNoElement || review.points[i].z() > clip) continue;
    points.push_back(review.points[i]);
    deviation.push_back(review.deviations[i].signedM);
    lo = lo.cwiseMin(review.points[i]);
    hi = hi.cwiseMax(review.points[i]);
  }
  SnapshotView view;
  view.width = 900;
  view.height = 700;
  if (points.empty()) return {view.width, view.height, QImage::Format_RGB32};
  // Points sorted low to high so the walls draw over the floor.
  std::vector<std::size_t> order(points.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return points[a].z() < points[b].z(); });
  std::vector<Vec3f> sorted;
  std::vector<float> sortedDeviation;
  for (std::size_t i : order) sorted.push_back(points[i]), sortedDeviation.push_back(deviation[i]);
  const Vec3f centre = 0.5f * (lo + hi);
  view.eye = Vec3d(centre.x(), centre.y(), hi.z() + 10.0);
  view.direction = -Vec3d::UnitZ();
  view.up = Vec3d::UnitY();
  const double spanX = hi.x() - lo.x(), spanY = hi.y() - lo.y();
  view.orthographicHeightM = 1.08 * std::max(spanY, spanX * view.height / view.width) + 0.2;
  SnapshotLayers layers;
  layers.points = &sorted;
  layers.deviationM = &sortedDeviation;
  layers.colourRangeM = options.colourRangeM;
  layers.pointSizePx = 3;
  return renderSnapshot(layers, view);
}

/// The table of the elements in view that `include` takes (all when it is empty).
void drawElementTable(Pages& pages, const ReviewOutcome& review,
                      const std::function<bool(std::size_t)>& include = {}) {
  QPainter& p = pages.painter();
  const std::vector<std::pair<QString, double>> columns = {
      {"GlobalId", 100}, {"Type", 60}, {"Name", 95}, {"Obs %", 26},    {"Dev", 30},
      {"Tol", 26},       {"Unc", 26},  {"p95", 30},  {"Flat/lim", 40}, {"Status", 78}};
  const auto header = [&] {
    pages.ensure(28);
    QFont f = p.font();
    f.setPointSizeF(6.5);
    f.setBold(true);
    p.setFont(f);
    double x = kMargin;
    p.fillRect(QRectF(kMargin, pages.y, kPageW - 2 * kMargin, 12), QColor(230, 230, 228));
    for (const auto& [name, width] : columns) {
      p.drawText(QRectF(x + 2, pages.y, width - 2, 12), Qt::AlignLeft | Qt::AlignVCenter, name);
      x += width;
    }
    pages.y += 13;
    f.setBold(false);
    p.setFont(f);
  };
  header();
  for (std::size_t e = 0; e < review.elements.size(); ++e) {
    const ElementReview& r = review.elements[e];
    if (!inView(r) || (include && !include(e))) continue;
    if (pages.y + 11 > kPageH - kMargin) {
      pages.newPage();
      header();
    }
    const ModelElement& m = review.model.elements[e];
    const bool measured = r.figures.points > 0 && r.status != ElementStatus::Missing;
    const QStringList cells = {
        qs(m.globalId),
        qs(m.type),
        qs(m.name),
        QString::number(r.observedShare * 100, 'f', 0),
        measured ? mmText(r.positionDeviationM) : QStringLiteral("-"),
        mmText(r.toleranceM, 0),
        mmText(r.uncertaintyM),
        measured ? mmText(r.figures.p95AbsM) : QStringLiteral("-"),
        r.flatness.gapM >= 0
            ? mmText(r.flatness.gapM) +
                  (r.flatnessLimitM > 0 ? "/" + mmText(r.flatnessLimitM, 0) : QString())
            : QStringLiteral("-"),
        QString::fromLatin1(elementStatusName(r.status))};
    double x = kMargin;
    for (int k = 0; k < cells.size(); ++k) {
      const double width = columns[std::size_t(k)].second;
      p.setPen(k == cells.size() - 1 ? statusColour(r.status) : QColor(Qt::black));
      p.drawText(QRectF(x + 2, pages.y, width - 3, 11), Qt::AlignLeft | Qt::AlignVCenter,
                 p.fontMetrics().elidedText(cells[k], Qt::ElideRight, int(width - 3)));
      x += width;
    }
    p.setPen(QColor(225, 225, 225));
    p.drawLine(QPointF(kMargin, pages.y + 11), QPointF(kPageW - kMargin, pages.y + 11));
    pages.y += 11;
  }
  p.setPen(Qt::black);
}

/// How a sweep was registered: by the engine, in one room.
void drawSweepRegistration(Pages& pages, const RegistrationResult& r) {
  pages.field(
      QStringLiteral("Registration method"),
      QStringLiteral("geometry: FPFH + multi-resolution RANSAC, multi-scale ICP, re-run on the "
                     "desktop with the headset's engine"));
  pages.field(QStringLiteral("Room"), qs(r.workspaceName));
  pages.field(QStringLiteral("Registration quality"),
              QStringLiteral("fitness %1, inlier RMSE %2 mm, margin over the runner-up %3")
                  .arg(r.fitness, 0, 'f', 3)
                  .arg(r.inlierRmse * 1000, 0, 'f', 1)
                  .arg(r.margin, 0, 'f', 3));
}

/// How a walk was registered: along the way, room after room; its frames each in their pose.
void drawWalkRegistration(Pages& pages, const QJsonObject& summary) {
  const QJsonObject walk = summary.value(QStringLiteral("walk")).toObject();
  QStringList rooms;
  for (const auto& room : summary.value(QStringLiteral("roomsVisited")).toArray())
    rooms << room.toString();
  pages.field(QStringLiteral("Registration method"),
              QStringLiteral("along the walk: registered at its start, then again every few "
                             "metres and in every room entered, near the pose tracking gave; "
                             "each frame reviewed in its own pose"));
  pages.field(QStringLiteral("Rooms visited"), rooms.join(QStringLiteral(", ")));
  pages.field(QStringLiteral("Walk"),
              QStringLiteral("%1 m, %2 registrations; %3 of %4 frames had a pose")
                  .arg(walk.value(QStringLiteral("lengthM")).toDouble(), 0, 'f', 1)
                  .arg(walk.value(QStringLiteral("registrations")).toInt())
                  .arg(summary.value(QStringLiteral("framesReviewed")).toInt())
                  .arg(summary.value(QStringLiteral("framesReviewed")).toInt() +
                       summary.value(QStringLiteral("framesWithoutPose")).toInt()));
}

/// The first page's header: the site, the session, the registration and the conventions.
void drawSessionFields(Pages& pages, const ReviewOutcome& review,
                       const ReviewReportOptions& options) {
  const QString site =
      options.siteName.empty() ? QFileInfo(qs(options.modelPath)).fileName() : qs(options.siteName);
  const RegistrationResult& r = review.registration.registration.result;
  pages.heading(QStringLiteral("Plumb deviation review"), 20);
  pages.heading(site, 13);
  pages.field(QStringLiteral("Model"), qs(options.modelPath));
  pages.field(QStringLiteral("Session"), qs(options.sessionFolder));
  pages.field(QStringLiteral("Session started"), review.sessionStarted.empty()
                                                     ? QStringLiteral("not recorded")
                                                     : qs(review.sessionStarted));
  pages.field(QStringLiteral("Device"),
              review.device.empty() ? QStringLiteral("HoloLens 2") : qs(review.device));
  if (review.elementRooms.empty())
    drawSweepRegistration(pages, r);
  else
    drawWalkRegistration(pages, review.summary);
  const QJsonObject recorded = review.summary.value(QStringLiteral("recorded")).toObject();
  if (recorded.contains(QStringLiteral("agrees")))
    pages.field(
        QStringLiteral("Headset's registration"),
        QStringLiteral("%1 the desktop's (%2 mm, %3 deg apart)")
            .arg(recorded.value(QStringLiteral("agrees")).toBool() ? "agrees with"
                                                                   : "DISAGREES with")
            .arg(recorded.value(QStringLiteral("translationM")).toDouble() * 1000, 0, 'f', 1)
            .arg(recorded.value(QStringLiteral("rotationDeg")).toDouble(), 0, 'f', 2));
  const PoseUncertainty& u = review.registrationUncertainty;
  pages.field(
      QStringLiteral("Registration uncertainty"),
      QStringLiteral("residual scatter %1 mm over %2 correspondences; per element two standard "
                     "deviations of its displacement, at least %3 mm. A verdict within it of "
                     "the tolerance is 'uncertain', and so is an element that alone fixes the "
                     "pose along its normal (its own deviation would have moved the registration).")
          .arg(u.residualSigmaM * 1000, 0, 'f', 1)
          .arg(u.correspondences)
          .arg(review.summary.value(QStringLiteral("registrationUncertainty"))
                       .toObject()
                       .value(QStringLiteral("minimumM"))
                       .toDouble() *
                   1000,
               0, 'f', 1));
  pages.field(QStringLiteral("Tolerances"),
              review.summary.value(QStringLiteral("tolerancePreset")).toString());
  pages.field(
      QStringLiteral("Sign convention"),
      QStringLiteral(
          "positive: in front of the designed surface, into the room; negative: behind it"));
  pages.field(QStringLiteral("Report made"), QDateTime::currentDateTimeUtc().toString(Qt::ISODate));
}

/// How many elements in view have each status, and how many unexpected objects were found.
void drawStatusSummary(Pages& pages, const ReviewOutcome& review) {
  QPainter& painter = pages.painter();
  pages.y += 10;
  pages.heading(QStringLiteral("Summary by status"), 12);
  std::map<ElementStatus, int> counts;
  for (const ElementReview& e : review.elements)
    if (inView(e)) ++counts[e.status];
  for (ElementStatus s :
       {ElementStatus::Within, ElementStatus::OutOfTolerance, ElementStatus::Missing,
        ElementStatus::Uncertain, ElementStatus::NotObserved}) {
    pages.ensure(14);
    painter.fillRect(QRectF(kMargin, pages.y + 2, 8, 8), statusColour(s));
    painter.drawText(QRectF(kMargin + 14, pages.y, 200, 12), Qt::AlignLeft | Qt::AlignVCenter,
                     QString::fromLatin1(elementStatusName(s)));
    painter.drawText(QRectF(kMargin + 214, pages.y, 60, 12), Qt::AlignRight | Qt::AlignVCenter,
                     QString::number(counts[s]));
    pages.y += 14;
  }
  pages.field(QStringLiteral("Unexpected objects"), QString::number(review.unexpected.size()));
}

/// A page with the plan heatmap and its legend, and the deviation histogram.
void drawDeviationPage(Pages& pages, const ReviewOutcome& review,
                       const ReviewReportOptions& options) {
  QPainter& painter = pages.painter();
  pages.newPage();
  pages.heading(QStringLiteral("Deviation heatmap (plan, below the sensor's height)"), 12);
  const QImage plan = planHeatmap(review, options);
  const double planW = kPageW - 2 * kMargin - 70;
  const double planH = planW * plan.height() / plan.width();
  painter.drawImage(QRectF(kMargin, pages.y, planW, planH), plan);
  pages.body(7);
  drawDeviationLegend(painter, QRectF(kMargin + planW + 8, pages.y + 20, 60, planH - 40),
                      options.colourRangeM);
  pages.y += planH + 14;
  pages.heading(QStringLiteral("Deviation histogram"), 12);
  drawHistogram(painter, QRectF(kMargin, pages.y, kPageW - 2 * kMargin, 220), review,
                options.colourRangeM);
  pages.y += 240;
}

/// A walk's elements room by room, in the order the walk visited them: each room's section lists
/// the elements seen from it (an element seen from two rooms is in both); then those seen from
/// no room the pack names.
void drawRoomSections(Pages& pages, const ReviewOutcome& review) {
  std::vector<int> order;
  for (int w : review.roomsVisited)
    if (w >= 0 && std::find(order.begin(), order.end(), w) == order.end()) order.push_back(w);
  for (const std::vector<int>& rooms : review.elementRooms)
    for (int w : rooms)
      if (std::find(order.begin(), order.end(), w) == order.end()) order.push_back(w);
  const auto seenFrom = [&](std::size_t e, int w) {
    const std::vector<int>& rooms = review.elementRooms[e];
    return std::find(rooms.begin(), rooms.end(), w) != rooms.end();
  };
  for (int w : order) {
    pages.ensure(60);
    pages.y += 6;
    pages.heading(QStringLiteral("Seen from %1").arg(qs(review.roomNames[std::size_t(w)])), 10);
    drawElementTable(pages, review, [&](std::size_t e) { return seenFrom(e, w); });
  }
  const auto fromNoRoom = [&](std::size_t e) { return review.elementRooms[e].empty(); };
  bool any = false;
  for (std::size_t e = 0; e < review.elements.size() && !any; ++e)
    any = inView(review.elements[e]) && fromNoRoom(e);
  if (!any) return;
  pages.ensure(60);
  pages.y += 6;
  pages.heading(QStringLiteral("Seen from no room of the pack"), 10);
  drawElementTable(pages, review, fromNoRoom);
}

/// The pages of the elements in view, with what each column means.
void drawElementsPages(Pages& pages, const ReviewOutcome& review) {
  pages.newPage();
  pages.heading(QStringLiteral("Elements in view"), 12);
  pages.body(7.5);
  pages.paragraph(QStringLiteral(
      "In millimetres: Dev, the position deviation (the element's displacement); Tol, its "
      "tolerance; Unc, the registration uncertainty; p95, the 95th percentile of |deviation| "
      "of its points; Flat/lim, the gap under a straightedge with 1 m supports and its limit. "
      "Obs %: the observed share of its visible area."));
  if (review.elementRooms.empty()) {
    drawElementTable(pages, review);
    return;
  }
  drawRoomSections(pages, review);
}

/// Each finding: its title, its snapshot with the legend, and its description.
void drawFindings(Pages& pages, const ReviewOutcome& review, const ReviewReportOptions& options) {
  QPainter& painter = pages.painter();
  const std::vector<ReviewFinding> findings = reviewFindings(review);
  if (!findings.empty()) {
    pages.newPage();
    pages.heading(QStringLiteral("Findings"), 12);
  }
  for (const ReviewFinding& f : findings) {
    const double imageW = kPageW - 2 * kMargin - 70;
    const double imageH = imageW * options.snapshotHeight / options.snapshotWidth;
    pages.ensure(imageH + 120);
    pages.heading(qs(f.title), 10);
    const QImage snapshot = findingSnapshot(review, f, options);
    painter.drawImage(QRectF(kMargin, pages.y, imageW, imageH), snapshot);
    pages.body(7);
    drawDeviationLegend(painter, QRectF(kMargin + imageW + 8, pages.y + 10, 60, imageH - 20),
                        options.colourRangeM);
    pages.y += imageH + 6;
    pages.body(8);
    pages.paragraph(qs(f.description));
    pages.y += 8;
  }
}

}  // namespace

void writeReviewPdf(const std::string& path, const ReviewOutcome& review,
                    const ReviewReportOptions& options) {
  writePdfAtomically(path, [&](QPdfWriter& writer) {
    writer.setPageSize(QPageSize(QPageSize::A4));
    writer.setResolution(72);
    writer.setTitle(QStringLiteral("Plumb deviation review"));
    QPainter painter;
    if (!painter.begin(&writer)) throw Error(ErrorCode::WriteFailed, path, "cannot start the PDF");
    Pages pages(writer, painter);
    drawSessionFields(pages, review, options);
    drawStatusSummary(pages, review);
    drawDeviationPage(pages, review, options);
    drawElementsPages(pages, review);
    drawFindings(pages, review, options);
    if (!painter.end()) throw Error(ErrorCode::WriteFailed, path, "cannot finish the PDF");
  });
}

}  // namespace plumb
