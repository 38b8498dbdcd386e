// SPDX-License-Identifier: GPL-3.0-or-later
#include "dualcrane/widgets/sensitivity_plot.hpp"

#include <QEvent>
#include <algorithm>

#include "display_names.hpp"
#include "dualcrane/widgets/number_text.hpp"
#include "hoist_period_graph.hpp"
#include "plot_style.hpp"
#include "theme.hpp"

namespace dualcrane {

using namespace plot_style;

namespace {
constexpr double kPercent = 100.0;
// The operating point's label: first 4 % above the point, never above 95 %, tried in steps.
constexpr double kLabelLift = 4.0, kLabelTop = 95.0, kLabelStep = 5.0;

QRectF rect_of(const QCPItemText* t) {
  return QRectF(t->topLeft->pixelPosition(), t->bottomRight->pixelPosition()).normalized();
}
}  // namespace

SensitivityPlot::SensitivityPlot(QWidget* parent) : QCustomPlot(parent) {
  setObjectName(QStringLiteral("sensitivityPlot"));
  style_plot(this);
  for (QCPAxis* a : axisRect()->axes()) style_axis(a);
  plotLayout()->insertRow(0);
  title_ = new QCPTextElement(this, QString(), QFont(font().family(), 10, QFont::Bold));
  title_->setTextColor(kAxis.darker(140));
  plotLayout()->addElement(0, 0, title_);
  setAutoAddPlottableToLegend(false);
  legend->setVisible(true);
  legend->setBorderPen(pen(kGrid.darker(120), 1));
  legend->setBrush(theme::kLegendBack);
  legend->setFont(QFont(font().family(), 9));
  axisRect()->insetLayout()->setInsetAlignment(0, Qt::AlignTop | Qt::AlignRight);

  others_legend_ = addGraph();
  others_legend_->setPen(pen(theme::kOtherShapers, 1.2));
  others_legend_->addToLegend();
  chosen_ = addGraph();
  chosen_->setPen(pen(plot_style::kShaped, 2.4));
  chosen_->addToLegend();
  point_ = addGraph();
  point_->setLineStyle(QCPGraph::lsNone);
  point_->setScatterStyle(
      QCPScatterStyle(QCPScatterStyle::ssCircle, pen(kMarker, 2), QBrush(Qt::white), 10));
  point_->addToLegend();

  operating_line_ = new QCPItemStraightLine(this);
  operating_line_->setPen(pen(kMarker, 1.2, Qt::DashLine));
  vtol_line_ = new QCPItemStraightLine(this);
  vtol_line_->setPen(pen(kReference, 1, Qt::DotLine));
  label_ = new QCPItemText(this);
  label_->setPositionAlignment(Qt::AlignLeft | Qt::AlignBottom);
  label_->setColor(kMarker.darker(120));
  label_->setFont(QFont(font().family(), 9));
  label_->setPadding(QMargins(6, 2, 6, 4));
  label_->setBrush(theme::kLegendBack);

  xAxis->setRange(0, 2);
  yAxis->setRange(-4, 105);
  setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
  axisRect()->setRangeDrag(Qt::Horizontal);
  axisRect()->setRangeZoom(Qt::Horizontal);
  // Text sizes in pixels are known once the layout is: labels are settled then, before drawing.
  connect(this, &QCustomPlot::afterLayout, this, &SensitivityPlot::avoidOverlaps);
  hoist_ = std::make_unique<HoistPeriodGraph>(this, 2);  // under the title and the curves
  retranslate();
}

SensitivityPlot::~SensitivityPlot() = default;

bool SensitivityPlot::showsHoistPeriods() const {
  return hoist_->shown();
}
QCPGraph* SensitivityPlot::hoistPeriodCurve() const {
  return hoist_->period();
}
QCPGraph* SensitivityPlot::hoistRestCurve() const {
  return hoist_->rest();
}

void SensitivityPlot::showPreview(const PreviewResult& r) {
  shaper_ = r.config.shaper.type;
  vtol_ = r.config.shaper.vtol;
  uses_vtol_ = shaper_uses_vtol(shaper_);
  reference_period_ = r.shaped.reference_period_s;
  // A custom sequence with no reference period has no ratio to mark.
  ratio_ =
      shaper_ == ShaperType::Custom && !(reference_period_ > 0) ? std::nan("") : r.frequency_ratio;
  vibration_ = r.vibration_at_operating_point;

  int other = 0;
  other_types_.clear();
  double x_max = 2.0;
  chosen_->data()->clear();
  for (const ComparisonRow& row : r.comparison) {
    if (row.sensitivity.empty()) continue;
    QVector<QCPGraphData> d;
    d.reserve(static_cast<qsizetype>(row.sensitivity.size()));
    for (const SensitivityPoint& p : row.sensitivity) {
      d.append(QCPGraphData(p.frequency_ratio, p.vibration * kPercent));
    }
    x_max = std::max(x_max, row.sensitivity.back().frequency_ratio);
    QCPGraph* g = nullptr;
    if (row.type == shaper_) {
      g = chosen_;
    } else {
      if (other >= others_.size()) {
        auto* extra = addGraph();
        extra->setPen(pen(theme::kOtherShapers, 1.2));
        // Behind the chosen curve.
        extra->setLayer(QStringLiteral("grid"));
        others_.append(extra);
        auto* text = new QCPItemText(this);
        text->setFont(QFont(font().family(), 8));
        text->setColor(theme::kOtherShapers.darker(160));
        text->setPadding(QMargins(2, 0, 2, 0));
        text->setClipToAxisRect(true);
        other_labels_.append(text);
      }
      g = others_[other];
      g->setVisible(true);
      other_types_.resize(static_cast<std::size_t>(other + 1));
      other_types_[static_cast<std::size_t>(other)] = row.type;
      ++other;
    }
    g->data()->set(d, true);
  }
  for (int i = other; i < others_.size(); ++i) {
    others_[i]->setVisible(false);
    other_labels_[i]->setVisible(false);
  }
  placeOtherLabels(other);

  point_->data()->clear();
  const bool shaped = shaper_ != ShaperType::Unshaped && std::isfinite(ratio_);
  if (shaped) point_->addData(ratio_, vibration_ * kPercent);
  operating_line_->setVisible(shaped);
  operating_line_->point1->setCoords(shaped ? ratio_ : 1, 0);
  operating_line_->point2->setCoords(shaped ? ratio_ : 1, 1);
  vtol_line_->setVisible(uses_vtol_);
  vtol_line_->point1->setCoords(0, vtol_ * kPercent);
  vtol_line_->point2->setCoords(1, vtol_ * kPercent);
  label_->setVisible(shaped);
  label_->position->setCoords(shaped ? ratio_ : 1,
                              std::min(kLabelTop, vibration_ * kPercent + kLabelLift));
  xAxis->setRange(0, x_max);
  yAxis->setRange(-4, 105);
  hoist_->show(r.hoist_periods);
  retranslate();
}

// Each grey curve named where it is alone: curve k of n where it first climbs through its own
// level (15 % … 85 %) above ω/ωd = 1, so the names sit on different heights and, since the
// shapers differ in how wide their notch is, mostly at different ratios too. A curve that
// never crosses its level (the unshaped 100 %) is named at its middle.
void SensitivityPlot::placeOtherLabels(int count) {
  label_home_.assign(static_cast<std::size_t>(count), -1);
  for (int k = 0; k < count; ++k) {
    const QCPGraph* g = others_[k];
    QCPItemText* text = other_labels_[k];
    const double level = count > 1 ? 15.0 + 70.0 * k / (count - 1) : 50.0;
    int home = -1;
    double py = std::nan("");
    for (auto it = g->data()->constBegin(); it != g->data()->constEnd(); ++it) {
      if (it->key > 1.0 && std::isfinite(py) && py < level && it->value >= level) {
        home = static_cast<int>(it - g->data()->constBegin());
        break;
      }
      py = it->value;
    }
    if (home < 0 && !g->data()->isEmpty()) home = g->data()->size() / 2;
    label_home_[static_cast<std::size_t>(k)] = home;
    if (home >= 0) {
      const auto at = g->data()->constBegin() + home;
      text->position->setCoords(at->key, at->value);
    }
    text->setPositionAlignment(Qt::AlignLeft | Qt::AlignVCenter);
    text->setVisible(home >= 0);
  }
}

// Where a name cannot sit where placeOtherLabels put it (over the legend, the operating
// point or its label or a name already placed, or cut by the axes; Chinese names and a small plot
// make that likelier), it moves along its own curve to the nearest point where it is free.
// The operating point's label goes left of its line when the right is taken.
void SensitivityPlot::avoidOverlaps() {
  const QRectF area = axisRect()->rect();
  QList<QRectF> taken;
  if (legend->visible()) taken << legend->outerRect();
  if (!point_->data()->isEmpty()) {
    // The operating point's marker: a name on it would hide where the plant is.
    const QPointF at(xAxis->coordToPixel(point_->data()->constBegin()->key),
                     yAxis->coordToPixel(point_->data()->constBegin()->value));
    const double r = point_->scatterStyle().size() / 2 + 2;
    taken << QRectF(at.x() - r, at.y() - r, 2 * r, 2 * r);
  }
  const auto is_free = [&](const QRectF& r) {
    if (!area.contains(r)) return false;
    for (const QRectF& t : taken) {
      if (r.intersects(t)) return false;
    }
    return true;
  };
  if (label_->visible()) {
    // Right of the line, left of it, or centred over it; higher up the line when all three
    // are taken. Nowhere free (a tiny plot): centred at its first height.
    const double x = label_->position->coords().x();
    const double y0 = label_->position->coords().y();
    const Qt::Alignment sides[] = {Qt::AlignLeft | Qt::AlignBottom,
                                   Qt::AlignRight | Qt::AlignBottom,
                                   Qt::AlignHCenter | Qt::AlignBottom};
    bool placed = false;
    for (double y = y0; !placed && y <= kLabelTop; y += kLabelStep) {
      for (Qt::Alignment a : sides) {
        label_->position->setCoords(x, y);
        label_->setPositionAlignment(a);
        if (is_free(rect_of(label_))) {
          placed = true;
          break;
        }
      }
    }
    if (!placed) {
      label_->position->setCoords(x, y0);
      label_->setPositionAlignment(Qt::AlignHCenter | Qt::AlignBottom);
    }
    taken << rect_of(label_);
  }
  for (int k = 0; k < static_cast<int>(label_home_.size()); ++k) {
    QCPItemText* text = other_labels_[k];
    const int home = label_home_[static_cast<std::size_t>(k)];
    if (!text->visible() || home < 0) continue;
    const QCPGraph* g = others_[k];
    const int n = g->data()->size();
    const auto place = [&](int i) {
      const auto at = g->data()->constBegin() + i;
      text->position->setCoords(at->key, at->value);
    };
    place(home);
    // Outward from home, alternately right and left, one data point at a time.
    bool placed = is_free(rect_of(text));
    for (int step = 1; !placed && step < n; ++step) {
      for (int i : {home + step, home - step}) {
        if (i < 0 || i >= n) continue;
        place(i);
        if (is_free(rect_of(text))) {
          placed = true;
          break;
        }
      }
    }
    if (!placed) place(home);  // nowhere free: where it belongs
    taken << rect_of(text);
  }
}

QList<QCPItemText*> SensitivityPlot::otherLabels() const {
  QList<QCPItemText*> out;
  for (int i = 0; i < static_cast<int>(other_types_.size()) && i < other_labels_.size(); ++i) {
    if (other_labels_[i]->visible()) out << other_labels_[i];
  }
  return out;
}

void SensitivityPlot::retranslate() {
  for (std::size_t i = 0; i < other_types_.size(); ++i) {
    other_labels_[static_cast<int>(i)]->setText(shaper_display_name(other_types_[i]));
  }
  const bool custom = shaper_ == ShaperType::Custom;
  if (!custom) {
    title_->setText(tr("Sensitivity of the %1 shaper: residual vibration against frequency error")
                        .arg(shaper_display_name(shaper_)));
    xAxis->setLabel(tr("Frequency ratio ω / ωd (plant / design)"));
  } else if (reference_period_ > 0) {
    // Short: the plot is narrow beside the docks, and T is what the title must keep.
    title_->setText(tr("%1 shaper: sensitivity around T = %2 s")
                        .arg(shaper_display_name(shaper_))
                        .arg(reference_period_, 0, 'f', 3));
    xAxis->setLabel(tr("Frequency ratio ω / ωr (plant / reference)"));
  } else {
    title_->setText(
        tr("%1 shaper: no period to judge it against").arg(shaper_display_name(shaper_)));
    xAxis->setLabel(tr("Frequency ratio ω / ωr (plant / reference)"));
  }
  yAxis->setLabel(tr("Residual vibration V [%]"));
  chosen_->setName(shaper_display_name(shaper_));
  others_legend_->setName(tr("Other shapers"));
  point_->setName(tr("Operating point"));
  hoist_->retranslate();
  if (std::isfinite(ratio_)) {
    label_->setText((custom ? tr("ω/ωr = %1, V = %2 %") : tr("ω/ωd = %1, V = %2 %"))
                        .arg(shown_number(ratio_, 4), shown_number(vibration_ * kPercent)));
  }
}

void SensitivityPlot::changeEvent(QEvent* e) {
  if (e->type() == QEvent::LanguageChange) {
    retranslate();
    replot(rpQueuedReplot);
  }
  QCustomPlot::changeEvent(e);
}

}  // namespace dualcrane
