// SPDX-License-Identifier: GPL-3.0-or-later
#include "dualcrane/scenario.hpp"

#include <algorithm>
#include <cmath>

#include "config_checks.hpp"

namespace dualcrane {
namespace {

// Validates what the shaper design depends on, naming design.* fields when the design is
// separate (compute_periods alone would report them as crane.*).
void require_valid_design(const Config& c) {
  if (c.design) {
    require_valid(*c.design, "design.");
  } else {
    require_valid(c.crane, "crane.");
  }
  config_checks::validate_shaper(c.shaper);
}

// The period the shaper is designed for: the reference period, except that a custom sequence
// was not designed for any period of these values.
double design_period(const Periods& p, const Config& c) {
  const double t = reference_period(p, c);
  return c.shaper.type == ShaperType::Custom ? 0 : t;
}

Shaper shaper_from(const Config& c, double period_s) {
  if (c.shaper.type == ShaperType::Unshaped) return Shaper{};
  if (c.shaper.type == ShaperType::Custom)
    return custom_shaper(c.shaper.times, c.shaper.amplitudes);
  return design_shaper(c.shaper.type, period_s, {c.shaper.damping, c.shaper.vtol});
}

// A move with hoisting: shaped as shaper.rope_schedule says, on the design values, the plant
// simulated with its ropes. The run must outlast the hoists as it must the trolleys.
// The largest |v| and |a| of a trajectory over its motion: every 5 ms and at its breakpoints
// (either side), where a profile's acceleration jumps.
struct Peaks {
  double v = 0, a = 0;
};
Peaks peaks_of(const Trajectory& x) {
  Peaks p;
  auto at = [&](double t) {
    const Kinematics k = x.state(t);
    p.v = std::max(p.v, std::abs(k.v));
    p.a = std::max(p.a, std::abs(k.a));
  };
  for (double t = 0; t <= x.duration(); t += 0.005) at(t);
  for (double b : x.breakpoints()) {
    at(std::nextafter(b, 0.0));
    at(std::nextafter(b, b + 1));
  }
  return p;
}

HoistingMove plan_for(const Config& c, const CaseResult& r) {
  return plan_hoisting_move(c.crane, c.design_or_plant(), r.reference, r.shaper,
                            r.reference_period_s, *c.move.hoist, c.shaper.rope_schedule,
                            c.shaper.period_model, c.simulation);
}

// A move with hoisting: shaped as shaper.rope_schedule says, on the design values, the plant
// simulated with its ropes. The run must outlast the hoists as it must the trolleys.
// Following the ropes speeds the trolleys up where the ropes shorten (tau' = omega(t) /
// omega(tau) > 1), which a classical shaper never does: the shaped move could exceed the move's
// max_velocity and max_acceleration. The reference is then slowed by what the shaped move
// exceeds them by and planned again (at most three times), so what the drives are sent keeps
// the move's limits; CaseResult::reference_limits says what the reference was given.
CaseResult run_hoisting_case(const Config& c, CaseResult r) {
  HoistingMove mv = plan_for(c, r);
  MoveSpec move = c.move;
  for (int i = 0; i < 3 && move.profile != MoveProfile::Exponential; ++i) {
    const Peaks pk = peaks_of(*mv.trolleys);
    const double fv = pk.v / c.move.max_velocity, fa = pk.a / c.move.max_acceleration;
    if (fv <= 1 + 1e-9 && fa <= 1 + 1e-9) break;
    if (fv > 1 + 1e-9) move.max_velocity /= fv * (1 + 1e-6);
    if (fa > 1 + 1e-9) move.max_acceleration /= fa * (1 + 1e-6);
    r.reference = make_trajectory(move);
    r.reference_limits = {move.max_velocity, move.max_acceleration};
    mv = plan_for(c, r);
  }
  r.shaper = mv.shaper;
  r.shaped = mv.trolleys;
  r.trim_simulations = mv.trim_simulations;
  config_checks::require_covers_move(c.simulation, *r.shaped);
  config_checks::require_covers_move(c.simulation,
                                     *make_delayed(make_stationary(), mv.ropes.end()));
  r.sim = simulate_hoisting(c.crane, *r.shaped, *r.shaped, mv.ropes, c.simulation);
  r.ropes = std::move(mv.ropes);
  return r;
}

}  // namespace

// Unshaped and custom runs build nothing from the period, so an eq. 16 outside its validity is
// only an error when a shaper would be designed for it (reported as 0 otherwise).
double reference_period(const Periods& p, const Config& c) {
  double t = p.linearized_s;
  if (c.shaper.period_model == PeriodModel::Formula16) t = p.formula16_s;
  if (c.shaper.period_model == PeriodModel::SinglePendulum) t = p.single_pendulum_s;
  const bool usable = std::isfinite(t) && t > 0 &&
                      (c.shaper.period_model != PeriodModel::Formula16 || p.formula16_valid);
  if (usable) return t;
  if (c.shaper.type == ShaperType::Unshaped || c.shaper.type == ShaperType::Custom) return 0;
  throw InputError("shaper.period_model",
                   "shaper.period_model = \"" + std::string(to_string(c.shaper.period_model)) +
                       "\" gives no period for the " + (c.design ? "design" : "crane") + " values" +
                       (p.formula16_note.empty() ? "" : ": " + p.formula16_note) +
                       "; use \"linearized\"");
}

double reference_period(const Config& c) {
  require_valid_design(c);
  return reference_period(compute_periods(c.design_or_plant()), c);
}

Shaper design_for(const Config& c, double* design_period_s) {
  require_valid_design(c);
  const double t = design_period(compute_periods(c.design_or_plant()), c);
  if (design_period_s != nullptr) *design_period_s = t;
  return shaper_from(c, t);
}

CaseResult run_case(const Config& c) {
  return run_case(check(c));
}

CaseResult run_case(const Checked<Config>& checked) {
  const Config& c = *checked;
  CaseResult r;
  r.reference = make_trajectory(c.move);

  r.plant_periods = compute_periods(plant_of(checked));
  r.design_periods = c.design ? compute_periods(design_of(checked)) : r.plant_periods;
  r.reference_period_s = reference_period(r.design_periods, c);
  r.design_period_s = design_period(r.design_periods, c);
  r.shaper = shaper_from(c, r.design_period_s);
  if (c.move.hoist) return run_hoisting_case(c, std::move(r));
  r.shaped = make_shaped(r.reference, r.shaper);
  config_checks::require_covers_move(c.simulation, *r.shaped);

  // Both trolleys follow the same displacement, so the spacing stays D (the paper's case).
  r.sim = simulate(plant_of(checked), *r.shaped, *r.shaped, simulation_of(checked));
  return r;
}

}  // namespace dualcrane
