// SPDX-License-Identifier: GPL-3.0-or-later
#include "dualcrane/widgets/trolley_plot.hpp"

#include "display_names.hpp"
#include "plot_style.hpp"

namespace dualcrane {

using namespace plot_style;

TrolleyPlot::TrolleyPlot(QWidget* parent) : PreviewPlot(3, QStringLiteral("trolleyPlot"), parent) {
  retranslate();
}

void TrolleyPlot::showPreview(const PreviewResult& r) {
  showShapedPairs(r, {[](const SimResult&, const SimSample& x) { return x.x1; },
                      [](const SimResult&, const SimSample& x) { return x.v1; },
                      [](const SimResult&, const SimSample& x) { return x.a1; }});
  unshaped_end_ = r.unshaped.sim.metrics.move_end;
  shaped_end_ = r.shaped.sim.metrics.move_end;
  retranslate();
  fit(r.config.simulation.duration);
}

void TrolleyPlot::retranslate() {
  setTitle(tr("Trolley motion (both trolleys follow the same displacement)"));
  curve(0, 0)->setName(tr("Unshaped reference"));
  curve(0, 1)->setName(tr("Shaped: %1").arg(shaper_display_name(shaper_)));
  setRowLabel(0, tr("Position x [m]"));
  setRowLabel(1, tr("Velocity v [m/s]"));
  setRowLabel(2, tr("Acceleration a [m/s²]"));
  setXLabel(tr("Time t [s]"));
  setMarkerLine(0, shaped_end_, pen(kShaped, 1, Qt::DashLine),
                tr("shaped move ends %1 s").arg(shaped_end_, 0, 'f', 2));
  setMarkerLine(1, unshaped_end_, pen(kUnshaped, 1, Qt::DashLine),
                tr("unshaped ends %1 s").arg(unshaped_end_, 0, 'f', 2));
}

}  // namespace dualcrane
