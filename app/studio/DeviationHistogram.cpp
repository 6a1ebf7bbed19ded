#include "studio/DeviationHistogram.h"

#include <QLocale>
#include <QPainter>

namespace plumb::studio {

DeviationHistogram::DeviationHistogram(QWidget* parent) : QWidget(parent) {
  setMinimumHeight(90);
  setToolTip(
      tr("Signed deviation of the captured points on elements, -50 to +50 mm; points "
         "with no element (clutter) are not counted"));
}

void DeviationHistogram::setBins(const DeviationBins& bins) {
  bins_ = bins;
  update();
}

void DeviationHistogram::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.fillRect(rect(), palette().base());
  // The count has lines of its own above the bars (over them, the tallest would hide it),
  // wrapped when the histogram is narrow.
  const QRectF area = QRectF(rect()).adjusted(8, 4, -8, 0);
  const QString count = tr("%1 points on elements, %2 beyond the scale, %3 with no element")
                            .arg(QLocale().toString(qulonglong(bins_.binned())))
                            .arg(QLocale().toString(qulonglong(bins_.beyond)))
                            .arg(QLocale().toString(qulonglong(bins_.withoutElement)));
  const int flags = Qt::AlignTop | Qt::AlignRight | Qt::TextWordWrap;
  QRectF used;
  painter.drawText(area, flags, count, &used);
  const QRectF plot = QRectF(rect()).adjusted(8, 6 + used.height(), -8, -20);
  drawDeviationHistogram(painter, plot, bins_, palette().text().color());
}

}  // namespace plumb::studio
