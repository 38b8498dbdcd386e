// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <array>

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
