// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstddef>
#include <vector>

#include "dualcrane/shaper.hpp"

// Input shaping of a speed reference as it arrives (a jog, a stop), for a controller that
// learns the operator's command one cycle at a time. Where make_shaped() convolves a whole
// planned trajectory with the impulses, this applies the same impulses causally:
//
//     v_s(t) = sum_i A_i v_r(t - t_i),      x_s(t) = sum_i A_i X_r(t - t_i),  X_r' = v_r,
//
// v_r being the ramp-limited reference, sampled once a cycle and linear between samples (which
// a per-cycle ramp limiter makes exact). Before the first sample v_r holds its initial value.
// The amplitudes are positive and sum to 1, so v_s is a weighted mean of past references: it
// never exceeds the reference's speed, nor (differentiating) its acceleration.
//
// While the ropes change (a hoist under the jog), the swing's period changes with them and a
// shaper designed for one period leaves swing. step() then takes the rate of the swing's phase
// against the design's, r = T_design / T_now (docs/model.md, "Shaping while hoisting"): the
// shaper runs on the design's clock tau, tau' = r, and impulse i acts on the reference of the
// instant whose tau lies t_i behind the newest's, so each impulse comes where the swing's phase
// has advanced by the classical shaper's. r = 1 is the fixed-period shaper to the last bit.
namespace dualcrane {

// The operator's command c in [-1, 1] to a speed reference c x v_max, its changes limited to
// a_max per second (a trapezoidal speed profile for a held key).
class RampLimiter {
 public:
  RampLimiter(double v_max, double a_max);  // both > 0 and finite (std::invalid_argument)
  // The reference at `now` for command `c` (clamped to [-1, 1]); `dt` since the last call.
  double step(double c, double dt);
  double value() const { return v_; }
  void reset(double v) { v_ = v; }
  double v_max() const { return v_max_; }
  double a_max() const { return a_max_; }
  // The distance the reference covers from speed `v` to rest when the command goes to 0 at
  // the next cycle and every later cycle comes `dt` after the previous one: the per-cycle
  // ramp steps of a_max dt, the last one partial (so exact, not the continuous v^2 / 2a).
  double distance_to_rest(double v, double dt) const;

 private:
  double v_max_, a_max_;
  double v_ = 0;
};

class RealtimeShaper {
 public:
  // `cycle_s` the nominal cycle the reference arrives at (> 0): with it the history buffer is
  // sized once, here, to cover the shaper's duration even when cycles come early (half the
  // nominal spacing); step() never allocates. Throws std::invalid_argument for an empty shaper
  // or a non-positive cycle.
  RealtimeShaper(const Shaper& s, double cycle_s);
  // The lowest phase rate step() takes (r is clamped to [kMinPhaseRate, kMaxPhaseRate]): a
  // swing period 4x the design's (ropes 16x longer). The history covers the shaper at it.
  static constexpr double kMinPhaseRate = 0.25, kMaxPhaseRate = 4.0;

  // Forgets the history: the reference has stood at `v0` forever up to `now`, and the position
  // integral is 0 there. Call before the first step (a jog from rest: v0 = 0; the shaped stop
  // of a move: v0 = the move's velocity).
  // `rate`: the phase rate the standing reference had (a shaped stop of a move while hoisting).
  void reset(double now, double v0 = 0, double rate = 1);
  // One cycle: the reference `v_ref` at `now` (>= the previous sample; an equal time replaces
  // it), the swing's phase having run at `rate` x the design's since the previous sample.
  // Returns the shaped speed v_s(now); position() is then x_s(now).
  double step(double now, double v_ref, double rate = 1);

  double velocity() const { return v_s_; }
  double position() const { return x_s_; }  // x_s(now) - x_s(reset time)
  // The reference's own position integral at the latest sample (relative likewise).
  double reference_position() const;
  // Where the shaped output comes to rest when the reference, from the latest sample on, goes
  // to 0 along `ramp` (every later cycle `dt` apart): x_s(inf) = X_r(inf), because the
  // amplitudes sum to 1. Exact for the ramp and the shaper; relative as position().
  double rest_position(const RampLimiter& ramp, double dt) const;
  double distance_to_rest(const RampLimiter& ramp, double dt) const {
    return rest_position(ramp, dt) - x_s_;
  }
  // The same had the next sample been `v_ref` at `now` (> the latest sample's time): whether a
  // reference may go on to v_ref and still stop inside a travel limit, asked before stepping.
  double rest_position_after(double now, double v_ref, const RampLimiter& ramp, double dt) const;
  // True once the shaped output is at rest: the reference has been 0 for longer than the
  // shaper's duration (on the design's clock).
  bool at_rest() const;
  const Shaper& shaper() const { return shaper_; }
  std::size_t capacity() const { return buf_.size(); }

 private:
  struct Sample {
    double t, v, x;  // time, reference, reference position integral X_r(t)
    double tau;      // the design's clock at t
    double rate;     // tau' over the interval that ends at t
  };
  const Sample& at(std::size_t k) const {  // k = 0: the newest sample
    return buf_[(head_ + buf_.size() - k) % buf_.size()];
  }
  // v_r and X_r at time tau (<= the newest sample's time).
  void reference_at(double tau, double& v, double& x) const;
  // The time at which the design's clock read `tau` (tau' constant between samples).
  double time_at_phase(double tau) const;

  Shaper shaper_;
  std::vector<Sample> buf_;
  std::size_t head_ = 0, count_ = 0;
  double v_s_ = 0, x_s_ = 0, x_offset_ = 0;
  double zero_since_ = 0;  // the design's clock when the reference last became 0
  bool zero_ = true;
};

}  // namespace dualcrane
