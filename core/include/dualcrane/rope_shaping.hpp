// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <memory>
#include <string>

#include "dualcrane/hoist.hpp"
#include "dualcrane/periods.hpp"
#include "dualcrane/rope_phase.hpp"
#include "dualcrane/shaper.hpp"

// How a move with hoisting is shaped (docs/model.md, "Shaping while hoisting"): JSON
// shaper.rope_schedule.
namespace dualcrane {

enum class RopeScheduleMode {
  // The impulses follow the swing's phase (make_phase_shaped), and their amplitudes and phases
  // are then trimmed on the nonlinear model of the planned move (the design values) until it
  // leaves no residual swing: one Newton step on the swing's phasor after the move, the least
  // change to the shaper that nulls it. The default with move.hoist.
  Phase,
  // The impulses follow the swing's phase, untrimmed.
  Warp,
  // The shaper as designed for the rope lengths at the start, impulses at fixed times.
  Fixed,
};
const char* to_string(RopeScheduleMode m);  // "phase", "warp", "fixed"
RopeScheduleMode rope_schedule_from_string(
    const std::string& s);  // InputError("shaper.rope_schedule")

// What the trolleys and the hoists follow in a move with hoisting.
struct HoistingMove {
  Shaper shaper;           // as applied: the trimmed sequence for Phase
  TrajectoryPtr trolleys;  // the shaped reference both trolleys follow
  RopeSchedule ropes;      // the plant's ropes; each hoist's reference shaped too when unequal
  std::shared_ptr<const SwingPhase> phase;  // of the design values (null for Fixed)
  int trim_simulations = 0;                 // nonlinear runs the trim spent
};

// Plans the move: `reference` shaped by `shaper` (designed for period_s, or judged against it
// for a custom sequence) for `mode`, on the design crane `design`, the plant's ropes from `plant`.
// `sim` bounds the trim's runs (its tolerance and output step). Throws InputError as the parts do.
HoistingMove plan_hoisting_move(const CraneParams& plant, const CraneParams& design,
                                TrajectoryPtr reference, const Shaper& shaper, double period_s,
                                const HoistSpec& hoist, RopeScheduleMode mode, PeriodModel model,
                                const SimOptions& sim);

}  // namespace dualcrane
