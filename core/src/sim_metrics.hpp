// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numbers>

#include "dualcrane/simulation.hpp"

namespace dualcrane::detail {

// Running maxima of |theta3| without an atan2 per sample: |theta3| grows monotonically with
// |s3| while c3 > 0 and falls with it beyond 90 deg, so a key of |s3| or 2 - |s3| orders the
// angles the same way and converts back once.
class AbsAngleMax {
 public:
  void reset() { key_ = -1; }
  void add(double s, double c) { key_ = std::max(key_, key(s, c)); }
  double value() const {
    if (key_ < 0) return 0;
    return key_ <= 1 ? std::asin(key_) : std::numbers::pi - std::asin(2 - key_);
  }

 private:
  static double key(double s, double c) {
    const double as = std::min(std::abs(s), 1.0);
    return c > 0 ? as : 2 - as;
  }
  double key_ = -1;
};

// What both accumulators below keep alike: the swing maxima (θ1's residual and θ3's windows are
// each accumulator's own rule) and the rope tensions' extremes.
struct MetricPeaks {
  static constexpr double kInf = std::numeric_limits<double>::infinity();
  SimMetrics m{};
  AbsAngleMax th3_max, th3_res;
  double tmin = kInf, tmax = -kInf;
  double peak1 = -kInf, peak2 = -kInf;

  void add_peaks(double a1, double s3, double c3, double ten1, double ten2) {
    m.theta1_max = std::max(m.theta1_max, a1);
    th3_max.add(s3, c3);
    tmin = std::min({tmin, ten1, ten2});
    tmax = std::max({tmax, ten1, ten2});
    peak1 = std::max(peak1, ten1);
    peak2 = std::max(peak2, ten2);
  }
  // The metrics but energy_drift, which each accumulator measures its own way.
  SimMetrics metrics(double move_end) const {
    SimMetrics out = m;
    out.theta3_max = th3_max.value();
    out.theta3_res = th3_res.value();
    out.tension_min = tmin;
    out.tension_max = tmax;
    out.hook_load_max = {peak1, peak2};
    out.slack_rope = tmin <= 0;
    out.move_end = move_end;
    return out;
  }
};

// Metrics over the output grid, in time order, without storing samples. The residual-swing
// indices restart at every grid instant at which a trolley still moves, so when the run ends they
// hold the maxima from the first instant after the last motion (or the last instant, if the
// trolleys never stop).
class MetricAccumulator {
 public:
  void add(double dth1, double s3, double c3, double ten1, double ten2, double residual,
           double energy, bool moving) {
    if (first_) {
      energy0_ = energy;
      first_ = false;
    }
    const double a1 = std::abs(dth1);
    p_.add_peaks(a1, s3, c3, ten1, ten2);
    if (moving || prev_moving_) {
      p_.m.theta1_res = a1;
      p_.th3_res.reset();
    } else {
      p_.m.theta1_res = std::max(p_.m.theta1_res, a1);
    }
    p_.th3_res.add(s3, c3);
    prev_moving_ = moving;
    p_.m.residual_max = std::max(p_.m.residual_max, residual);
    drift_ = std::max(drift_, std::abs(energy - energy0_));
  }

  SimMetrics finish(double move_end, double energy_scale) const {
    SimMetrics out = p_.metrics(move_end);
    out.energy_drift = drift_ / energy_scale;
    return out;
  }

 private:
  MetricPeaks p_;
  double energy0_ = 0, drift_ = 0;
  bool prev_moving_ = false, first_ = true;
};

// The same metrics from output instants in any order (the Extrema sampling evaluates a subset,
// partly out of time order): every index is a maximum over a set, and the residual-swing window
// (instants from `res_from` on) is known before the run from the trajectories alone. The
// instants at the integrator's step ends add to the residual and energy checks only.
class ExtremaAccumulator {
 public:
  explicit ExtremaAccumulator(std::size_t res_from) : res_from_(res_from) {}

  void add(std::size_t k, double dth1, double s3, double c3, double ten1, double ten2,
           double residual, double energy) {
    const double a1 = std::abs(dth1);
    p_.add_peaks(a1, s3, c3, ten1, ten2);
    if (k >= res_from_) {
      p_.m.theta1_res = std::max(p_.m.theta1_res, a1);
      p_.th3_res.add(s3, c3);
    }
    if (k == 0) energy0_ = energy;
    add_check(residual, energy);
  }
  void add_check(double residual, double energy) {
    p_.m.residual_max = std::max(p_.m.residual_max, residual);
    emin_ = std::min(emin_, energy);
    emax_ = std::max(emax_, energy);
  }

  SimMetrics finish(double move_end, double energy_scale) const {
    SimMetrics out = p_.metrics(move_end);
    // max |E - E0| over the set, from its extremes.
    out.energy_drift = std::max({0.0, emax_ - energy0_, energy0_ - emin_}) / energy_scale;
    return out;
  }

 private:
  std::size_t res_from_;
  MetricPeaks p_;
  double emin_ = MetricPeaks::kInf, emax_ = -MetricPeaks::kInf;
  double energy0_ = 0;
};

// Sign changes of a step's slope polynomial g(s), s in [0, 1], looked for at quarter steps and
// narrowed by bisection until a bracket spans at most `width` (in s): each bracket holds a
// stationary point of the curve. Calls found(lo, hi) per bracket. A pair of extrema closer than
// a quarter step cannot hide between the checks: the step controller keeps steps to a small
// part of a swing, and an acceleration jump ends a step.
template <class G, class Found>
void stationary_brackets(const G& g, double width, Found&& found) {
  double a = 0, ga = g(0.0);
  for (int q = 1; q <= 4; ++q) {
    const double b = 0.25 * q, gb = g(b);
    if (ga == 0) {
      found(a, a);
    } else if ((ga < 0) != (gb < 0)) {
      double lo = a, hi = b;
      const bool neg_lo = ga < 0;
      while (hi - lo > width) {
        const double mid = 0.5 * (lo + hi);
        ((g(mid) < 0) == neg_lo ? lo : hi) = mid;
      }
      found(lo, hi);
    }
    a = b;
    ga = gb;
  }
  if (ga == 0) found(1.0, 1.0);
}

}  // namespace dualcrane::detail
