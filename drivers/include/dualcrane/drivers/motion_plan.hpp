// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "dualcrane/drivers/drives_config.hpp"
#include "dualcrane/hook_loads.hpp"
#include "dualcrane/params.hpp"
#include "dualcrane/trajectory.hpp"

// What the dual-drive controller executes: x_i(t) = start_i + displacement_i(t) for both
// trolleys, t from 0 to the longer of the two durations, and the limit check that must pass
// before a single setpoint is sent.
namespace dualcrane::drivers {

struct MotionPlan {
  std::array<TrajectoryPtr, 2> displacement;  // shaped trajectories (may differ)
  std::array<double, 2> start_m{0.0, 0.0};    // where each trolley is when the move begins
  double nominal_spacing_m = 0;               // D of the tandem lift (informative, checked at t=0)
  // After both motions end the trolleys hold their final positions this long, still under
  // control and logged every cycle, so the swing they leave behind is recorded (calibration,
  // measured residual swing). 0 = the run completes once both stand still.
  double hold_s = 0;
  // The crane the plan was made for: swing_limit_deg measures the swing from its static
  // equilibrium at the trolleys' actual spacing. None: the swing is recorded, not supervised.
  // With crane.rating.rated_loads, check_plan also refuses a plan whose predicted hook load
  // (the model's rope tension, from the trolleys' spacing at the start) exceeds a crane's limit.
  std::optional<CraneParams> crane;
  // The swing the payload has when the plan starts (a settle move starts from a swinging
  // load); the hook-load prediction starts from it. Default: hanging still.
  SwingStart initial_swing;

  double motion_end_s() const;  // max of both displacements' durations
  double duration_s() const;    // motion_end_s() + hold_s
  double commanded_position(int drive, double t) const;
  double commanded_velocity(int drive, double t) const;
  double commanded_acceleration(int drive, double t) const;
  std::string describe() const;
};

// The paper's case: both trolleys follow the same shaped displacement, x2 = x1 + D.
MotionPlan make_tandem_plan(TrajectoryPtr shaped, double x1_start_m, double spacing_m,
                            std::optional<CraneParams> crane = {});

struct Violation {
  int drive = -1;       // 0 or 1; -1 for both / the pair
  std::string field;    // limit that is exceeded, as a drives-file path:
                        // "drives[0].limits.max_speed_m_s", "spacing_error_limit_m", "plan"
  double value = 0;     // the worst value the plan reaches
  double limit = 0;     // the allowed bound that value crosses
  double at_s = 0;      // when in the plan
  std::string message;  // full sentence: drive, quantity, value, allowed range, time
};

struct CheckOptions {
  double sample_step_s = 0.001;  // fine sampling; breakpoints and their neighbours are added
  double tolerance = 1e-9;       // slack for rounding at the limit itself
};

// Checks the whole plan against each drive's travel, speed and acceleration limits, that the
// plan is finite and has trajectories, that the commanded spacing at t = 0 matches D within
// the spacing limit, and (when plan.crane is rated) each crane's predicted hook load against
// rated load x tandem derating (field "crane.rated_loads.<i>", drive = the crane). Worst
// violation per (drive, limit), empty when the plan is allowed.
std::vector<Violation> check_plan(const DrivesConfig& cfg, const MotionPlan& plan,
                                  const CheckOptions& opt = {});

// Also requires each trolley to stand within its tracking limit of the plan's start, so the
// first setpoint cannot make it jump (actual positions as read from the drives).
// The hook-load part of check_plan alone (also what a studio plots): each crane's predicted
// hook load over the plan and one swing period past its motion, from plan.initial_swing. Needs
// plan.crane and both trajectories. Throws what predict_hook_loads throws.
HookLoadSeries predict_plan_hook_loads(const MotionPlan& plan);

std::vector<Violation> check_start(const DrivesConfig& cfg, const MotionPlan& plan,
                                   const std::array<double, 2>& actual_m);

}  // namespace dualcrane::drivers
