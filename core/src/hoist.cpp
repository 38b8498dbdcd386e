// SPDX-License-Identifier: GPL-3.0-or-later
#include "dualcrane/hoist.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "dualcrane/linkage.hpp"
#include "dualcrane/messages.hpp"

namespace dualcrane {

namespace {

// The ropes' targets share the rope_length row's range (one table); the profile's limits are
// a hoist's: well inside 5 m/s and 5 m/s^2 for any overhead crane's hoist, a start within the
// longest simulation.
std::vector<ParamInfo> make_hoist_table() {
  std::vector<ParamInfo> t;
  for (int i = 0; i < 2; ++i) {
    ParamInfo info = *find_param_info("rope_length");
    info.key = "rope_lengths_to." + std::to_string(i);
    info.label =
        i == 0 ? "Rope length after hoisting (crane 1)" : "Rope length after hoisting (crane 2)";
    info.symbol = "L" + std::to_string(i + 1);
    info.description = "Crane " + std::to_string(i + 1) + "'s rope length at the end of the hoist.";
    t.push_back(info);
  }
  t.push_back({"speed", "Hoist speed", "v_h", "m/s", 0.0, 5.0, true, 0.4, 3,
               "Speed limit of each rope's change of length."});
  t.push_back({"acceleration", "Hoist acceleration", "a_h", "m/s^2", 0.0, 5.0, true, 0.4, 3,
               "Acceleration limit of each rope's change of length."});
  t.push_back({"jerk", "Hoist jerk", "j_h", "m/s^3", 0.0, 1000.0, true, 1.0, 3,
               "Jerk limit of the S-curve hoist profile."});
  t.push_back({"start", "Hoist start", "t_h", "s", 0.0, kMaxSimDuration, false, 0.0, 2,
               "When the hoists start, counted from the start of the move."});
  return t;
}

double value_of(const HoistSpec& h, const std::string& key) {
  if (key == "rope_lengths_to.0") return h.rope_lengths_to[0];
  if (key == "rope_lengths_to.1") return h.rope_lengths_to[1];
  if (key == "speed") return h.speed;
  if (key == "acceleration") return h.acceleration;
  if (key == "jerk") return h.jerk;
  return h.start;
}

}  // namespace

const std::vector<ParamInfo>& hoist_param_table() {
  static const std::vector<ParamInfo> table = make_hoist_table();
  return table;
}

std::vector<ValidationIssue> validate(const HoistSpec& h, const std::string& prefix) {
  std::vector<ValidationIssue> out;
  for (const ParamInfo& info : hoist_param_table()) {
    if (info.key == "jerk" && !h.scurve) continue;
    if (auto issue = range_issue(info, value_of(h, info.key), prefix + "hoist."))
      out.push_back(std::move(*issue));
  }
  return out;
}

RopeSchedule RopeSchedule::fixed(const CraneParams& p) {
  RopeSchedule r;
  r.from_ = rope_lengths(p);
  return r;
}

RopeSchedule RopeSchedule::make(const CraneParams& p, const HoistSpec& h) {
  const auto issues = validate(h);
  if (!issues.empty()) {
    const ValidationIssue& i = issues.front();
    throw InputError(i.field, i.message, i.value, i.unit, i.allowed);
  }
  const auto from = rope_lengths(p);
  std::array<TrajectoryPtr, 2> d{};
  for (std::size_t i = 0; i < 2; ++i) {
    const double dist = h.rope_lengths_to[i] - from[i];
    if (dist == 0) continue;
    d[i] = make_delayed(h.scurve ? make_scurve(dist, h.speed, h.acceleration, h.jerk)
                                 : make_trapezoid(dist, h.speed, h.acceleration),
                        h.start);
  }
  return of(p, d[0], d[1], h.start);
}

RopeSchedule RopeSchedule::of(const CraneParams& p, TrajectoryPtr d1, TrajectoryPtr d2,
                              double start) {
  RopeSchedule r = fixed(p);
  r.d_ = {std::move(d1), std::move(d2)};
  r.start_ = start;
  return r;
}

RopeKinematics RopeSchedule::rope(int i, double t) const {
  const auto k = static_cast<std::size_t>(i);
  if (!d_[k]) return {from_[k], 0, 0};
  const Kinematics s = d_[k]->state(t);
  return {from_[k] + s.x, s.v, s.a};
}

std::array<double, 2> RopeSchedule::to() const {
  std::array<double, 2> out = from_;
  for (std::size_t i = 0; i < 2; ++i)
    if (d_[i]) out[i] += d_[i]->final_position();
  return out;
}

double RopeSchedule::end() const {
  double e = 0;
  for (const auto& d : d_)
    if (d) e = std::max(e, d->duration());
  return e;
}

bool RopeSchedule::unequal() const {
  const auto a = from(), b = to();
  return b[0] - a[0] != b[1] - a[1];
}

double RopeSchedule::max_speed(double t) const {
  return std::max(std::abs(rope(0, t).l_dot), std::abs(rope(1, t).l_dot));
}

std::vector<double> RopeSchedule::breakpoints() const {
  std::vector<double> out;
  for (const auto& d : d_) {
    if (!d) continue;
    for (double b : d->breakpoints()) out.push_back(b);
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

namespace {

class Delayed final : public Trajectory {
 public:
  Delayed(TrajectoryPtr base, double delay) : base_(std::move(base)), delay_(delay) {
    std::vector<double> b{delay};
    for (double t : base_->breakpoints()) b.push_back(t + delay);
    set_breakpoints(std::move(b));
  }
  Kinematics state(double t) const override { return base_->state(t - delay_); }
  double position(double t) const override { return base_->position(t - delay_); }
  double velocity(double t) const override { return base_->velocity(t - delay_); }
  double acceleration(double t) const override { return base_->acceleration(t - delay_); }
  double duration() const override { return base_->duration() + delay_; }
  double stopped_after(double speed) const override { return base_->stopped_after(speed) + delay_; }
  double final_position() const override { return base_->final_position(); }
  std::string describe() const override {
    return base_->describe() + " from t = " + figure_text(delay_) + " s";
  }

 private:
  TrajectoryPtr base_;
  double delay_;
};

}  // namespace

TrajectoryPtr make_delayed(TrajectoryPtr base, double delay) {
  return std::make_shared<Delayed>(std::move(base), delay);
}

CraneParams crane_at(const CraneParams& p, const RopeSchedule& ropes, double t) {
  CraneParams q = p;
  const auto l = ropes.lengths(t);
  set_rope_lengths(q, l[0], l[1]);
  return q;
}

Angles rest_at(const CraneParams& p, const RopeSchedule& ropes, double t) {
  return Linkage::equilibrium(crane_at(p, ropes, t));
}

}  // namespace dualcrane
