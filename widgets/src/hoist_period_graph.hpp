// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <vector>

#include "dualcrane/hoist_periods.hpp"

class QCPAxisRect;
class QCPGraph;
class QCPLayoutGrid;
class QCPTextElement;
class QCustomPlot;

namespace dualcrane {

// The period along the hoist, under the sensitivity curve of a hoisting case: the plant's exact
// linearised period (left axis) and its rest angle θ1 (right axis) against the move's time. It
// is the plot's layout row `row` while there is a curve, and out of the layout otherwise, so a
// case without hoisting shows the sensitivity plot alone.
class HoistPeriodGraph {
 public:
  HoistPeriodGraph(QCustomPlot* plot, int row);
  ~HoistPeriodGraph();
  HoistPeriodGraph(const HoistPeriodGraph&) = delete;
  HoistPeriodGraph& operator=(const HoistPeriodGraph&) = delete;

  void show(const std::vector<HoistPeriodPoint>& curve);  // empty: taken out of the layout
  void retranslate();
  bool shown() const { return shown_; }
  QCPGraph* period() const { return period_; }  // t [s] -> T [s]
  QCPGraph* rest() const { return rest_; }      // t [s] -> θ1 at rest [°]

 private:
  void place(bool in_layout);

  QCustomPlot* plot_;
  int row_;
  QCPAxisRect* rect_ = nullptr;
  QCPLayoutGrid* box_ = nullptr;  // the title over the rect
  QCPTextElement* title_ = nullptr;
  QCPGraph* period_ = nullptr;
  QCPGraph* rest_ = nullptr;
  bool shown_ = false;
};

}  // namespace dualcrane
