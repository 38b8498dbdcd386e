// SPDX-License-Identifier: GPL-3.0-or-later
#include "dualcrane/rope_shaping.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <vector>

#include "dualcrane/angles.hpp"
#include "dualcrane/messages.hpp"
#include "enum_names.hpp"

namespace dualcrane {

namespace {

using Phasor = std::complex<double>;

// Each hoist's reference shaped like the trolleys' when the ropes change unequally (their
// difference swings the load); equal ropes hoisting together excite no swing and go unshaped.
RopeSchedule shaped_ropes(const CraneParams& crane, const HoistSpec& hoist, const Shaper& s,
                          double period_s, const std::shared_ptr<const SwingPhase>& phase) {
  RopeSchedule r = RopeSchedule::make(crane, hoist);
  if (!r.unequal()) return r;
  auto shape = [&](const TrajectoryPtr& d) -> TrajectoryPtr {
    if (!d) return d;
    return phase ? make_phase_shaped(d, s, period_s, phase) : make_shaped(d, s);
  };
  return RopeSchedule::of(crane, shape(r.displacement(0)), shape(r.displacement(1)), r.start());
}

// The swing left after the planned move on the design crane, as a phasor (theta1 about the
// final rest, theta1' / omega) at one instant after everything has stopped.
class Trim {
 public:
  Trim(const CraneParams& design, TrajectoryPtr reference, double period_s, const HoistSpec& hoist,
       std::shared_ptr<const SwingPhase> phase, const SimOptions& sim)
      : design_(design),
        reference_(std::move(reference)),
        period_(period_s),
        hoist_(hoist),
        phase_(std::move(phase)),
        sim_(sim) {}

  Phasor residual(const Shaper& s, double at) {
    ++runs;
    const RopeSchedule ropes = shaped_ropes(design_, hoist_, s, period_, phase_);
    const TrajectoryPtr x = make_phase_shaped(reference_, s, period_, phase_);
    SimOptions o = sim_;
    o.duration = at + 2 * o.output_step;
    o.record_samples = true;
    const SimResult r = simulate_hoisting(design_, *x, *x, ropes, o);
    const auto k = static_cast<std::size_t>(std::ceil(at / o.output_step - 1e-9));
    const SimSample& smp = r.samples.at(std::min(k, r.samples.size() - 1));
    const double w = phase_->omega(smp.t);
    return {smp.theta1 - r.final_rest.theta1, smp.theta1_dot / w};
  }

  // When everything the shaper moves has stopped, with a margin.
  double settled(const Shaper& s) const {
    const RopeSchedule ropes = shaped_ropes(design_, hoist_, s, period_, phase_);
    const double end =
        std::max(make_phase_shaped(reference_, s, period_, phase_)->duration(), ropes.end());
    return end + 5 * sim_.output_step;
  }

  int runs = 0;

