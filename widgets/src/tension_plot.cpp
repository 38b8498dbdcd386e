// SPDX-License-Identifier: GPL-3.0-or-later
#include "dualcrane/widgets/tension_plot.hpp"

#include <algorithm>
#include <cmath>

#include "display_names.hpp"
#include "dualcrane/hook_loads.hpp"
#include "plot_style.hpp"
#include "theme.hpp"

namespace dualcrane {

using namespace plot_style;

namespace {
constexpr double kKiloNewton = 1e-3;
}

TensionPlot::TensionPlot(QWidget* parent) : PreviewPlot(2, QStringLiteral("tensionPlot"), parent) {
  for (int r = 0; r < 2; ++r) {
    addCurve(r, pen(kReference, 1.0, Qt::DashLine), r == 0);
    // The crane's hook-load limit (rating x tandem derating), and where the shaped move
    // predicts the load above it (its worst instant), when the crane is rated.
    addCurve(r, pen(theme::kError, 1.5, Qt::DashDotLine), r == 0);
    QCPGraph* over = addCurve(r, pen(theme::kError, 2.0), r == 0);
    over->setLineStyle(QCPGraph::lsNone);
    over->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssCrossCircle, 11));
    // What the drives' hook_load registers read in the latest run.
    addCurve(r, pen(theme::kMarker, 2.0, theme::kMeasuredStyle), r == 0);
  }
  retranslate();
}

void TensionPlot::addMeasured(const QVector<DriveSample>& batch) {
  bool added = false;
  for (const DriveSample& d : batch) {
    if (!std::isfinite(d.hook_load_n[0]) && !std::isfinite(d.hook_load_n[1])) continue;
    if (d.t_s < measured_t_) {
      for (int row = 0; row < 2; ++row) curve(row, kMeasuredCurve)->data()->clear();
    }
    measured_t_ = d.t_s;
    for (int row = 0; row < 2; ++row) {
      const double n = d.hook_load_n[static_cast<std::size_t>(row)];
      if (std::isfinite(n)) curve(row, kMeasuredCurve)->addData(d.t_s, n * kKiloNewton);
    }
    added = true;
  }
  if (!added) return;
  // A jog, or a move that outlasts the preview, widens the time axis.
  fit(std::max(preview_end_, measured_t_));
  replot(rpQueuedReplot);
}

void TensionPlot::showPreview(const PreviewResult& r) {
  showShapedPairs(r,
                  {[](const SimResult&, const SimSample& x) { return x.tension1 * kKiloNewton; },
                   [](const SimResult&, const SimSample& x) { return x.tension2 * kKiloNewton; }});
  // The first sample is the run's initial state, at rest: the static hook loads.
  const auto& samples = r.shaped.sim.samples;
  const double end = r.config.simulation.duration;
  for (int row = 0; row < 2; ++row) {
    QCPGraph* g = curve(row, 2);
    g->data()->clear();
    if (samples.empty()) continue;
    const double v = (row == 0 ? samples.front().tension1 : samples.front().tension2) * kKiloNewton;
    g->addData(0.0, v);
    g->addData(end, v);
  }
  // Each rated crane's limit over the move, and the worst excess of the shaped move's load.
  HookLoadSeries series;
  series.rating = r.config.crane.rating;
  for (const SimSample& x : samples) {
    series.t_s.push_back(x.t);
    series.load[0].push_back(x.tension1);
    series.load[1].push_back(x.tension2);
  }
  for (int row = 0; row < 2; ++row) {
    series.limit[static_cast<std::size_t>(row)] = hook_load_limit(series.rating, row);
    QCPGraph* g = curve(row, 3);
    g->data()->clear();
    curve(row, 4)->data()->clear();
    if (const auto lim = series.limit[static_cast<std::size_t>(row)]) {
      g->addData(0.0, *lim * kKiloNewton);
      g->addData(end, *lim * kKiloNewton);
    }
  }
  over_limit_ = 0;
  for (const HookLoadExcess& e : hook_load_excesses(series)) {
    curve(e.crane, 4)->addData(e.at_s, e.load * kKiloNewton);
    ++over_limit_;
  }
  slack_ = r.shaped.sim.metrics.slack_rope || r.unshaped.sim.metrics.slack_rope;
  retranslate();
  preview_end_ = end;
  fit(std::max(end, measured_t_));
}

void TensionPlot::retranslate() {
  setTitle(slack_ ? tr("Hook loads — ⚠ a rope goes slack (tension ≤ 0)")
           : over_limit_ > 0
               ? tr("Hook loads — ⚠ %n crane(s) above rating × derating", nullptr, over_limit_)
               : tr("Hook loads: rope tensions of crane 1 and crane 2"));
  curve(0, 0)->setName(tr("Unshaped"));
  curve(0, 1)->setName(tr("Shaped: %1").arg(shaper_display_name(shaper_)));
  curve(0, 2)->setName(tr("Static load"));
  curve(0, 3)->setName(tr("Limit: rating × derating"));
  curve(0, 4)->setName(tr("Above the limit (worst)"));
  curve(0, kMeasuredCurve)->setName(tr("Measured by the drives"));
  setRowLabel(0, tr("T1 [kN]"));
  setRowLabel(1, tr("T2 [kN]"));
  setXLabel(tr("Time t [s]"));
}

}  // namespace dualcrane
