// SPDX-License-Identifier: GPL-3.0-or-later
#include "dualcrane/rope_phase.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "dualcrane/angles.hpp"
#include "dualcrane/messages.hpp"

namespace dualcrane {

namespace {

double omega_of(const CraneParams& crane, const RopeSchedule& ropes, PeriodModel model, double t) {
  const double T = period(crane_at(crane, ropes, t), model);
  if (!(T > 0) || !std::isfinite(T)) {
    throw InputError("shaper.period_model",
                     "shaper.period_model = " + std::string(to_string(model)) +
                         " gives no swing period at t = " + figure_text(t) + " s of the hoisting");
  }
  return kTwoPi / T;
}

// The cubic Hermite basis on s in [0, 1]: values, their integrals from 0 and their derivatives.
struct Basis {
  double h00, h10, h01, h11;
};
Basis hermite(double s) {
  const double s2 = s * s, s3 = s2 * s;
  return {2 * s3 - 3 * s2 + 1, s3 - 2 * s2 + s, -2 * s3 + 3 * s2, s3 - s2};
}
Basis hermite_integrals(double s) {
  const double s2 = s * s, s3 = s2 * s, s4 = s3 * s;
  return {s - s3 + 0.5 * s4, 0.5 * s2 - 2 * s3 / 3 + 0.25 * s4, s3 - 0.5 * s4, -s3 / 3 + 0.25 * s4};
}
Basis hermite_slopes(double s) {
  const double s2 = s * s;
  return {6 * s2 - 6 * s, 3 * s2 - 4 * s + 1, -6 * s2 + 6 * s, 3 * s2 - 2 * s};
}

}  // namespace

SwingPhase::SwingPhase(const CraneParams& crane, const RopeSchedule& ropes, PeriodModel model) {
  t0_ = ropes.start();
  t1_ = std::max(ropes.end(), t0_);
  w_start_ = omega_of(crane, ropes, model, t0_);
  w_end_ = omega_of(crane, ropes, model, t1_);
  if (!(t1_ > t0_)) {
    w_end_ = w_start_;
    return;
  }
  const auto n = static_cast<std::size_t>(std::ceil((t1_ - t0_) / kNodeStep));
  h_ = (t1_ - t0_) / static_cast<double>(n);
  // The rate by a central difference in time, the ropes taken at t -/+ eps: second order, and
  // exact to ~1e-8 relative for eps this small against the hoist's seconds.
  const double eps = 1e-4;
  for (std::size_t k = 0; k <= n; ++k) {
    const double t = t0_ + static_cast<double>(k) * h_;
    w_.push_back(k == 0 ? w_start_ : k == n ? w_end_ : omega_of(crane, ropes, model, t));
    const bool end = k == 0 || k == n;  // the ropes are at rest there
    m_.push_back(
        end ? 0.0
            : (omega_of(crane, ropes, model, t + eps) - omega_of(crane, ropes, model, t - eps)) /
                  (2 * eps));
  }
  phi_.push_back(0);
  for (std::size_t k = 0; k < n; ++k) {
    const Basis b = hermite_integrals(1.0);
    phi_.push_back(phi_.back() + h_ * (w_[k] * b.h00 + h_ * m_[k] * b.h10 + w_[k + 1] * b.h01 +
                                       h_ * m_[k + 1] * b.h11));
  }
  phase_end_ = phi_.back();
}

std::size_t SwingPhase::segment(double t) const {
  const double k = std::floor((t - t0_) / h_);
  return std::min(static_cast<std::size_t>(std::max(k, 0.0)), w_.size() - 2);
}

double SwingPhase::omega(double t) const {
  if (t <= t0_ || w_.empty()) return w_start_;
  if (t >= t1_) return w_end_;
  const std::size_t k = segment(t);
  const double s = (t - (t0_ + static_cast<double>(k) * h_)) / h_;
  const Basis b = hermite(s);
  return w_[k] * b.h00 + h_ * m_[k] * b.h10 + w_[k + 1] * b.h01 + h_ * m_[k + 1] * b.h11;
}

double SwingPhase::omega_rate(double t) const {
  if (t <= t0_ || t >= t1_ || w_.empty()) return 0;
  const std::size_t k = segment(t);
  const double s = (t - (t0_ + static_cast<double>(k) * h_)) / h_;
  const Basis b = hermite_slopes(s);
  return (w_[k] * b.h00 + h_ * m_[k] * b.h10 + w_[k + 1] * b.h01 + h_ * m_[k + 1] * b.h11) / h_;
}

double SwingPhase::phase(double t) const {
  if (t <= t0_ || w_.empty()) return w_start_ * (t - t0_);
  if (t >= t1_) return phase_end_ + w_end_ * (t - t1_);
  const std::size_t k = segment(t);
  const double s = (t - (t0_ + static_cast<double>(k) * h_)) / h_;
  const Basis b = hermite_integrals(s);
  return phi_[k] +
         h_ * (w_[k] * b.h00 + h_ * m_[k] * b.h10 + w_[k + 1] * b.h01 + h_ * m_[k + 1] * b.h11);
}

double SwingPhase::time_at(double phi) const {
  if (phi <= 0 || w_.empty()) return t0_ + phi / w_start_;
  if (phi >= phase_end_) return t1_ + (phi - phase_end_) / w_end_;
  const auto it = std::upper_bound(phi_.begin(), phi_.end(), phi);
  const std::size_t k = static_cast<std::size_t>(it - phi_.begin()) - 1;
  // Newton on the segment, kept inside its bracket; Phi' = omega > 0 and nearly constant over
  // 20 ms, so it converges in two or three steps.
  double lo = t0_ + static_cast<double>(k) * h_, hi = lo + h_;
  double t = lo + (phi - phi_[k]) / w_[k];
  for (int i = 0; i < 30; ++i) {
    t = std::clamp(t, lo, hi);
    const double f = phase(t) - phi;
    if (std::abs(f) <= 1e-14 * std::max(1.0, std::abs(phi))) break;
    (f > 0 ? hi : lo) = t;
    t -= f / omega(t);
  }
  return t;
}

namespace {

class PhaseShaped final : public Trajectory {
 public:
  PhaseShaped(TrajectoryPtr base, const Shaper& s, double period_s,
              std::shared_ptr<const SwingPhase> phase)
      : base_(std::move(base)), shaper_(s), phase_(std::move(phase)) {
    for (const Impulse& i : s.impulses) phases_.push_back(kTwoPi * i.time / period_s);
    std::vector<double> bps;
    for (double p : phases_) {
      for (double b : base_->breakpoints()) bps.push_back(phase_->time_at(phase_->phase(b) + p));
      bps.push_back(phase_->time_at(p));  // an impulse's first instant
    }
    set_breakpoints(std::move(bps));
    duration_ =
        phase_->time_at(phase_->phase(base_->duration()) + (phases_.empty() ? 0 : phases_.back()));
  }

