#include "report/MarkerSheet.h"

#include <QPageSize>
#include <QPainter>
#include <cmath>

#include "desktop/markers/QrCode.h"
#include "headset/common/Error.h"
#include "report/AtomicPdf.h"

namespace plumb {
namespace {

QString qs(const std::string& s) {
  return QString::fromStdString(s);
}

constexpr double kMarginMm = 15;
constexpr double kTextMm = 62;  ///< Room under the code for the text and the scale bar.

/// The smallest of A4, A3 and A2 (portrait) that holds the code, its margins and the text.
QPageSize pageFor(double sideMm) {
  for (QPageSize::PageSizeId id : {QPageSize::A4, QPageSize::A3, QPageSize::A2}) {
    const QSizeF mm = QPageSize(id).size(QPageSize::Millimeter);
    if (sideMm + 2 * kMarginMm <= mm.width() && sideMm + 2 * kMarginMm + kTextMm <= mm.height())
      return QPageSize(id);
  }
  return QPageSize(QSizeF(sideMm + 2 * kMarginMm, sideMm + 2 * kMarginMm + kTextMm),
                   QPageSize::Millimeter);
}

}  // namespace

void writeMarkerSheet(const std::string& path, const Pack& pack) {
  if (pack.markers.empty())
    throw Error(ErrorCode::InvalidArgument, path,
                "the pack has no markers: add some first (plumb markers add)");
  writePdfAtomically(path, [&](QPdfWriter& writer) {
    writer.setTitle(QStringLiteral("Plumb QR markers"));
    writer.setResolution(1200);  // device units: 1/1200 inch; the code is drawn as vectors
    writer.setPageSize(pageFor(pack.markers.front().sizeM * 1000));
    QPainter p;
    if (!p.begin(&writer)) throw Error(ErrorCode::WriteFailed, path, "cannot start the PDF");
    const double unitsPerMm = 1200 / 25.4;
    const auto mm = [&](double v) { return v * unitsPerMm; };
    for (std::size_t k = 0; k < pack.markers.size(); ++k) {
      const PackMarker& m = pack.markers[k];
      const double sideMm = m.sizeM * 1000;
      if (k > 0) {
        writer.setPageSize(pageFor(sideMm));
        writer.newPage();
      }
      const double pageWidthMm = writer.pageLayout().fullRect(QPageLayout::Millimeter).width();
      const QrModules code = encodeQr(m.id);
      // The code's modules exactly `sideMm` across, centred; the quiet zone is the paper.
      const double left = (pageWidthMm - sideMm) / 2, top = kMarginMm;
      const double module = sideMm / code.side;
      p.setPen(Qt::NoPen);
      p.setBrush(Qt::black);
      for (int r = 0; r < code.side; ++r)
        for (int c = 0; c < code.side; ++c)
          if (code.at(r, c))
            p.drawRect(QRectF(mm(left + c * module), mm(top + r * module), mm(module) + 0.5,
                              mm(module) + 0.5));
      // The text under the code.
      const PackElement& e = pack.elements[m.element];
      const std::string room = m.workspace >= 0 && std::size_t(m.workspace) < pack.workspaces.size()
                                   ? pack.workspaces[std::size_t(m.workspace)].name
                                   : std::string("(no workspace)");
      const Vec3d centre = m.centreBim();
      const Vec3d facing = -m.T_bim_from_marker.block<3, 1>(0, 2);
      const double azimuth =
          std::fmod(std::atan2(facing.x(), facing.y()) * 180 / M_PI + 360, 360);  // from +Y
      double y = top + sideMm + 4 * module + 8;
      const double textLeft = kMarginMm;
      const double textWidth = pageWidthMm - 2 * kMarginMm;
      QFont font(QStringLiteral("DejaVu Sans"));
      font.setPixelSize(int(mm(7)));
      font.setBold(true);
      p.setFont(font);
      p.setPen(Qt::black);
      p.drawText(QRectF(mm(textLeft), mm(y), mm(textWidth), mm(9)), Qt::AlignLeft,
                 QStringLiteral("%1   %2 mm").arg(qs(m.id)).arg(sideMm, 0, 'f', 0));
      y += 10;
      font.setBold(false);
      font.setPixelSize(int(mm(3.2)));
      p.setFont(font);
      const QStringList lines = {
          QStringLiteral("Element: %1 %2 (%3)").arg(qs(e.type), qs(e.name), qs(e.globalId)),
          QStringLiteral("Storey: %1    Room: %2").arg(qs(e.storey), qs(room)),
          QStringLiteral("Centre (BIM, m): %1, %2, %3    facing %4 deg from +Y")
              .arg(centre.x(), 0, 'f', 3)
              .arg(centre.y(), 0, 'f', 3)
              .arg(centre.z(), 0, 'f', 3)
              .arg(azimuth, 0, 'f', 0),
          QStringLiteral("Print at 100 % (no fit to page). The code's side must measure %1 mm; "
                         "check it against the 100 mm bar.")
              .arg(sideMm, 0, 'f', 1),
          QStringLiteral("Stick it flat on the element, its centre on the point above, its top "
                         "edge level and up. Keep the white border clear."),
      };
      for (const QString& line : lines) {
        p.drawText(QRectF(mm(textLeft), mm(y), mm(textWidth), mm(5)),
                   Qt::AlignLeft | Qt::TextWordWrap, line);
        y += 5.5;
      }
      // A 100 mm scale bar.
      y += 2;
      p.setPen(QPen(Qt::black, mm(0.3)));
      p.drawLine(QPointF(mm(textLeft), mm(y)), QPointF(mm(textLeft + 100), mm(y)));
      for (int t = 0; t <= 10; ++t)
        p.drawLine(QPointF(mm(textLeft + 10 * t), mm(y - (t % 5 ? 1.5 : 3))),
                   QPointF(mm(textLeft + 10 * t), mm(y)));
      p.drawText(QRectF(mm(textLeft + 103), mm(y - 3), mm(30), mm(5)), Qt::AlignLeft,
                 QStringLiteral("100 mm"));
    }
    if (!p.end()) throw Error(ErrorCode::WriteFailed, path, "cannot finish the PDF");
  });
}

}  // namespace plumb
