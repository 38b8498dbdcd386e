// SPDX-License-Identifier: GPL-3.0-or-later
#include "dualcrane/widgets/preview_plot.hpp"

#include <QEvent>

#include "plot_style.hpp"
#include "run_series.hpp"

namespace dualcrane {

PreviewPlot::PreviewPlot(int rows, const QString& object_name, QWidget* parent)
    : StackedPlot(rows, parent) {
  setObjectName(object_name);
  for (int row = 0; row < rows; ++row) {
    addCurve(row, plot_style::pen(plot_style::kUnshaped, 1.3), row == 0);
    addCurve(row, plot_style::pen(plot_style::kShaped, 2.0), row == 0);
  }
}

void PreviewPlot::showShapedPairs(const PreviewResult& r,
                                  std::initializer_list<RunColumn> columns) {
  shaper_ = r.config.shaper.type;
  const SimResult* runs[2] = {&r.unshaped.sim, &r.shaped.sim};
  for (int k = 0; k < 2; ++k) {
    const SimResult& s = *runs[k];
    const QVector<double> t = run_times(s);
    int row = 0;
    for (const RunColumn& column : columns) {
      set_curve(curve(row++, k), t,
                run_column(s, [&](const SimSample& x) { return column(s, x); }));
    }
  }
}

void PreviewPlot::changeEvent(QEvent* e) {
  if (e->type() == QEvent::LanguageChange) {
    retranslate();
    replot(rpQueuedReplot);
  }
  StackedPlot::changeEvent(e);
}

}  // namespace dualcrane
