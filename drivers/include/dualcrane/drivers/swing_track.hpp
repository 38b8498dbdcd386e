// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <deque>
#include <optional>
#include <utility>

#include "dualcrane/drivers/motion_plan.hpp"

namespace dualcrane::drivers::detail {

// One rope's swing readings over the last kSwingWindow_s, each a mean of the last few raw
// readings (kAverage: 50-100 ms, a hundredth of a swing period, divides the sensor's noise by
// about 2 and leaves the swing as it is). The extremes are kept as the readings arrive
// (monotonic queues), so the controller's snapshot, taken every cycle, reads them without going
// over the window's thousand readings.
class SwingTrack {
 public:
  static constexpr std::size_t kAverage = 5;

  void add(double t_s, double theta_deg);
  void clear() { *this = SwingTrack{}; }
  std::optional<SwingWindow> window() const;

 private:
  std::deque<double> raw_;  // the last kAverage raw readings [deg]
  double raw_sum_ = 0;
  std::deque<double> times_;                       // of the averaged readings in the window
  std::deque<std::pair<double, double>> lo_, hi_;  // (t, mean): increasing, resp. decreasing
};

}  // namespace dualcrane::drivers::detail
