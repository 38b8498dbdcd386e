// SPDX-License-Identifier: GPL-3.0-or-later
#include "trajectory_segments.hpp"

#include <algorithm>
#include <utility>
#include <vector>

namespace dualcrane::segments {
namespace {

struct State {
  double t0, x0, v0, a0, jerk;
};

class PiecewiseJerk final : public Trajectory {
 public:
  PiecewiseJerk(const std::vector<Piece>& pieces, double sign, double distance, std::string text)
      : sign_(sign), distance_(distance), text_(std::move(text)) {
    double t = 0, x = 0, v = 0;
    for (const Piece& p : pieces) {
      states_.push_back({t, x, v, p.accel, p.jerk});
      const double d = p.duration;
      x += d * (v + d * (p.accel / 2 + d * p.jerk / 6));
      v += d * (p.accel + d * p.jerk / 2);
      t += d;
    }
    end_ = t;
    // Every joint, the start and the end: the acceleration or the jerk changes there.
    std::vector<double> b;
    b.reserve(states_.size() + 1);
    for (const State& s : states_) b.push_back(s.t0);
    b.push_back(end_);
    set_breakpoints(std::move(b));
  }

  double position(double t) const override {
    if (t < 0) return 0;
    if (t >= end_) return sign_ * distance_;
    const State& s = at(t);
    const double u = t - s.t0;
    return sign_ * (s.x0 + u * (s.v0 + u * (s.a0 / 2 + u * s.jerk / 6)));
  }
  double velocity(double t) const override {
    if (t < 0 || t >= end_) return 0;
    const State& s = at(t);
    const double u = t - s.t0;
    return sign_ * (s.v0 + u * (s.a0 + u * s.jerk / 2));
  }
  double acceleration(double t) const override {
    if (t < 0 || t >= end_) return 0;
    const State& s = at(t);
    return sign_ * (s.a0 + (t - s.t0) * s.jerk);
  }
  Kinematics state(double t) const override {
    if (t < 0) return {};
    if (t >= end_) return {sign_ * distance_, 0, 0};
    const State& s = at(t);  // one segment search for all three
    const double u = t - s.t0;
    return {sign_ * (s.x0 + u * (s.v0 + u * (s.a0 / 2 + u * s.jerk / 6))),
            sign_ * (s.v0 + u * (s.a0 + u * s.jerk / 2)), sign_ * (s.a0 + u * s.jerk)};
  }
  double duration() const override { return end_; }
  double final_position() const override { return sign_ * distance_; }
  std::string describe() const override { return text_; }

 private:
  // Right-continuous: at a joint the later piece applies, matching an ODE restart there.
  const State& at(double t) const {
    auto it = std::upper_bound(states_.begin(), states_.end(), t,
                               [](double tt, const State& s) { return tt < s.t0; });
    return *(it - 1);
  }

  std::vector<State> states_;
  double end_ = 0;
  double sign_;
  double distance_;
  std::string text_;
};

}  // namespace

TrajectoryPtr make_piecewise(const std::vector<Piece>& pieces, double sign, double distance,
                             std::string description) {
  return std::make_shared<PiecewiseJerk>(pieces, sign, distance, std::move(description));
}

}  // namespace dualcrane::segments
