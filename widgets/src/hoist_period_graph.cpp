// SPDX-License-Identifier: GPL-3.0-or-later
#include "hoist_period_graph.hpp"

#include <qcustomplot.h>

#include <QCoreApplication>
#include <algorithm>

#include "dualcrane/angles.hpp"
#include "plot_style.hpp"

namespace dualcrane {

using namespace plot_style;

namespace {

// The sensitivity curve stays the tab's main plot; the period below it takes a smaller share.
constexpr double kRowStretch = 0.6;

void colour_axis(QCPAxis* a, const QColor& c) {
  a->setLabelColor(c.darker(115));
  a->setTickLabelColor(c.darker(115));
}

// Both ends of a range at least `min_span` apart, so a flat curve still has an axis.
QCPRange padded(double lo, double hi, double min_span) {
  const double pad = std::max(0.08 * (hi - lo), 0.5 * min_span);
  return {lo - pad, hi + pad};
}

}  // namespace

HoistPeriodGraph::HoistPeriodGraph(QCustomPlot* plot, int row) : plot_(plot), row_(row) {
  rect_ = new QCPAxisRect(plot_);
  for (QCPAxis* a : rect_->axes()) style_axis(a);
  rect_->axis(QCPAxis::atRight)->setVisible(true);
  rect_->axis(QCPAxis::atRight)->setTickLabels(true);
  period_ = plot_->addGraph(rect_->axis(QCPAxis::atBottom), rect_->axis(QCPAxis::atLeft));
  period_->setPen(pen(kShaped, 2.2));
  rest_ = plot_->addGraph(rect_->axis(QCPAxis::atBottom), rect_->axis(QCPAxis::atRight));
  rest_->setPen(pen(kReference, 1.4, Qt::DashLine));
  // Each axis in its curve's colour names the curve: a legend would sit on one of them, the
  // period falling where the rest angle rises.
  colour_axis(rect_->axis(QCPAxis::atLeft), kShaped);
  colour_axis(rect_->axis(QCPAxis::atRight), kReference);
  title_ = new QCPTextElement(plot_, QString(), QFont(plot_->font().family(), 9, QFont::Bold));
  title_->setTextColor(kAxis.darker(140));
  box_ = new QCPLayoutGrid;
  box_->addElement(0, 0, title_);
  box_->addElement(1, 0, rect_);
  box_->setRowSpacing(0);
  place(false);
  retranslate();
}

// Out of the layout the plot does not own the rect: it goes here, after the graphs on it.
HoistPeriodGraph::~HoistPeriodGraph() {
  if (shown_) return;
  plot_->removeGraph(period_);
  plot_->removeGraph(rest_);
  delete box_;  // with the title and the rect in it
}

void HoistPeriodGraph::show(const std::vector<HoistPeriodPoint>& curve) {
  QVector<QCPGraphData> t, rest;
  for (const HoistPeriodPoint& k : curve) {
    t.append(QCPGraphData(k.t_s, k.linearized_s));
    rest.append(QCPGraphData(k.t_s, k.theta1_eq_rad * kDegPerRad));
  }
  period_->data()->set(t, true);
  rest_->data()->set(rest, true);
  place(!curve.empty());
  if (curve.empty()) return;
  bool found = false;
  const QCPRange tr = period_->data()->valueRange(found);
  const QCPRange rr = rest_->data()->valueRange(found);
  rect_->axis(QCPAxis::atBottom)
      ->setRange(curve.front().t_s, std::max(curve.back().t_s, curve.front().t_s + 1));
  rect_->axis(QCPAxis::atLeft)->setRange(padded(tr.lower, tr.upper, 0.1));
  rect_->axis(QCPAxis::atRight)->setRange(padded(rr.lower, rr.upper, 1.0));
}

// Out of the layout, the rect and its graphs are not drawn and take no room.
void HoistPeriodGraph::place(bool in_layout) {
  QCPLayoutGrid* grid = plot_->plotLayout();
  if (in_layout && !shown_) {
    grid->addElement(row_, 0, box_);
    grid->setRowStretchFactor(row_, kRowStretch);
  } else if (!in_layout && shown_) {
    grid->take(box_);
    grid->simplify();
  }
  shown_ = in_layout;
  box_->setVisible(in_layout);
  period_->setVisible(in_layout);
  rest_->setVisible(in_layout);
}

// In the sensitivity plot's context, where its other words are.
void HoistPeriodGraph::retranslate() {
  title_->setText(QCoreApplication::translate(
      "dualcrane::SensitivityPlot", "The plant's period along the hoist (exact, linearised)"));
  rect_->axis(QCPAxis::atBottom)
      ->setLabel(
          QCoreApplication::translate("dualcrane::SensitivityPlot", "Time along the move [s]"));
  rect_->axis(QCPAxis::atLeft)
      ->setLabel(QCoreApplication::translate("dualcrane::SensitivityPlot", "Period T [s]"));
  rect_->axis(QCPAxis::atRight)
      ->setLabel(QCoreApplication::translate("dualcrane::SensitivityPlot", "Rest angle θ1 [°]"));
}

}  // namespace dualcrane