 private:
  CraneParams design_;
  TrajectoryPtr reference_;
  double period_;
  HoistSpec hoist_;
  std::shared_ptr<const SwingPhase> phase_;
  SimOptions sim_;
};

// The trim's variables: amplitude moved from the first impulse to impulse j, then impulse j's
// phase [rad]. Both change the phasor by about its own size per unit, so the least-norm step
// weighs them alike.
Shaper moved(const Shaper& s, std::size_t var, double by, double period_s) {
  Shaper q = s;
  const std::size_t n = s.impulses.size() - 1;
  if (var < n) {
    q.impulses[0].amplitude -= by;
    q.impulses[var + 1].amplitude += by;
  } else {
    q.impulses[var - n + 1].time += by * period_s / kTwoPi;
  }
  return q;
}

bool usable(const Shaper& s) {
  for (std::size_t i = 0; i < s.impulses.size(); ++i) {
    if (!(s.impulses[i].amplitude > 0) || !std::isfinite(s.impulses[i].time)) return false;
    if (i > 0 && !(s.impulses[i].time > s.impulses[i - 1].time)) return false;
  }
  return true;
}

// One Newton step on the phasor z0 of s, least-norm over the variables (finite differences of
// 0.01); s itself when the step is not usable.
Shaper newton_step(const Shaper& s, const Phasor& z0, double at, double period_s, Trim& trim) {
  const std::size_t vars = 2 * (s.impulses.size() - 1);
  constexpr double d = 0.01;
  std::vector<Phasor> jac;
  for (std::size_t v = 0; v < vars; ++v)
    jac.push_back((trim.residual(moved(s, v, d, period_s), at) - z0) / d);
  // x = J^T (J J^T)^-1 (-z), J the 2 x vars real matrix of the phasor's parts.
  double rr = 0, ri = 0, ii = 0;
  for (const Phasor& c : jac) {
    rr += c.real() * c.real();
    ri += c.real() * c.imag();
    ii += c.imag() * c.imag();
  }
  const double det = rr * ii - ri * ri;
  if (!(std::abs(det) > 1e-300)) return s;
  const double l1 = (ii * -z0.real() + ri * z0.imag()) / det;
  const double l2 = (ri * z0.real() - rr * z0.imag()) / det;
  Shaper out = s;
  for (std::size_t v = 0; v < vars; ++v)
    out = moved(out, v, jac[v].real() * l1 + jac[v].imag() * l2, period_s);
  return usable(out) ? out : s;
}

// Newton steps until the phasor is below kTrimTarget (6e-4 deg), at most three; each kept only
// if it is better where it was aimed. A swing far from linear (a step's result no better) ends
// the trim with the best sequence found.
constexpr double kTrimTarget = 1e-5;  // [rad]
Shaper trimmed(const Shaper& s, double period_s, Trim& trim) {
  if (s.impulses.size() < 2) return s;
  Shaper best = s;
  double at = trim.settled(best);
  Phasor z = trim.residual(best, at);
  for (int step = 0; step < 3 && std::abs(z) > kTrimTarget; ++step) {
    const Shaper next = newton_step(best, z, at, period_s, trim);
    if (next == best) break;
    const double at_next = trim.settled(next);
    const Phasor zn = trim.residual(next, at_next);
    if (!(std::abs(zn) < std::abs(z))) break;
    best = next;
    z = zn;
    at = at_next;
  }
  return best;
}

}  // namespace

const char* to_string(RopeScheduleMode m) {
  return name_of(kRopeScheduleNames, m, "unknown");
}

RopeScheduleMode rope_schedule_from_string(const std::string& s) {
  if (const auto m = value_named(kRopeScheduleNames, s)) return *m;
  throw InputError("shaper.rope_schedule",
                   not_allowed_text("shaper.rope_schedule", s, "is not a rope schedule",
                                    one_of(kRopeScheduleNames)));
}

HoistingMove plan_hoisting_move(const CraneParams& plant, const CraneParams& design,
                                TrajectoryPtr reference, const Shaper& shaper, double period_s,
                                const HoistSpec& hoist, RopeScheduleMode mode, PeriodModel model,
                                const SimOptions& sim) {
  HoistingMove out;
  out.shaper = shaper;
  const bool shaped = shaper.impulses.size() > 1 && period_s > 0;
  if (mode == RopeScheduleMode::Fixed || !shaped) {
    out.trolleys = make_shaped(reference, shaper);
    out.ropes = shaped_ropes(plant, hoist, shaper, period_s, nullptr);
    return out;
  }
  out.phase = std::make_shared<SwingPhase>(design, RopeSchedule::make(design, hoist), model);
  if (mode == RopeScheduleMode::Phase) {
    Trim trim(design, reference, period_s, hoist, out.phase, sim);
    out.shaper = trimmed(shaper, period_s, trim);
    out.trim_simulations = trim.runs;
  }
  out.trolleys = make_phase_shaped(reference, out.shaper, period_s, out.phase);
  out.ropes = shaped_ropes(plant, hoist, out.shaper, period_s, out.phase);
  return out;
}

}  // namespace dualcrane
