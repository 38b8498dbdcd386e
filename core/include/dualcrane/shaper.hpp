// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "dualcrane/trajectory.hpp"

namespace dualcrane {

// Custom: impulses given as numbers (shaper.times, shaper.amplitudes), e.g. from
// `dualcrane design`; not designed from a period. Last, so the others keep their values.
// Each type's key, name and design are in kShaperRegistry (shaper_registry.hpp).
enum class ShaperType { Unshaped, ZV, ZVD, ZVDD, EI, EI2, EI3, MZV, ThreeEqual, Custom };
// The registry's key: "unshaped", "zv", ..., "custom"
const char* to_string(ShaperType t);
ShaperType shaper_type_from_string(const std::string& s);  // throws InputError("shaper.type")
// The classical shapers designed from a period: without Unshaped and without Custom.
std::vector<ShaperType> all_shaper_types();
bool shaper_uses_vtol(ShaperType t);
bool shaper_uses_damping(ShaperType t);

struct Impulse {
  double time = 0;       // [s]
  double amplitude = 0;  // sum over a shaper = 1
  bool operator==(const Impulse&) const = default;
};

struct Shaper {
  ShaperType type = ShaperType::Unshaped;
  std::vector<Impulse> impulses{{0.0, 1.0}};
  double duration() const { return impulses.empty() ? 0.0 : impulses.back().time; }
  bool operator==(const Shaper&) const = default;
};

// Largest damping ratio a shaper is designed or analysed for (0 <= zeta <= this). The shaper's
// length grows like 1/sqrt(1 - zeta^2), and the work of analysing it with it: 0.9999999 took
// seconds, closer to 1 minutes and more. Up to this bound every design and analysis here takes
// well under a second; a swing damped that much barely oscillates anyway.
inline constexpr double kMaxShaperDamping = 0.999;

struct ShaperOptions {
  double damping = 0.0;  // zeta, 0 <= zeta <= kMaxShaperDamping
  double vtol = 0.05;    // tolerable vibration for EI families, 0 < vtol < 1
};

// Designs a shaper for the oscillation period `period_s` (undamped natural period 2pi/omega_n).
// Throws InputError naming "shaper.period", "shaper.damping" or "shaper.vtol" on bad input, and
// "shaper.type" for Custom (its impulses are given, see custom_shaper).
Shaper design_shaper(ShaperType type, double period_s, const ShaperOptions& opt = {});

// What a custom impulse sequence may be: enough for any convolution of the classical shapers
// a crane needs, and no longer than a move is ever delayed.
inline constexpr std::size_t kMaxCustomImpulses = 32;
inline constexpr double kMaxCustomDuration = 600.0;  // [s]
inline constexpr double kCustomAmplitudeSumTolerance = 1e-9;

// The one check of a given impulse sequence: 1..kMaxCustomImpulses impulses, times finite,
// starting at 0 and strictly ascending up to kMaxCustomDuration, amplitudes finite and > 0
// summing to 1 within kCustomAmplitudeSumTolerance, as many amplitudes as times. Throws
// InputError("shaper.times" / "shaper.amplitudes") naming the element, its value and the range.
Shaper custom_shaper(const std::vector<double>& times, const std::vector<double>& amplitudes);

// Percentage residual vibration (0..1, relative to an unshaped step) at natural frequency
// omega [rad/s] with damping ratio zeta.
double residual_vibration(const Shaper& s, double omega, double zeta);

struct SensitivityPoint {
  double frequency_ratio;  // omega / omega_design
  double vibration;        // V in 0..1
};
std::vector<SensitivityPoint> sensitivity_curve(const Shaper& s, double omega_design, double zeta,
                                                double ratio_from = 0.0, double ratio_to = 2.0,
                                                int points = 401);
// Width of the normalised frequency band around omega_design where V <= vtol (I(Vtol)).
double insensitivity(const Shaper& s, double omega_design, double zeta, double vtol);

// Impulse sequence of applying a then b (times add, amplitudes multiply), merged and sorted.
Shaper convolve(const Shaper& a, const Shaper& b);

// xs(t) = sum_i A_i x(t - t_i): exact, evaluated analytically at any t.
TrajectoryPtr make_shaped(TrajectoryPtr base, const Shaper& s);

}  // namespace dualcrane
