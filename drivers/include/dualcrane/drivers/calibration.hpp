// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <array>
#include <string>

#include "dualcrane/config.hpp"
#include "dualcrane/drivers/drives_config.hpp"
#include "dualcrane/drivers/motion_plan.hpp"

// The commissioning test move, shared by `dualcrane calibrate` and the studio's Calibrate page
// so both excite the swing the same way: an unshaped trapezoid at a fraction of the slower
// drive's limits (the swing comes from the move, and the drives follow it without hitting a
// limit), the shortest distance whose predicted residual swing is large enough to identify,
// toward the side with more room, then the free swing recorded long enough for the fit to
// separate period from damping.
namespace dualcrane::drivers {

inline constexpr double kTestMoveLimitFraction = 0.6;
// The free swing recorded after the move: at least this long and this many periods.
inline constexpr double kMinRecordS = 30.0;
inline constexpr double kRecordPeriods = 6.0;

// The test move over `distance` [m] (signed).
MoveSpec test_move(const DrivesConfig& d, double distance);

// The residual swing of trolley 1's rope [deg] the config's model predicts for an unshaped
// test move `m`.
double predicted_residual_deg(const Config& c, const MoveSpec& m);

// How far both trolleys may travel each way from `x` [m].
struct TravelRoom {
  double plus = 0, minus = 0;
};
TravelRoom travel_room(const DrivesConfig& d, const std::array<double, 2>& x);

struct TestDistance {
  double distance_m = 0;              // signed
  double predicted_residual_deg = 0;  // what the config's model predicts it leaves
  bool reaches_min_swing = false;     // false: no distance within the travel excites enough
};
// The shortest test distance (toward the side with more room) whose predicted residual swing
// is at least `min_swing_deg`: the residual of an unshaped move oscillates with its length, so
// a grid is scanned rather than a formula trusted. When none reaches it, the distance with the
// largest predicted residual (reaches_min_swing false). Throws InputError(field) when the
// trolleys stand at their travel limits.
TestDistance choose_test_distance(const Config& c, const DrivesConfig& d,
                                  const std::array<double, 2>& x, double min_swing_deg,
                                  const std::string& field = "--distance");

// The free swing recorded after the test move [s]: max(kMinRecordS, kRecordPeriods periods
// of `crane`).
double calibration_record_s(const CraneParams& crane);

// The test move `m` as a tandem plan from where the trolleys stand (their actual spacing, not
// the config's), holding control and the log for `record_s` after the motion.
MotionPlan calibration_plan(const MoveSpec& m, const std::array<double, 2>& x,
                            const CraneParams& crane, double record_s);

}  // namespace dualcrane::drivers
