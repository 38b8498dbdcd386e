// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "dualcrane/config.hpp"
#include "dualcrane/drivers/drives_config.hpp"
#include "dualcrane/drivers/motion_plan.hpp"

// The verification moves of a calibration, shared by `dualcrane calibrate --verify` and the
// studio's Calibrate page: the config's own move, shaped, run once with the old config and
// once with the calibrated one, each from a load at rest and each held still afterwards so its
// residual swing is measured. The two measured residuals are the commissioning record's
// before and after.
namespace dualcrane::drivers {

// A swing below this [deg] is taken as rest: a verification move starts from it, no settle
// move is made for it.
inline constexpr double kRestSwingDeg = 0.03;

// The load's swing as a settle move fits it (estimate_swing over 1.5 swing periods of `crane`
// at the trolleys' spacing `at`, on trolley 1's readings `t_s`, `theta1_deg`), and whether that
// is rest: below kRestSwingDeg, or within the sensor's noise (under kMeasurableSigmas standard
// errors), where a settle move would refuse it as nothing to cancel. The one judgement of rest
// for `calibrate --verify` and the studio's verification step. None while the readings cover
// less than the window.
struct RestCheck {
  double amplitude_deg = 0;
  bool at_rest = false;
};
std::optional<RestCheck> rest_check(const CraneParams& crane, const std::array<double, 2>& at,
                                    const std::vector<double>& t_s,
                                    const std::vector<double>& theta1_deg);

// The hold after each verification move [s]: 2 periods of the identified plant, at least 5 s,
// so the residual's fit refines the period (it needs 1.5).
double verification_hold_s(const CraneParams& identified);

struct VerificationMove {
  MotionPlan plan;
  double distance_m = 0;  // trolley 1's travel, signed
};
// The config's move (its distance, or alpha for the exponential profile) shaped by the
// config's shaper, from where the trolleys stand `from` toward the side with more room, held
// `hold_s` after the motion. Throws what design_for and plan_to_target throw.
VerificationMove verification_plan(const Config& c, const DrivesConfig& d,
                                   const std::array<double, 2>& from, double hold_s);

}  // namespace dualcrane::drivers
