// SPDX-License-Identifier: GPL-3.0-or-later
#include "dualcrane/widgets/stacked_plot.hpp"

#include <algorithm>
#include <cmath>

#include "plot_style.hpp"
#include "theme.hpp"

namespace dualcrane {

StackedPlot::StackedPlot(int rows, QWidget* parent) : QCustomPlot(parent) {
  plot_style::style_plot(this);
  setAutoAddPlottableToLegend(false);

  // Reuse the default axis rect as row 0; the legend moves out of its inset into a line of
  // its own above the rows, next to the title.
  QCPLegend* lg = legend;
  axisRect()->insetLayout()->take(lg);
  plotLayout()->insertRow(0);
  auto* header = new QCPLayoutGrid;
  plotLayout()->addElement(0, 0, header);
  title_ = new QCPTextElement(this, QString(), QFont(font().family(), 10, QFont::Bold));
  title_->setTextColor(plot_style::kAxis.darker(140));
  title_->setTextFlags(Qt::AlignLeft | Qt::AlignVCenter);
  // Title and legend on lines of their own: side by side they collide in a narrow window.
  header->addElement(0, 0, title_);
  header->addElement(1, 0, lg);
  header->setRowSpacing(0);
  header->setMargins(QMargins(0, 0, 0, 0));
  lg->setMargins(QMargins(4, 0, 4, 0));
  lg->setVisible(true);
  lg->setFillOrder(QCPLayoutGrid::foColumnsFirst);
  lg->setBorderPen(Qt::NoPen);
  lg->setBrush(Qt::NoBrush);
  lg->setFont(QFont(font().family(), 9));
  lg->setIconSize(22, 10);
  lg->setRowSpacing(0);
  lg->setColumnSpacing(12);
  plotLayout()->setRowStretchFactor(0, 0.001);

  auto* group = new QCPMarginGroup(this);
  for (int i = 0; i < rows; ++i) {
    QCPAxisRect* rect = i == 0 ? axisRect() : new QCPAxisRect(this);
    if (i > 0) plotLayout()->addElement(i + 1, 0, rect);
    rect->setMarginGroup(QCP::msLeft | QCP::msRight, group);
    rect->setRangeDrag(Qt::Horizontal);
    rect->setRangeZoom(Qt::Horizontal);
    for (QCPAxis* a : rect->axes()) plot_style::style_axis(a);
    rect->axis(QCPAxis::atBottom)->setTickLabels(i == rows - 1);
    rects_.append(rect);
    curves_.append(QList<QCPGraph*>());
  }
  plotLayout()->setRowSpacing(4);
  // One time axis: a zoom in any row applies to all.
  for (QCPAxisRect* a : rects_) {
    for (QCPAxisRect* b : rects_) {
      if (a == b) continue;
      connect(a->axis(QCPAxis::atBottom), qOverload<const QCPRange&>(&QCPAxis::rangeChanged),
              b->axis(QCPAxis::atBottom), qOverload<const QCPRange&>(&QCPAxis::setRange));
    }
  }
  setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
  connect(this, &QCustomPlot::mouseDoubleClick, this, [this] {
    fit(t_end_);
    replot();
  });
}

QCPGraph* StackedPlot::addCurve(int r, const QPen& pen, bool in_legend) {
  QCPAxisRect* rect = rects_.at(r);
  QCPGraph* g = addGraph(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
  g->setPen(pen);
  g->setAdaptiveSampling(true);
  if (in_legend) g->addToLegend();
  curves_[r].append(g);
  return g;
}

QCPGraph* StackedPlot::curve(int r, int index) const {
  return curves_.at(r).value(index);
}
int StackedPlot::curveCount(int r) const {
  return static_cast<int>(curves_.at(r).size());
}

void StackedPlot::setTitle(const QString& text) {
  title_->setText(text);
}
QString StackedPlot::title() const {
  return title_->text();
}

void StackedPlot::setRowLabel(int r, const QString& label) {
  rects_.at(r)->axis(QCPAxis::atLeft)->setLabel(label);
}

void StackedPlot::setXLabel(const QString& label) {
  rects_.last()->axis(QCPAxis::atBottom)->setLabel(label);
}

void StackedPlot::fit(double t_end) {
  t_end_ = t_end > 0 ? t_end : 1;
  for (int r = 0; r < rowCount(); ++r) {
    rects_[r]->axis(QCPAxis::atBottom)->setRange(0, t_end_);
    bool found = false;
    QCPRange span;
    for (QCPGraph* g : curves_[r]) {
      if (!g->visible() || g->data()->isEmpty()) continue;
      bool ok = false;
      const QCPRange vr = g->getValueRange(ok, QCP::sdBoth);
      if (!ok) continue;
      span = found ? QCPRange(std::min(span.lower, vr.lower), std::max(span.upper, vr.upper)) : vr;
      found = true;
    }
    QCPAxis* y = rects_[r]->axis(QCPAxis::atLeft);
    if (!found) {
      y->setRange(-1, 1);
      continue;
    }
    double pad = 0.08 * span.size();
    if (pad <= 1e-12 * std::max(1.0, std::abs(span.center()))) {
      pad = std::max(1e-3, 0.05 * std::abs(span.center()));
    }
    y->setRange(span.lower - pad, span.upper + pad);
  }
}

void StackedPlot::setMarkerLine(int id, double t, const QPen& pen, const QString& label) {
  auto& lines = markers_[id];
  if (lines.isEmpty()) {
    for (QCPAxisRect* rect : rects_) {
      auto* line = new QCPItemStraightLine(this);
      line->setClipAxisRect(rect);
      line->setClipToAxisRect(true);
      for (QCPItemPosition* p : {line->point1, line->point2}) {
        p->setAxisRect(rect);
        p->setAxes(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
        p->setTypeX(QCPItemPosition::ptPlotCoords);
        p->setTypeY(QCPItemPosition::ptAxisRectRatio);
      }
      lines.append(line);
    }
    auto* text = new QCPItemText(this);
    QCPAxisRect* top = rects_.first();
    text->setClipAxisRect(top);
    text->position->setAxisRect(top);
    text->position->setAxes(top->axis(QCPAxis::atBottom), top->axis(QCPAxis::atLeft));
    text->position->setTypeX(QCPItemPosition::ptPlotCoords);
    text->position->setTypeY(QCPItemPosition::ptAxisRectRatio);
    text->setPositionAlignment(Qt::AlignLeft | Qt::AlignTop);
    text->setPadding(QMargins(4, 2, 4, 2));
    text->setFont(QFont(font().family(), 8));
    text->setBrush(theme::kLegendBack);
    marker_labels_[id] = text;
  }
  const bool on = std::isfinite(t);
  for (QCPItemStraightLine* line : lines) {
    line->setVisible(on);
    line->setPen(pen);
    line->point1->setCoords(on ? t : 0, 0);
    line->point2->setCoords(on ? t : 0, 1);
  }
  QCPItemText* text = marker_labels_[id];
  text->setVisible(on && !label.isEmpty());
  text->setColor(pen.color());
  text->setText(label);
  // Low in the top row, where a finished move leaves the curves flat.
  text->position->setCoords(on ? t : 0, 0.62 + 0.12 * id);
}

void set_curve(QCPGraph* g, const QVector<double>& t, const QVector<double>& y) {
  QVector<QCPGraphData> d(std::min(t.size(), y.size()));
  for (qsizetype i = 0; i < d.size(); ++i) d[i] = QCPGraphData(t[i], y[i]);
  g->data()->set(d, true);
}

}  // namespace dualcrane
