// SPDX-License-Identifier: GPL-3.0-or-later
#include <algorithm>
#include <cmath>

#include "dualcrane/params.hpp"
#include "dualcrane/trajectory.hpp"
#include "range_messages.hpp"

namespace dualcrane {
namespace {

// The contract's "complete" for an asymptotic profile: within 1 um of the end position.
constexpr double kSettledDistance = 1e-6;

class Exponential final : public Trajectory {
 public:
  // Its acceleration jumps from 0 to 2 alpha beta at 0, and is smooth after.
  Exponential(double alpha, double beta) : alpha_(alpha), beta_(beta) { set_breakpoints({0.0}); }

  double position(double t) const override {
    return t < 0 ? 0.0 : -alpha_ * std::expm1(-beta_ * t * t);  // expm1: no cancellation near 0
  }
  double velocity(double t) const override {
    return t < 0 ? 0.0 : 2 * alpha_ * beta_ * t * std::exp(-beta_ * t * t);
  }
  // Right-continuous at 0, where it jumps from 0 to 2 alpha beta.
  double acceleration(double t) const override {
    if (t < 0) return 0.0;
    const double bt2 = beta_ * t * t;
    return 2 * alpha_ * beta_ * std::exp(-bt2) * (1 - 2 * bt2);
  }
  Kinematics state(double t) const override {
    if (t < 0) return {};
    const double bt2 = beta_ * t * t;
    const double e = std::exp(-bt2);  // shared by velocity and acceleration
    return {-alpha_ * std::expm1(-bt2), 2 * alpha_ * beta_ * t * e,
            2 * alpha_ * beta_ * e * (1 - 2 * bt2)};
  }
  double duration() const override {
    const double ratio = std::abs(alpha_) / kSettledDistance;
    return ratio <= 1 ? 0.0 : std::sqrt(std::log(ratio) / beta_);
  }
  // |v| = 2 |alpha| beta t exp(-beta t^2) peaks at tp = 1 / sqrt(2 beta) and falls after it.
  // Beyond tp, f(t) = log(|v(t)| / speed) = log(2 |alpha| beta t / speed) - beta t^2 is concave
  // and decreasing, so Newton's method from a point past its root stays past it and converges
  // onto it from above: every iterate is a valid bound.
  double stopped_after(double speed) const override {
    const double bound = duration();
    if (!(speed > 0)) return bound;
    const double k = 2 * std::abs(alpha_) * beta_ / speed;
    const double tp = 1 / std::sqrt(2 * beta_);
    auto f = [&](double t) { return std::log(k * t) - beta_ * t * t; };
    if (!(f(tp) > 0)) return 0.0;  // never faster than speed
    double t = tp;
    while (t < bound && f(t) >= 0) t *= 2;
    if (t >= bound) {
      if (f(bound) >= 0) return bound;  // still faster at the 1 um end
      t = bound;
    }
    for (int i = 0; i < 50; ++i) {
      const double next = t - f(t) / (1 / t - 2 * beta_ * t);
      if (!(next < t)) break;  // converged (rounding no longer moves it down)
      t = next;
    }
    // A relative hair of margin for the rounding of f near its root.
    return std::min(bound, t * (1 + 1e-9));
  }
  double final_position() const override { return alpha_; }
  std::string describe() const override {
    return "exponential alpha=" + range_messages::number_text(alpha_) +
           " m beta=" + range_messages::number_text(beta_) + " 1/s^2";
  }

 private:
  double alpha_, beta_;
};

}  // namespace

TrajectoryPtr make_exponential(double alpha, double beta) {
  require_move_param("alpha", alpha);
  require_move_param("beta", beta);
  return std::make_shared<Exponential>(alpha, beta);
}

}  // namespace dualcrane
