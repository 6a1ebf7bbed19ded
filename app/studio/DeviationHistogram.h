#pragma once
// The histogram of a review's signed deviations, drawn as the reports draw it.

#include <QWidget>

#include "report/ReviewPresentation.h"

class QPaintEvent;

namespace plumb::studio {

/// The distribution of signed deviations, -50..50 mm in 2 mm bins, in the reports' colours.
class DeviationHistogram : public QWidget {
  Q_OBJECT
 public:
  explicit DeviationHistogram(QWidget* parent = nullptr);
  /// The bins to draw (see binDeviations): the same as the PDF's.
  void setBins(const DeviationBins& bins);
  const DeviationBins& bins() const { return bins_; }
  QSize sizeHint() const override { return {420, 110}; }

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  DeviationBins bins_;
};

}  // namespace plumb::studio
