// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Trolley motions written out here rather than taken from the library's trajectory code, so the
// dynamics tests stand on their own formulas.

#include <cmath>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "dualcrane/trajectory.hpp"

namespace dualcrane::testing {

// The paper's x(t) = alpha (1 - exp(-beta t^2)), optionally convolved with impulses (t_i, A_i).
class ExponentialMove final : public Trajectory {
 public:
  ExponentialMove(double alpha, double beta,
                  std::vector<std::pair<double, double>> impulses = {{0.0, 1.0}})
      : alpha_(alpha), beta_(beta), impulses_(std::move(impulses)) {
    std::vector<double> b;
    for (const auto& [t, a] : impulses_) b.push_back(t);
    set_breakpoints(std::move(b));
  }
  double position(double t) const override {
    return sum(t, [&](double u) { return alpha_ * (1 - std::exp(-beta_ * u * u)); });
  }
  double velocity(double t) const override {
    return sum(t, [&](double u) { return 2 * alpha_ * beta_ * u * std::exp(-beta_ * u * u); });
  }
  double acceleration(double t) const override {
    return sum(t, [&](double u) {
      return 2 * alpha_ * beta_ * (1 - 2 * beta_ * u * u) * std::exp(-beta_ * u * u);
    });
  }
  double duration() const override {
    return impulses_.back().first + std::sqrt(std::log(std::abs(alpha_) / 1e-6) / beta_);
  }
  double final_position() const override { return alpha_; }
  std::string describe() const override { return "test exponential"; }

 private:
  template <class F>
  double sum(double t, F&& f) const {
    double s = 0;
    for (const auto& [ti, ai] : impulses_) {
      if (t >= ti) s += ai * f(t - ti);
    }
    return s;
  }
  double alpha_, beta_;
  std::vector<std::pair<double, double>> impulses_;
};

// x(t) = d (1 - cos(pi t / T)) / 2 for 0 <= t <= T: a smooth rest-to-rest move whose
// acceleration jumps at both ends.
class CosineMove final : public Trajectory {
 public:
  CosineMove(double distance, double time) : d_(distance), T_(time) { set_breakpoints({0.0, T_}); }
  double position(double t) const override {
    if (t <= 0) return 0;
    if (t >= T_) return d_;
    return 0.5 * d_ * (1 - std::cos(w() * t));
  }
  double velocity(double t) const override {
    return (t <= 0 || t >= T_) ? 0 : 0.5 * d_ * w() * std::sin(w() * t);
  }
  double acceleration(double t) const override {
    return (t < 0 || t >= T_) ? 0 : 0.5 * d_ * w() * w() * std::cos(w() * t);
  }
  double duration() const override { return T_; }
  double final_position() const override { return d_; }
  std::string describe() const override { return "test cosine"; }

 private:
  double w() const { return std::numbers::pi / T_; }
  double d_, T_;
};

class AtRest final : public Trajectory {
 public:
  double position(double) const override { return 0; }
  double velocity(double) const override { return 0; }
  double acceleration(double) const override { return 0; }
  double duration() const override { return 0; }
  double final_position() const override { return 0; }
  std::string describe() const override { return "test rest"; }
};

// The mirror image x -> -x of another motion.
class Mirrored final : public Trajectory {
 public:
  explicit Mirrored(const Trajectory& base) : base_(base) {
    set_breakpoints({base.breakpoints().begin(), base.breakpoints().end()});
  }
  double position(double t) const override { return -base_.position(t); }
  double velocity(double t) const override { return -base_.velocity(t); }
  double acceleration(double t) const override { return -base_.acceleration(t); }
  double duration() const override { return base_.duration(); }
  double final_position() const override { return -base_.final_position(); }
  std::string describe() const override { return "mirrored " + base_.describe(); }

 private:
  const Trajectory& base_;
};

}  // namespace dualcrane::testing
