#pragma once
// How a review's point deviations are shown, one way everywhere: Plumb Studio's heatmap and
// histogram, the PDF's plan, snapshots and histogram, and the PLY. A point with no element
// within reach (clutter, a person, something not in the model) has no deviation: it is drawn
// grey, off the scale, and counted apart from the histogram's bins, never as 0 mm.

#include <QColor>
#include <QPainter>
#include <QRectF>
#include <QString>
#include <cstddef>
#include <vector>

#include "desktop/deviation/PointDeviation.h"

namespace plumb {

/// The colour scale's half-width by default: -50 mm (blue) .. +50 mm (red).
constexpr double kDefaultDeviationRangeM = 0.05;
/// Bins of the deviation histogram over -range .. +range.
constexpr int kDeviationHistogramBins = 40;

/// Each point's signed deviation in metres, or NaN where the point has no element.
std::vector<float> shownDeviations(const std::vector<PointDeviation>& deviations);

/// True when a shown deviation is a value (the point has an element).
bool hasDeviation(float shown);

/// The histogram of shown deviations.
struct DeviationBins {
  double rangeM = kDefaultDeviationRangeM;
  std::vector<std::size_t> counts;  ///< Equal bins over -rangeM .. +rangeM.
  std::size_t beyond = 0;           ///< Points on elements farther than rangeM from them.
  std::size_t withoutElement = 0;   ///< Points with no element (not in any bin).
  std::size_t binned() const;       ///< The points in the bins.
  std::size_t tallest() const;      ///< The count of the fullest bin (0 when none).
  double centreM(std::size_t bin) const;
};
DeviationBins binDeviations(const std::vector<float>& shown,
                            double rangeM = kDefaultDeviationRangeM,
                            int bins = kDeviationHistogramBins);

/// Diverging scale: blue behind the design, green on it, red in front; grey beyond the range
/// and for a point with no deviation (NaN).
QColor deviationColour(double signedM, double rangeM);

/// A vertical colour bar with its scale in millimetres, inside `area`.
void drawDeviationLegend(QPainter& painter, const QRectF& area, double rangeM);

/// The bars of `bins` in `plot`, each in its deviation's colour, with the scale in millimetres
/// under it (in `textColour`), tallest bar to the plot's height.
void drawDeviationHistogram(QPainter& painter, const QRectF& plot, const DeviationBins& bins,
                            const QColor& textColour);

}  // namespace plumb
