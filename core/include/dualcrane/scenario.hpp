// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <optional>
#include <utility>

#include "dualcrane/config.hpp"

namespace dualcrane {

// One evaluated case: the periods of plant and design, the shaper designed from the design
// values, the shaped trolley trajectories, and the simulation of the plant.
struct CaseResult {
  Periods plant_periods;
  Periods design_periods;
  double design_period_s = 0;     // what the shaper is designed for; 0 for a custom sequence
  double reference_period_s = 0;  // what the case is judged against: reference_period()
  Shaper shaper;
  TrajectoryPtr reference;  // unshaped displacement
  TrajectoryPtr shaped;     // what both trolleys follow (same displacement, x2 = D + shaped)
  // With move.hoist: the plant's ropes as the hoists move them (shaped when they change
  // unequally), and the nonlinear runs spent trimming the shaper (RopeScheduleMode::Phase);
  // `shaper` is then the sequence as applied.
  std::optional<RopeSchedule> ropes;
  int trim_simulations = 0;
  // When following the ropes would have taken the shaped move past the move's max_velocity or
  // max_acceleration: the lower limits the reference was planned with instead [m/s, m/s^2].
  std::optional<std::pair<double, double>> reference_limits;
  SimResult sim;
};

// Validates everything first (InputError on any issue).
CaseResult run_case(const Config& c);
CaseResult run_case(const Checked<Config>& c);  // validated by the caller, not again

// Shaper only (no simulation), for previews.
Shaper design_for(const Config& c, double* design_period_s = nullptr);

// The oscillation period a case is judged against (sensitivity curves, insensitivity, the
// operating point): the period shaper.period_model gives for the design values, i.e. the
// design section's crane when there is one, else the plant's (`design_periods` are their
// periods). A classical shaper is designed for exactly this period; a custom sequence (e.g.
// from `dualcrane design`) was designed for none, but is judged against the same one.
// 0 when the model gives no period and nothing is built from it (unshaped, custom);
// InputError("shaper.period_model") when a classical shaper needs it.
double reference_period(const Periods& design_periods, const Config& c);
// The same from the config alone (validates the design values as design_for does).
double reference_period(const Config& c);

}  // namespace dualcrane
