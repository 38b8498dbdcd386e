// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cmath>

#include "dualcrane/widgets/preview_result.hpp"
#include "dualcrane/widgets/stacked_plot.hpp"

namespace dualcrane {

// Trolley displacement, velocity and acceleration: the reference against the shaped command.
class TrolleyPlot : public StackedPlot {
  Q_OBJECT

 public:
  explicit TrolleyPlot(QWidget* parent = nullptr);
  void showPreview(const PreviewResult& r);

 protected:
  void changeEvent(QEvent* e) override;

 private:
  void retranslate();
  ShaperType shaper_ = ShaperType::ZVD;
  double shaped_end_ = std::nan(""), unshaped_end_ = std::nan("");
};

}  // namespace dualcrane
