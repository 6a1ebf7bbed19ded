#include "report/ReviewPresentation.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace plumb {

std::vector<float> shownDeviations(const std::vector<PointDeviation>& deviations) {
  std::vector<float> out(deviations.size());
  for (std::size_t i = 0; i < out.size(); ++i)
    out[i] = deviations[i].element == kNoElement ? std::numeric_limits<float>::quiet_NaN()
                                                 : deviations[i].signedM;
  return out;
}

bool hasDeviation(float shown) {
  return std::isfinite(shown);
}

std::size_t DeviationBins::binned() const {
  std::size_t total = 0;
  for (std::size_t c : counts) total += c;
  return total;
}

std::size_t DeviationBins::tallest() const {
  return counts.empty() ? 0 : *std::max_element(counts.begin(), counts.end());
}

double DeviationBins::centreM(std::size_t bin) const {
  return -rangeM + (double(bin) + 0.5) * 2 * rangeM / double(counts.size());
}

DeviationBins binDeviations(const std::vector<float>& shown, double rangeM, int bins) {
  DeviationBins out;
  out.rangeM = rangeM;
  out.counts.assign(std::size_t(std::max(1, bins)), 0);
  for (float d : shown) {
    if (!hasDeviation(d)) {
      ++out.withoutElement;
      continue;
    }
    const double f = (double(d) + rangeM) / (2 * rangeM);
    if (!(f >= 0 && f < 1)) {
      ++out.beyond;
      continue;
    }
    ++out.counts[std::min(out.counts.size() - 1, std::size_t(f * double(out.counts.size())))];
  }
  return out;
}

QColor deviationColour(double signedM, double rangeM) {
  if (!(rangeM > 0) || !std::isfinite(signedM) || std::fabs(signedM) > rangeM)
    return QColor(150, 150, 150);
  // Blue (-range) through green (0) to red (+range), as CloudCompare's default blue-green-red.
  const double t = std::clamp((signedM / rangeM + 1) * 0.5, 0.0, 1.0);
  const auto mix = [](const QColor& a, const QColor& b, double f) {
    return QColor(int(a.red() + (b.red() - a.red()) * f),
                  int(a.green() + (b.green() - a.green()) * f),
                  int(a.blue() + (b.blue() - a.blue()) * f));
  };
  const QColor blue(40, 70, 220), green(40, 190, 70), red(225, 45, 35);
  return t < 0.5 ? mix(blue, green, t * 2) : mix(green, red, (t - 0.5) * 2);
}

void drawDeviationLegend(QPainter& painter, const QRectF& area, double rangeM) {
  const QRectF bar(area.left(), area.top(), area.width() * 0.3, area.height());
  const int steps = 64;
  for (int i = 0; i < steps; ++i) {
    const double f = double(i) / (steps - 1);
    const double value = rangeM * (1 - 2 * f);
    painter.fillRect(QRectF(bar.left(), bar.top() + bar.height() * i / steps, bar.width(),
                            bar.height() / steps + 0.5),
                     deviationColour(value, rangeM));
  }
  painter.setPen(Qt::black);
  painter.drawRect(bar);
  const double textX = bar.right() + area.width() * 0.08;
  for (double f : {0.0, 0.25, 0.5, 0.75, 1.0}) {
    const double value = rangeM * (1 - 2 * f) * 1000;
    const double y = bar.top() + bar.height() * f;
    painter.drawLine(QPointF(bar.right(), y), QPointF(bar.right() + area.width() * 0.05, y));
    painter.drawText(QRectF(textX, y - 20, area.right() - textX, 40),
                     Qt::AlignVCenter | Qt::AlignLeft,
                     QStringLiteral("%1%2 mm").arg(value > 0 ? "+" : "").arg(value, 0, 'f', 0));
  }
}

void drawDeviationHistogram(QPainter& painter, const QRectF& plot, const DeviationBins& bins,
                            const QColor& textColour) {
  const std::size_t most = bins.tallest();
  const double width = plot.width() / double(std::max<std::size_t>(1, bins.counts.size()));
  for (std::size_t b = 0; b < bins.counts.size() && most > 0; ++b) {
    const double h = plot.height() * double(bins.counts[b]) / double(most);
    painter.fillRect(QRectF(plot.left() + double(b) * width + 0.5, plot.bottom() - h, width - 1, h),
                     deviationColour(bins.centreM(b), bins.rangeM));
  }
  painter.setPen(textColour);
  painter.drawLine(plot.bottomLeft(), plot.bottomRight());
  const double labelHeight = std::max(10.0, double(painter.fontMetrics().height()));
  for (int k = 0; k <= 4; ++k) {
    const double value = -bins.rangeM + k * bins.rangeM / 2;
    const double x = plot.left() + plot.width() * k / 4;
    painter.drawLine(QPointF(x, plot.bottom()), QPointF(x, plot.bottom() + 3));
    // The end labels stay inside the plot's width, the others are centred on their tick.
    const QRectF label = k == 0   ? QRectF(x, plot.bottom() + 3, 60, labelHeight)
                         : k == 4 ? QRectF(x - 60, plot.bottom() + 3, 60, labelHeight)
                                  : QRectF(x - 30, plot.bottom() + 3, 60, labelHeight);
    const Qt::Alignment align = k == 0 ? Qt::AlignLeft : k == 4 ? Qt::AlignRight : Qt::AlignHCenter;
    painter.drawText(label, align | Qt::AlignVCenter,
                     QStringLiteral("%1 mm").arg(value * 1000, 0, 'f', 0));
  }
}

}  // namespace plumb
