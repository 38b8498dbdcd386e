// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "preview_result.hpp"
#include "stacked_plot.hpp"

namespace dualcrane {

// Rope tensions T1, T2 (each crane's hook load) in kN, against the static load at rest and,
// for a rated crane, its limit (rated load x tandem derating) with the worst excess marked.
class TensionPlot : public StackedPlot {
  Q_OBJECT

 public:
  explicit TensionPlot(QWidget* parent = nullptr);
  void showPreview(const PreviewResult& r);

 protected:
  void changeEvent(QEvent* e) override;

 private:
  void retranslate();
  ShaperType shaper_ = ShaperType::ZVD;
  bool slack_ = false;
  int over_limit_ = 0;  // cranes whose predicted hook load exceeds their limit
};

}  // namespace dualcrane
