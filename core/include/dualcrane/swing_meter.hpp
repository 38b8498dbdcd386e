// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstddef>
#include <limits>

// The swing a run leaves, measured from the rope-angle readings as they arrive (one per
// controller cycle): no model, no knowledge of the equilibrium angle or of the sensor's bias.
// The reference is the first reading, taken with the load hanging still before the move; the
// residual is the amplitude of the free swing since the trolleys last moved, about wherever it
// settles (the equilibrium angle changes with the spacing, and a sensor's bias cancels).
//
// The amplitude comes from the variance of the readings, not their peak-to-peak: a sinusoid of
// amplitude A has variance A^2/2, white sensor noise of sigma adds sigma^2, and the variance of
// successive differences measures that noise (2 sigma^2; the swing itself, sampled at many
// readings per period, adds almost nothing to it). So A = sqrt(2 (var - var_diff / 2)). Half
// the peak-to-peak would report ~3 sigma of noise as swing: 0.15 deg for a 0.05 deg sensor.
namespace dualcrane {

class SwingMeter {
 public:
  // One reading [deg] at time t [s]; `trolleys_moving` = either trolley faster than standstill.
  void add(double t_s, double theta_deg, bool trolleys_moving);

  std::size_t readings() const { return readings_; }
  // max |theta - first reading| over the run [deg]; 0 before two readings.
  double max_swing_deg() const { return max_swing_; }
  // Swing amplitude since the trolleys last moved [deg], noise removed (see above); NaN while
  // they move or before two readings at rest.
  double residual_swing_deg() const;
  // Half the peak-to-peak over the same readings, noise included [deg].
  double residual_peak_deg() const;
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
  // Since the trolleys stopped: readings, their sum and squares about the first one (shifted
  // sums keep the variance exact when the angle is large and the swing small), and the squares
  // of successive differences.
  std::size_t rest_n_ = 0;
  double rest_first_ = 0, rest_sum_ = 0, rest_sq_ = 0, rest_prev_ = 0, rest_dsq_ = 0;
};

}  // namespace dualcrane
