// SPDX-License-Identifier: GPL-3.0-or-later
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "dualcrane/messages.hpp"
#include "dualcrane/params.hpp"
#include "dualcrane/trajectory.hpp"

namespace dualcrane {
namespace {

class Sampled final : public Trajectory {
 public:
  Sampled(std::vector<double> t, std::vector<double> x, std::vector<double> v)
      : t_(std::move(t)), x_(std::move(x)), v_(std::move(v)), t0_(t_.front()), x0_(x_.front()) {
    // The acceleration is piecewise linear: a breakpoint at every sample, from t0 on.
    std::vector<double> b;
    b.reserve(t_.size());
    for (double tk : t_) b.push_back(tk - t0_);
    set_breakpoints(std::move(b));
  }

  double position(double t) const override {
    if (t <= 0) return 0;
    if (t >= duration()) return x_.back() - x0_;
    const Cubic c = at(t);
    return c.x0 - x0_ + c.s * c.h * (c.v0 + c.s * (c.c2 + c.s * c.c3));
  }
  double velocity(double t) const override {
    if (t <= 0 || t >= duration()) return 0;
    const Cubic c = at(t);
    return c.v0 + c.s * (2 * c.c2 + 3 * c.s * c.c3);
  }
  double acceleration(double t) const override {
    if (t < 0 || t >= duration()) return 0;
    const Cubic c = at(t);
    return (2 * c.c2 + 6 * c.s * c.c3) / c.h;
  }
  // One interval search for all three; at t = 0 exactly, as above, only the acceleration is the
  // curve's (the motion starts at rest there).
  Kinematics state(double t) const override {
    if (t < 0) return {};
    if (t >= duration()) return {x_.back() - x0_, 0, 0};
    const Cubic c = at(t);
    const double a = (2 * c.c2 + 6 * c.s * c.c3) / c.h;
    if (t <= 0) return {0, 0, a};
    return {c.x0 - x0_ + c.s * c.h * (c.v0 + c.s * (c.c2 + c.s * c.c3)),
            c.v0 + c.s * (2 * c.c2 + 3 * c.s * c.c3), a};
  }
  double duration() const override { return t_.back() - t0_; }
  double final_position() const override { return x_.back() - x0_; }
  std::string describe() const override {
    return "sampled (" + std::to_string(t_.size()) + " samples over " + figure_text(duration()) +
           " s)";
  }

 private:
  // The interval's Hermite cubic in s = (t - t_k) / h: x = x_k + h s (v_k + s c2 + s^2 c3),
  // with c2, c3 in m/s so that the velocity is v_k + s (2 c2 + 3 s c3).
  struct Cubic {
    double x0, v0, c2, c3, h, s;
  };
  Cubic at(double t) const {
    const double ta = t + t0_;
    // The interval [t_k, t_k+1) holding ta; a sample time itself starts its interval, so the
    // acceleration at a breakpoint is the next interval's, as a segment starting there expects.
    auto it = std::upper_bound(t_.begin(), t_.end(), ta);
    std::size_t k = static_cast<std::size_t>(it - t_.begin());
    k = std::clamp<std::size_t>(k, 1, t_.size() - 1) - 1;
    const double h = t_[k + 1] - t_[k];
    const double slope = (x_[k + 1] - x_[k]) / h;
    const double c2 = 3 * slope - 2 * v_[k] - v_[k + 1];
    const double c3 = v_[k] + v_[k + 1] - 2 * slope;
    return {x_[k], v_[k], c2, c3, h, (ta - t_[k]) / h};
  }

  std::vector<double> t_, x_, v_;
  double t0_, x0_;
};

}  // namespace

TrajectoryPtr make_sampled(std::vector<double> t, std::vector<double> x, std::vector<double> v,
                           const std::string& field) {
  if (t.size() < 2) {
    throw InputError(field, field + ": a sampled motion needs at least 2 samples, got " +
                                std::to_string(t.size()));
  }
  if (x.size() != t.size() || v.size() != t.size()) {
    throw InputError(field, field + ": " + std::to_string(t.size()) + " times but " +
                                std::to_string(x.size()) + " positions and " +
                                std::to_string(v.size()) + " velocities");
  }
  for (std::size_t k = 0; k < t.size(); ++k) {
    const char* bad = !std::isfinite(t[k])   ? "time"
                      : !std::isfinite(x[k]) ? "position"
                      : !std::isfinite(v[k]) ? "velocity"
                                             : nullptr;
    if (bad) {
      throw InputError(field, field + ": sample " + std::to_string(k) +
                                  " (t = " + number_text(t[k]) + " s, x = " + number_text(x[k]) +
                                  " m, v = " + number_text(v[k]) + " m/s) has a " + bad +
                                  " that is not a finite number");
    }
    if (k > 0 && !(t[k] > t[k - 1])) {
      throw InputError(field, field + ": sample " + std::to_string(k) +
                                  " at t = " + number_text(t[k]) + " s does not follow t = " +
                                  number_text(t[k - 1]) + " s (times must increase)");
    }
  }
  return std::make_shared<Sampled>(std::move(t), std::move(x), std::move(v));
}

}  // namespace dualcrane
