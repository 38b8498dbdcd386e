// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "dualcrane/drivers/drives_config.hpp"
#include "dualcrane/hoist.hpp"
#include "dualcrane/hook_loads.hpp"
#include "dualcrane/linkage.hpp"
#include "dualcrane/params.hpp"
#include "dualcrane/trajectory.hpp"

// What the dual-drive controller executes: x_i(t) = start_i + displacement_i(t) for both
// trolleys, t from 0 to the longer of the two durations, and the limit check that must pass
// before a single setpoint is sent.
namespace dualcrane::drivers {

// Which way of moving the crane made a plan. Every one passes the same check (admit); the
// purpose only decides what the operator is told and that a settle move, made to cancel a
// swing, may start while the load swings (start_swing_limit_deg holds every other).
enum class MotionPurpose { Move, GoTo, Return, Settle, Calibration };
const char* to_string(MotionPurpose p);  // "move", "go_to", "return", "settle", "calibration"

struct MotionPlan {
  MotionPurpose purpose = MotionPurpose::Move;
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
  // The swing the load was measured to have when the plan was made, of unknown phase (half
  // its peak-to-peak about the rest angle [deg], take_measured_swing): the hook-load check
  // starts the plan from that swing at every phase and holds the worst, and the start
  // refuses a load that swings clearly more by then. 0: checked from a load at rest (or from
  // initial_swing, when that is set).
  double measured_swing_deg = 0;
  // The case's hoisting during the move (move.hoist). Without hoist drives the trolleys'
  // shaping would follow ropes this controller cannot move, so check_plan refuses it; with
  // them (DrivesConfig::hoists) each rope's profile (hoist_ropes()) is its hoist's reference,
  // checked against that drive's limits, and the run lasts until both ropes are done.
  std::optional<HoistSpec> hoist;
  // The ropes' profiles as planned with the trolleys' shaping (CaseResult::ropes: each hoist's
  // reference shaped when the ropes change unequally, as that swings the load). None: the
  // spec's plain profiles. check_plan refuses profiles that do not start from crane's ropes.
  std::optional<RopeSchedule> ropes;
  // What the hoists follow: `ropes` when given, else the spec's profiles from crane's lengths
  // (RopeSchedule::make); none without hoist or crane. Throws what RopeSchedule::make throws.
  std::optional<RopeSchedule> hoist_ropes() const;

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

// What a refusal is about, so that a console can say it in its own words and show it where it
// belongs (field and message stay the precise, English record).
enum class ViolationKind {
  Travel,            // a commanded position outside a drive's travel
  Speed,             // |v| over a drive's max_speed_m_s
  Acceleration,      // |a| over a drive's max_acceleration_m_s2
  StartOffset,       // a trolley stands away from where the plan starts
  Spacing,           // the start spacing differs from D
  Gap,               // the trolleys would collide
  HookLoad,          // a crane's predicted hook load over rated load x derating
  SlackRope,         // a rope's predicted hook load falls to zero or below
  PlanShape,         // no trajectory, not finite, hold or duration out of range
  NotAtRest,         // the plan does not end at standstill
  PredictionFailed,  // the model cannot predict the plan's hook loads
  Swinging,          // the load swings more now than start_swing_limit_deg allows
  State,             // the controller cannot start now (not armed, latched, a run on)
  RopeLength,        // a measured rope differs from the plan's by more than the tolerance
  Tilt,              // the payload's tilt on the measured ropes is beyond tilt_limit_deg
  Hoisting,          // the plan hoists during the move, and no hoist is driven here (or the
                     // hoisting has no crane to start from)
};
// "travel", "speed", ..., "swinging", "state", "rope_length", "tilt", "hoisting"
const char* to_string(ViolationKind k);

struct Violation {
  ViolationKind kind = ViolationKind::PlanShape;
  int drive = -1;       // 0 or 1 (2, 3 a hoist drive: DrivesConfig::drive); -1 for the pair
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
// rated load x tandem derating (field "crane.rated_loads.<i>", drive = the crane), and (whenever
// plan.crane is set, rated or not) that no rope's predicted hook load falls to zero or below
// (slack rope, field "crane.slack_rope.<i>"). Worst violation per (drive, limit), empty when
// the plan is allowed.
std::vector<Violation> check_plan(const DrivesConfig& cfg, const MotionPlan& plan,
                                  const CheckOptions& opt = {});

// Also requires each trolley to stand within its tracking limit of the plan's start, so the
// first setpoint cannot make it jump (actual positions as read from the drives).
// The hook-load part of check_plan alone (also what a studio plots): each crane's predicted
// hook load over the plan and one swing period past its motion, from plan.initial_swing; a plan
// that hoists from rest, on its ropes as they move (hoist_ropes()). Needs plan.crane and both
// trajectories. Throws what predict_hook_loads throws.
HookLoadSeries predict_plan_hook_loads(const MotionPlan& plan);
// How long a prediction of `plan` runs: the plan, and one swing period past its last motion
// (the trolleys', or the ropes' when `ropes` end later; the period on the ropes it ends on),
// which shows the swing and the loads the plan leaves. Needs plan.crane.
double prediction_span_s(const MotionPlan& plan, const std::optional<RopeSchedule>& ropes);

std::vector<Violation> check_start(const DrivesConfig& cfg, const MotionPlan& plan,
                                   const std::array<double, 2>& actual_m);

// What the drives say now, as far as a start depends on it.
inline constexpr double kSwingWindow_s = 10.0;  // covers a swing period up to ropes of ~60 m
// One rope's swing readings over the last kSwingWindow_s: the lowest and highest of them (each
// a mean of a few cycles, so that sensor noise is not taken for swing) [deg], and how long
// they cover [s].
struct SwingWindow {
  double min_deg = 0, max_deg = 0, span_s = 0;
};
struct LiveState {
  std::array<double, 2> position_m{};
  std::array<std::optional<SwingWindow>, 2> swing;   // none without a sensor or readings
  std::array<std::optional<double>, 2> ramp_time_s;  // as the converters report their ramps
  // Each crane's rope as its rope_length_sensor reads it [m]; none without one.
  std::array<std::optional<double>, 2> rope_length_m;
};
// Where the payload hangs at rest now: `crane`'s geometry at the trolleys' spacing, on the
// measured ropes when both are read (a hoist moves the rest angles: 11.5 deg at 10 m, 19.5 deg
// at 6 m for the paper's crane at D = 6 m), else on crane's own; none where it cannot assemble.
std::optional<Angles> rest_angles(const CraneParams& crane, const LiveState& live);
// The payload's tilt theta3 [rad] at rest on the measured ropes at the trolleys' spacing (the
// loop closed with `crane`'s geometry); none without both readings or where it cannot assemble.
std::optional<double> rest_tilt_rad(const CraneParams& crane, const LiveState& live);
// The rope part of check_live (motion_ropes.cpp): each measured rope against `crane`'s within
// rope_length_tolerance_m, and the tilt against tilt_limit_deg. Empty without readings.
std::vector<Violation> check_ropes_now(const DrivesConfig& cfg, const CraneParams& crane,
                                       const LiveState& live);
// check_plan's refusal of a plan that hoists during the move (plan.hoist set) without hoist
// drives.
std::optional<Violation> check_hoisting(const MotionPlan& plan);
// check_plan's hoisting part: without hoist drives check_hoisting(plan); with them, each rope's
// profile against its hoist drive's limits (its travel as rope length, speed, acceleration;
// fields "drives[N].limits.*" of the hoist's place N in the file, drive = 2 or 3), the worst
// per limit. Empty when the plan does not hoist or is allowed to.
std::vector<Violation> check_hoisting(const DrivesConfig& cfg, const MotionPlan& plan,
                                      const CheckOptions& opt = {});
// Rope i's swing [deg]: half the peak-to-peak of its readings over the window. A sensor's bias
// or a model's error in the rest angle shifts both extremes and does not count as swing.
std::optional<double> swing_amplitude(const LiveState& live, int i);
// How long the readings must cover before they tell whether the load swings: one swing period
// of `crane` at the trolleys' spacing, kSwingWindow_s at most.
double swing_watch_s(const CraneParams& crane, const LiveState& live);
// What only the moment of the start can tell: check_start, and (unless the plan is a settle
// move, or it has no crane) that neither rope swings more than cfg.start_swing_limit_deg (kind
// Swinging, field "start_swing_limit_deg"), judged only once its readings cover a swing
// period: a plan's prediction starts from a load at rest, and a swinging one can load a hook
// far beyond it. With rope length sensors, also (but for a calibration move, which measures the
// rope) that each rope is within cfg.rope_length_tolerance_m of the plan's crane (kind
// RopeLength) and the tilt within cfg.tilt_limit_deg (kind Tilt): the shaper's period and the
// hook-load verdict are the case's ropes'.
std::vector<Violation> check_live(const DrivesConfig& cfg, const MotionPlan& plan,
                                  const LiveState& live);
// Records in `plan` the swing the load has now (measured_swing_deg: the larger of both ropes'
// swing_amplitude, rounded up to kMeasuredSwingStep_deg so that a console re-checking a plan
// every few hundred ms does not ask for a new prediction at every reading). A settle plan
// carries its fitted swing in initial_swing and is left alone; so is a load not yet watched for
// swing_watch_s (the start refuses it then).
inline constexpr double kMeasuredSwingStep_deg = 0.1;
void take_measured_swing(MotionPlan& plan, const LiveState& live);
// The load's swing [deg]: the larger of both ropes' swing_amplitude, once their readings cover
// a swing period of `crane` (swing_watch_s); none while neither does.
std::optional<double> watched_swing(const CraneParams& crane, const LiveState& live);
// How much more a load may swing at the start than its plan's check assumed [deg].
inline constexpr double kSwingGrowthAllowed_deg = 0.5;
// The swing part alone (a jog has no plan: its crane is the console's).
std::optional<Violation> check_swing_now(const DrivesConfig& cfg, const CraneParams& crane,
                                         const LiveState& live);

// The gate every motion passes, in two halves (docs/motion_gate.md): this one, and the
// controller's start verdict (ControllerCore::start_verdict, check_live above).
// A plan with the verdict of check_plan, made once by admit() in the caller's thread (the
// hook-load prediction is a simulation: never on the controller's cycle, never on a GUI
// thread) and handed to the controller, which adds only what it alone knows at the start:
// where the trolleys stand, the swing the load has now, and its own state. Only admit() makes
// one, so a plan cannot reach the drives around the check.
class CheckedPlan {
 public:
  const MotionPlan& plan() const { return plan_; }
  const std::vector<Violation>& violations() const { return violations_; }
  bool ok() const { return violations_.empty(); }

 private:
  friend CheckedPlan admit(const DrivesConfig& cfg, MotionPlan plan, const CheckOptions& opt);
  CheckedPlan(MotionPlan p, std::vector<Violation> v)
      : plan_(std::move(p)), violations_(std::move(v)) {}
  MotionPlan plan_;
  std::vector<Violation> violations_;
};
CheckedPlan admit(const DrivesConfig& cfg, MotionPlan plan, const CheckOptions& opt = {});

}  // namespace dualcrane::drivers
