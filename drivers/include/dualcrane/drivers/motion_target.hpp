// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "dualcrane/config.hpp"
#include "dualcrane/drivers/controller.hpp"
#include "dualcrane/drivers/motion_plan.hpp"
#include "dualcrane/settle.hpp"
#include "dualcrane/shaper.hpp"

// Plans that start from where the trolleys stand: a shaped move to an absolute target, and a
// settle move that cancels the swing the load has. The CLI (`run --to`, `run --settle`) and the
// studio make their plans here.
namespace dualcrane::drivers {

// Where the trolleys stand, as well as it is known: the live reading when `live` is connected
// with both links up, else the simulated models' positions (`sim_models`, the built-in drives
// a console keeps between runs), else each simulated drive's start, else trolley 1 at 0 and
// trolley 2 at spacing_m. Only the live reading is a measurement; the rest are what a plan
// made before connecting (a dry run, a disconnected console) assumes, and a real run re-plans
// from the drives' first reading.
std::array<double, 2> where_trolleys_stand(
    const DrivesConfig& d, double spacing_m, const Snapshot* live = nullptr,
    const std::array<std::optional<double>, 2>& sim_models = {});

// Trolley 1 targets that keep both trolleys inside their travel at spacing `spacing_m`:
// [max(min1, min2 - s), min(max1, max2 - s)].
struct TargetRange {
  double min_m = 0, max_m = 0;
  bool contains(double x1) const { return x1 >= min_m && x1 <= max_m; }
};
TargetRange x1_target_range(const DrivesConfig& d, double spacing_m);
// InputError(field) naming the field, the value and the allowed range when x1_target is not a
// finite number in x1_target_range.
void require_x1_target(const DrivesConfig& d, double x1_target_m, double spacing_m,
                       const std::string& field);

// The shaped move of both trolleys from `from_m` (where they stand) to trolley 1 at x1_target_m,
// trolley 2 keeping the spacing it has (the move is a rigid translation; check_plan holds that
// spacing to the config's D within spacing_error_limit_m). The move is the config's profile with
// its distance (alpha for the exponential profile) replaced by the distance to go, shaped by
// `shaper`; a target within 1 um of where trolley 1 stands plans no motion. The plan carries
// `crane` (its rating for the hook-load check) and D = crane.trolley_spacing.
MotionPlan plan_to_target(const std::array<double, 2>& from_m, double x1_target_m,
                          const MoveSpec& move, const Shaper& shaper, const CraneParams& crane);

// A settle move planned from the swing measured while the trolleys stand still.
struct SettlePlan {
  MotionPlan plan;
  SwingEstimate swing;  // fitted to the readings
  SettleDesign design;
};
// theta1 readings [deg] of trolley 1's sensor at times t_s (the controller's clock, NaN = no
// reading; the last 1.5 swing periods are fitted), the plan to start at start_at_s on that
// clock. The crane's period, travel and the slower drive's speed and acceleration limits bound
// the move. Throws InputError("swing"/"settle") as estimate_swing / require_measurable /
// design_settle do: a fitted swing not well above the sensor's noise is refused.
SettlePlan plan_settle(const DrivesConfig& d, const CraneParams& crane,
                       const std::array<double, 2>& standing_m, const std::vector<double>& t_s,
                       const std::vector<double>& theta1_deg, double start_at_s);

}  // namespace dualcrane::drivers
