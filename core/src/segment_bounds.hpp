// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <span>

#include "dualcrane/trajectory.hpp"

namespace dualcrane::detail {

// A simulation's integration segments: [0, duration] cut at the trajectories' acceleration
// jumps, which a Runge-Kutta step must not straddle (its error estimate would see the jump, not
// the solution's smoothness). The bounds are 0, every breakpoint of either trajectory inside
// (0, duration), and duration, ascending; a point within 1e-9 max(1, t) of the bound kept before
// it is that bound, and a point that close to the end gives way to duration, so the last bound
// is duration exactly (a run shorter than 1e-9 s has no segment at all). The two ascending
// breakpoint lists (one when both trolleys follow the same object) are merged as they are
// walked, a bound ahead: nothing is allocated, however many breakpoints there are.
class SegmentBounds {
 public:
  // `a` and `b` ascending (Trajectory::breakpoints() is).
  SegmentBounds(std::span<const double> a, std::span<const double> b, double duration)
      : a_(a), b_(b), end_(duration) {
    has_ahead_ = following(0.0, ahead_);
    done_ = !has_ahead_ && !(end_ - 0.0 > gap(end_));
  }
  SegmentBounds(const Trajectory& a, const Trajectory& b, double duration)
      : SegmentBounds(a.breakpoints(), &a == &b ? std::span<const double>{} : b.breakpoints(),
                      duration) {}

  // Moves on to the next segment, [from(), to()]; false after the last one.
  bool next() {
    if (done_) return false;
    from_ = to_;
    if (!has_ahead_) {
      to_ = end_;
      done_ = true;
      return true;
    }
    const double t = ahead_;
    has_ahead_ = following(t, ahead_);
    if (!has_ahead_ && !(end_ - t > gap(end_))) {  // t is the end
      to_ = end_;
      done_ = true;
      return true;
    }
    to_ = t;
    return true;
  }
  double from() const { return from_; }
  double to() const { return to_; }

 private:
  static double gap(double t) { return 1e-9 * std::max(1.0, t); }

  // The next breakpoint of either list inside (0, end) that is more than gap() beyond `last`,
  // the bound kept before it; false when there is none. Points passed over are done with:
  // `last` only grows.
  bool following(double last, double& out) {
    for (;;) {
      double t = 0;
      if (i_ < a_.size() && (j_ == b_.size() || a_[i_] <= b_[j_])) {
        t = a_[i_++];
      } else if (j_ < b_.size()) {
        t = b_[j_++];
      } else {
        return false;
      }
      if (std::isfinite(t) && t > 0 && t < end_ && t - last > gap(t)) {
        out = t;
        return true;
      }
    }
  }

  std::span<const double> a_, b_;
  std::size_t i_ = 0, j_ = 0;
  double end_;
  double from_ = 0, to_ = 0;  // the current segment; to_ = 0 before the first
  double ahead_ = 0;          // the next bound inside (0, end), if has_ahead_
  bool has_ahead_ = false;
  bool done_ = false;
};

}  // namespace dualcrane::detail
