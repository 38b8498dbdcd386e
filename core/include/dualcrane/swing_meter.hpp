// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstddef>
#include <limits>

// The swing a run leaves, measured from the rope-angle readings as they arrive (one per
// controller cycle): no model, no knowledge of the equilibrium angle or of the sensor's bias.
// The reference is the first reading, taken with the load hanging still before the move; the
// residual is half the peak-to-peak of the readings since the trolleys last moved, i.e. the
// amplitude of the free swing about wherever it settles (the equilibrium angle changes with the
// spacing, and a sensor's bias cancels).
namespace dualcrane {

class SwingMeter {
 public:
  // One reading [deg] at time t [s]; `trolleys_moving` = either trolley faster than standstill.
  void add(double t_s, double theta_deg, bool trolleys_moving);

  std::size_t readings() const { return readings_; }
  // max |theta - first reading| over the run [deg]; 0 before two readings.
  double max_swing_deg() const { return max_swing_; }
  // Half peak-to-peak since the trolleys last moved [deg]; NaN while they move or before any
  // reading at rest.
  double residual_swing_deg() const;
  // How long the residual has been observed [s] (it is an amplitude only once this covers a
  // swing period or more).
  double residual_window_s() const;
  // The last instant the trolleys moved (NaN: never seen moving).
  double last_moving_s() const { return last_moving_; }

 private:
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  std::size_t readings_ = 0;
  double reference_ = kNaN, max_swing_ = 0;
  double last_moving_ = kNaN;
  double rest_lo_ = kNaN, rest_hi_ = kNaN, rest_from_ = kNaN, rest_to_ = kNaN;
};

}  // namespace dualcrane
