// SPDX-License-Identifier: GPL-3.0-or-later
#include "dualcrane/realtime_shaper.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace dualcrane {

RampLimiter::RampLimiter(double v_max, double a_max) : v_max_(v_max), a_max_(a_max) {
  if (!(std::isfinite(v_max) && v_max > 0) || !(std::isfinite(a_max) && a_max > 0)) {
    throw std::invalid_argument("RampLimiter: speed and acceleration limits must be > 0");
  }
}

double RampLimiter::step(double c, double dt) {
  const double target = std::clamp(c, -1.0, 1.0) * v_max_;
  const double room = a_max_ * std::max(0.0, dt);
  // Within one step of the target: land on it exactly (a released key reaches 0, not 1e-17).
  if (std::fabs(target - v_) <= room) {
    v_ = target;
  } else {
    v_ += target > v_ ? room : -room;
  }
  return v_;
}

double RampLimiter::distance_to_rest(double v, double dt) const {
  const double s = std::fabs(v);
  const double step = a_max_ * dt;
  if (s == 0 || !(step > 0)) return 0;
  // Speeds s - k step for k = 0..n, then 0: n full steps and one partial (sum of trapezoids).
  const double n = std::floor(s / step);
  const double last = s - n * step;
  const double d = dt * (n * s - step * n * n / 2 + last / 2);
  return v < 0 ? -d : d;
}

RealtimeShaper::RealtimeShaper(const Shaper& s, double cycle_s) : shaper_(s) {
  if (shaper_.impulses.empty()) throw std::invalid_argument("RealtimeShaper: no impulses");
  if (!(std::isfinite(cycle_s) && cycle_s > 0)) {
    throw std::invalid_argument("RealtimeShaper: the cycle must be > 0");
  }
  // Samples spanning the shaper's duration, at the slowest phase rate, at half the nominal
  // cycle, and the bracketing ones.
  const double n = std::ceil(shaper_.duration() / kMinPhaseRate / (0.5 * cycle_s));
  buf_.resize(static_cast<std::size_t>(std::min(n, 1e7)) + 3);
  reset(0, 0);
}

void RealtimeShaper::reset(double now, double v0, double rate) {
  rate = std::clamp(rate, kMinPhaseRate, kMaxPhaseRate);
  head_ = 0;
  count_ = 1;
  buf_[0] = {now, v0, 0, 0, rate};
  // X_r(t) = v0 (t - now) before now, and impulse i acts t_i / rate before now, so
  // x_s(now) = -v0 sum A_i t_i / rate: that is the origin.
  double raw = 0;
  for (const Impulse& p : shaper_.impulses) raw -= p.amplitude * v0 * p.time / rate;
  x_offset_ = raw;
  x_s_ = 0;
  v_s_ = v0;
  zero_ = v0 == 0;
  zero_since_ = -shaper_.duration();  // a reference at 0 forever is at rest already
}

double RealtimeShaper::time_at_phase(double tau) const {
  const Sample& newest = at(0);
  if (tau >= newest.tau) return newest.t;
  const Sample& oldest = at(count_ - 1);
  // Before the history the clock ran at the oldest interval's rate.
  if (tau <= oldest.tau) return oldest.t - (oldest.tau - tau) / oldest.rate;
  // tau rises with time, so falls with k: the first k whose sample is at or before tau.
  std::size_t lo = 1, hi = count_ - 1;
  while (lo < hi) {
    const std::size_t mid = (lo + hi) / 2;
    if (at(mid).tau <= tau) {
      hi = mid;
    } else {
      lo = mid + 1;
    }
  }
  const Sample& a = at(lo);
  const Sample& b = at(lo - 1);
  return a.t + (tau - a.tau) / b.rate;
}

void RealtimeShaper::reference_at(double tau, double& v, double& x) const {
  const Sample& newest = at(0);
  if (tau >= newest.t) {
    v = newest.v;
    x = newest.x;
    return;
  }
  const Sample& oldest = at(count_ - 1);
  if (tau <= oldest.t) {
    // Before the history: the reference stood at the oldest sample's value.
    v = oldest.v;
    x = oldest.x + oldest.v * (tau - oldest.t);
    return;
  }
  // Times fall with k: the first k whose sample is at or before tau (k >= 1 here).
  std::size_t lo = 1, hi = count_ - 1;
  while (lo < hi) {
    const std::size_t mid = (lo + hi) / 2;
    if (at(mid).t <= tau) {
      hi = mid;
    } else {
      lo = mid + 1;
    }
  }
  const Sample& a = at(lo);
  const Sample& b = at(lo - 1);
  const double h = b.t - a.t;
  const double u = tau - a.t;
  const double slope = h > 0 ? (b.v - a.v) / h : 0;
  v = a.v + slope * u;
  x = a.x + a.v * u + 0.5 * slope * u * u;
}

double RealtimeShaper::step(double now, double v_ref, double rate) {
  rate = std::clamp(rate, kMinPhaseRate, kMaxPhaseRate);
  const Sample prev = at(0);
  if (now > prev.t) {
    head_ = (head_ + 1) % buf_.size();
    count_ = std::min(count_ + 1, buf_.size());
    buf_[head_] = {now, v_ref, prev.x + 0.5 * (prev.v + v_ref) * (now - prev.t),
                   prev.tau + rate * (now - prev.t), rate};
  } else if (count_ >= 2) {
    // The same instant again: the newer value replaces the sample.
    const Sample& before = at(1);
    buf_[head_] = {prev.t, v_ref, before.x + 0.5 * (before.v + v_ref) * (prev.t - before.t),
                   before.tau + rate * (prev.t - before.t), rate};
  } else {
    buf_[head_].v = v_ref;
  }
  if (v_ref != 0) {
    zero_ = false;
  } else if (!zero_) {
    zero_ = true;
    zero_since_ = at(0).tau;
  }
  const double tau = at(0).tau;
  double vs = 0, xs = 0;
  for (const Impulse& p : shaper_.impulses) {
    double v = 0, x = 0;
    // With rate 1 throughout, time_at_phase(tau - t_i) is t - t_i (to rounding): the fixed
    // shaper.
    reference_at(p.time == 0 ? at(0).t : time_at_phase(tau - p.time), v, x);
    vs += p.amplitude * v;
    xs += p.amplitude * x;
  }
  v_s_ = vs;
  x_s_ = xs - x_offset_;
  return v_s_;
}

double RealtimeShaper::reference_position() const {
  return at(0).x - x_offset_;
}

double RealtimeShaper::rest_position(const RampLimiter& ramp, double dt) const {
  return reference_position() + ramp.distance_to_rest(at(0).v, dt);
}

double RealtimeShaper::rest_position_after(double now, double v_ref, const RampLimiter& ramp,
                                           double dt) const {
  const Sample& last = at(0);
  const double x = last.x + 0.5 * (last.v + v_ref) * std::max(0.0, now - last.t);
  return x - x_offset_ + ramp.distance_to_rest(v_ref, dt);
}

bool RealtimeShaper::at_rest() const {
  return zero_ && at(0).tau - zero_since_ >= shaper_.duration();
}

}  // namespace dualcrane
