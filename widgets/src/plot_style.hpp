// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QColor>
#include <QPen>

#include "theme.hpp"

class QCPAxis;
class QCustomPlot;

namespace dualcrane::plot_style {

// The plots' roles of the studio's theme (theme.hpp), by the names the plots use.
using theme::kAxis;
using theme::kGrid;
using theme::kMarker;
using theme::kReference;
using theme::kShaped;
using theme::kUnshaped;

QPen pen(const QColor& c, double width, Qt::PenStyle style = Qt::SolidLine);
void style_axis(QCPAxis* axis);
void style_plot(QCustomPlot* plot);

}  // namespace dualcrane::plot_style
