// SPDX-License-Identifier: GPL-3.0-or-later
// Degrees and radians: the model computes in radians, people read degrees. One pair of factors
// for every file, named for the direction they convert (a bare "kDeg" meant either).
#pragma once

#include <numbers>

namespace dualcrane {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kTwoPi = 2 * std::numbers::pi;
inline constexpr double kDegPerRad = 180.0 / std::numbers::pi;  // rad × this = deg
inline constexpr double kRadPerDeg = std::numbers::pi / 180.0;  // deg × this = rad

}  // namespace dualcrane
