// SPDX-License-Identifier: GPL-3.0-or-later
#include "plot_style.hpp"

#include <qcustomplot.h>

namespace dualcrane::plot_style {

QPen pen(const QColor& c, double width, Qt::PenStyle style) {
  QPen p(c, width, style);
  p.setCapStyle(Qt::FlatCap);
  p.setJoinStyle(Qt::RoundJoin);
  return p;
}

void style_axis(QCPAxis* axis) {
  const QPen base = pen(kAxis, 1);
  axis->setBasePen(base);
  axis->setTickPen(base);
  axis->setSubTickPen(base);
  axis->setTickLabelColor(kAxis);
  axis->setLabelColor(kAxis.darker(130));
  axis->grid()->setPen(pen(kGrid, 1));
  axis->grid()->setZeroLinePen(pen(kGrid.darker(125), 1));
  axis->grid()->setSubGridVisible(false);
  axis->setTickLength(0, 4);
  axis->setSubTickLength(0, 2);
}

void style_plot(QCustomPlot* plot) {
  plot->setBackground(theme::kPlotBack);
  plot->setNoAntialiasingOnDrag(true);
  // One polyline per curve instead of a segment per sample pair: several times faster for the
  // 2 px antialiased pens, and the edit -> preview budget is mostly spent drawing.
  plot->setPlottingHints(QCP::phFastPolylines | QCP::phCacheLabels);
  // Antialiasing on the curves only: grid and axes stay crisp and cheaper to draw.
  plot->setNotAntialiasedElements(QCP::aeAll);
  plot->setAntialiasedElements(QCP::aePlottables | QCP::aeItems | QCP::aeLegendItems);
}

}  // namespace dualcrane::plot_style
