// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <functional>
#include <initializer_list>

#include "dualcrane/shaper.hpp"
#include "dualcrane/widgets/preview_result.hpp"
#include "dualcrane/widgets/stacked_plot.hpp"

namespace dualcrane {

// What the preview's plots (trolley motion, swing, rope tensions) have in common: every row
// shows the unshaped run against the shaped one, the shaper's name is in the legend, and the
// texts follow the language. Each row's first two curves are the unshaped run (curve 0) and the
// shaped one (curve 1), the first row's in the legend; a plot adds any further curves, says what
// it draws in showPreview() and its texts in retranslate(), which its constructor calls once its
// curves exist.
class PreviewPlot : public StackedPlot {
  Q_OBJECT

 public:
  PreviewPlot(int rows, const QString& object_name, QWidget* parent);
  virtual void showPreview(const PreviewResult& r) = 0;

 protected:
  void changeEvent(QEvent* e) override;
  virtual void retranslate() = 0;
  // A value of a run's sample in its row's unit; the run is given for what is relative to it
  // (the swing's equilibrium).
  using RunColumn = std::function<double(const SimResult& run, const SimSample& x)>;
  // Both runs of the preview on each row's pair (row i from columns[i]) and its shaper kept for
  // the legend.
  void showShapedPairs(const PreviewResult& r, std::initializer_list<RunColumn> columns);

  ShaperType shaper_ = ShaperType::ZVD;  // the shaper of the preview shown
};

}  // namespace dualcrane
