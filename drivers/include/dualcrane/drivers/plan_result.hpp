// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <optional>

#include "dualcrane/drivers/drives_config.hpp"
#include "dualcrane/drivers/motion_plan.hpp"
#include "dualcrane/params.hpp"
#include "dualcrane/run_result.hpp"

// The result a run is measured by and the one its plan predicts, each from the same crane and
// options, so that they compare (core/run_result.hpp measures both the same way).
namespace dualcrane::drivers {

// The options for measuring a run of `crane` (its trolley_spacing: the trolleys' spacing):
// the crane's swing period there, its rating, the drives' standstill speed and `hold_s`.
ResultOptions result_options(const DrivesConfig& cfg, const CraneParams& crane, double hold_s);

// The model's result for `plan` (needs plan.crane; none without it): its crane at the plan's
// start spacing, from plan.initial_swing, sampled at the drives' cycle, over the motion and
// plan.hold_s (two periods when 0). A simulation: call it off the controller's cycle and off
// a GUI thread. Throws what predict_run throws.
std::optional<RunResult> predict_plan_result(const DrivesConfig& cfg, const MotionPlan& plan);

}  // namespace dualcrane::drivers
