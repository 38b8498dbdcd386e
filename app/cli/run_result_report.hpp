// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <nlohmann/json.hpp>
#include <optional>

#include "dualcrane/drivers/drives_config.hpp"
#include "dualcrane/drivers/motion_plan.hpp"
#include "dualcrane/run_result.hpp"

// A run's result, measured and predicted, in `run`'s summary (docs/cli.md: "measured" and
// "predicted").
namespace dualcrane::cli {

// The model's result for the plan as started, or none (no crane, or a plan the model cannot
// follow: said on stderr, the run's own report is not lost for it).
std::optional<RunResult> predicted_result(const drivers::DrivesConfig& drives,
                                          const std::optional<drivers::MotionPlan>& plan);

// The JSON block: peak_swing_deg, residual_swing_deg (null without a hold of half a period),
// residual_sigma_deg, fitted_period_s, hold_s, motion_end_s, hook_loads [{peak_n, limit_n,
// utilisation}, ...] (nulls where there is no reading or no rating). null for none.
nlohmann::json result_json(const std::optional<RunResult>& r);

// The text lines: predicted beside measured for the peak and residual swing and each hook load.
void print_result(const std::optional<RunResult>& predicted,
                  const std::optional<RunResult>& measured);

}  // namespace dualcrane::cli
