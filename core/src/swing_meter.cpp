// SPDX-License-Identifier: GPL-3.0-or-later
#include "dualcrane/swing_meter.hpp"

#include <algorithm>
#include <cmath>

namespace dualcrane {

void SwingMeter::add(double t_s, double theta_deg, bool trolleys_moving) {
  if (!std::isfinite(theta_deg) || !std::isfinite(t_s)) return;  // no reading this cycle
  ++readings_;
  if (std::isnan(reference_)) reference_ = theta_deg;
  max_swing_ = std::max(max_swing_, std::fabs(theta_deg - reference_));
  if (trolleys_moving) {
    last_moving_ = t_s;
    rest_lo_ = rest_hi_ = rest_from_ = rest_to_ = kNaN;
    rest_n_ = 0;
    rest_sum_ = rest_sq_ = rest_dsq_ = 0;
    return;
  }
  if (std::isnan(rest_from_)) {
    rest_from_ = t_s;
    rest_lo_ = rest_hi_ = theta_deg;
    rest_first_ = rest_prev_ = theta_deg;
  }
  const double y = theta_deg - rest_first_;
  ++rest_n_;
  rest_sum_ += y;
  rest_sq_ += y * y;
  rest_dsq_ += (theta_deg - rest_prev_) * (theta_deg - rest_prev_);
  rest_prev_ = theta_deg;
  rest_to_ = t_s;
  rest_lo_ = std::min(rest_lo_, theta_deg);
  rest_hi_ = std::max(rest_hi_, theta_deg);
}

double SwingMeter::residual_swing_deg() const {
  if (rest_n_ < 2) return kNaN;
  const double n = static_cast<double>(rest_n_);
  const double mean = rest_sum_ / n;
  const double var = std::max(0.0, rest_sq_ / n - mean * mean);
  const double noise_var = 0.5 * rest_dsq_ / (n - 1);  // (n - 1) differences
  return std::sqrt(2.0 * std::max(0.0, var - noise_var));
}

double SwingMeter::residual_peak_deg() const {
  return std::isnan(rest_from_) ? kNaN : 0.5 * (rest_hi_ - rest_lo_);
}

double SwingMeter::residual_window_s() const {
  return std::isnan(rest_from_) ? 0.0 : rest_to_ - rest_from_;
}

}  // namespace dualcrane
