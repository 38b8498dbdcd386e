// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QColor>
#include <QPainter>
#include <QString>
#include <vector>

// One plot of the lift plan's PDFs as QPainter paths (vector graphics): the lift plan's plots
// and the commissioning record's fit plot draw through it.
namespace dualcrane::liftplan {

struct Curve {
  const std::vector<double>* x;
  std::vector<double> y;
  QColor colour;
  QString label;
  Qt::PenStyle style = Qt::SolidLine;
};

struct Axes {
  QString title, x_label, y_label;
  std::vector<Curve> curves;
};

// One plot in `area`: title above, tick labels left and below, a legend at the top right;
// `unit` is a line's width.
void draw_axes(QPainter& p, const QRectF& area, const Axes& a, double unit);

}  // namespace dualcrane::liftplan