  Kinematics state(double t) const override {
    Kinematics out;
    if (t <= 0) return out;
    const double pt = phase_->phase(t), wt = phase_->omega(t), rt = phase_->omega_rate(t);
    for (std::size_t i = 0; i < phases_.size(); ++i) {
      const double tau = phase_->time_at(pt - phases_[i]);
      if (tau <= 0) continue;
      const double wtau = phase_->omega(tau);
      const double d1 = wt / wtau;  // tau'
      const double d2 = (rt * wtau - wt * phase_->omega_rate(tau) * d1) / (wtau * wtau);
      const Kinematics k = base_->state(tau);
      const double a = shaper_.impulses[i].amplitude;
      out.x += a * k.x;
      out.v += a * k.v * d1;
      out.a += a * (k.a * d1 * d1 + k.v * d2);
    }
    return out;
  }
  double position(double t) const override { return state(t).x; }
  double velocity(double t) const override { return state(t).v; }
  double acceleration(double t) const override { return state(t).a; }
  double duration() const override { return duration_; }
  double final_position() const override { return base_->final_position(); }
  std::string describe() const override {
    return base_->describe() + ", shaped following the ropes (" + to_string(shaper_.type) + ")";
  }

 private:
  TrajectoryPtr base_;
  Shaper shaper_;
  std::shared_ptr<const SwingPhase> phase_;
  std::vector<double> phases_;
  double duration_ = 0;
};

}  // namespace

TrajectoryPtr make_phase_shaped(TrajectoryPtr base, const Shaper& shaper, double period_s,
                                std::shared_ptr<const SwingPhase> phase) {
  return std::make_shared<PhaseShaped>(std::move(base), shaper, period_s, std::move(phase));
}

}  // namespace dualcrane
