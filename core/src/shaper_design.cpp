// SPDX-License-Identifier: GPL-3.0-or-later
//
// Damped zero-vibration families share one construction: impulses every `phase` radians of the
// damped oscillation (t_k = k phase / omega_d), amplitudes proportional to the undamped ones times
// K^k with K = exp(-zeta phase / sqrt(1 - zeta^2)). The factor K^k exactly cancels the decay
// exp(zeta omega_n t_k) in the residual-vibration vector, so the undamped zero at omega_n carries
// over to the damped system unchanged, including its multiplicity (ZVD, ZVDD).
//
// MZV (Singhose's "modified ZV"): three impulses 3/8 of a damped period apart (phase 3 pi / 4).
// With symmetric undamped amplitudes A1 = A3, the zero-vibration condition
// A1 (1 + e^{2i phase}) + A2 e^{i phase} = 0 gives A2 = -2 A1 cos(phase), and sum = 1 gives
// A1 = 1 / (2 - 2 cos phase): for phase = 3 pi / 4, A1 = 1 - 1/sqrt(2), A2 = sqrt(2) - 1. This is
// the definition used by Klipper's shaper_defs.py (Butyugin), which credits Singhose; we did not
// find Singhose's original text, so it is stated here from the derivation above. Phase pi is
// ZVD, and phase 2 pi / 3 is exactly the paper's three-equal-impulse shaper.
//
// ThreeEqual: the paper's "complex" shaper, 1/3 at 0, T/3, 2T/3, is this same family at phase
// 2 pi / 3. For zeta > 0 we use the damped member (amplitudes 1 : K : K^2, normalised, at 0,
// Td/3, 2Td/3), which keeps zero vibration at the damped design frequency; the amplitudes are
// then no longer equal. The paper itself only uses zeta = 0, where this reduces to 1/3 each.

#include <cmath>
#include <numbers>
#include <string>

#include "dualcrane/messages.hpp"
#include "dualcrane/params.hpp"
#include "dualcrane/shaper.hpp"
#include "dualcrane/shaper_registry.hpp"
#include "range_messages.hpp"
#include "shaper_ei_solver.hpp"
#include "shaper_limits.hpp"

namespace dualcrane {
namespace {

using std::numbers::pi;

// phase: radians of damped oscillation between impulses; undamped: amplitudes for zeta = 0.
Shaper phase_family(ShaperType type, double period_s, double zeta, double phase,
                    const std::vector<double>& undamped) {
  const double root = std::sqrt(1 - zeta * zeta);
  const double k = std::exp(-zeta * phase / root);
  const double omega_d = 2 * pi / period_s * root;
  Shaper s{type, {}};
  double weight = 1, sum = 0;
  for (std::size_t i = 0; i < undamped.size(); ++i) {
    s.impulses.push_back({static_cast<double>(i) * phase / omega_d, undamped[i] * weight});
    sum += undamped[i] * weight;
    weight *= k;
  }
  for (auto& imp : s.impulses) imp.amplitude /= sum;
  return s;
}

// EI with `humps` humps: the solver works in omega_n t, scaled here to the period.
Shaper extra_insensitive(ShaperType type, int humps, double period_s, const ShaperOptions& opt) {
  Shaper s{type, ei_solver::design(humps, opt.vtol, opt.damping)};
  const double omega_n = 2 * pi / period_s;
  for (auto& imp : s.impulses) imp.time /= omega_n;
  return s;
}

}  // namespace

namespace shaper_designs {

Shaper unshaped(double, const ShaperOptions&) {
  return Shaper{};
}
Shaper zv(double period_s, const ShaperOptions& opt) {
  return phase_family(ShaperType::ZV, period_s, opt.damping, pi, {0.5, 0.5});
}
Shaper zvd(double period_s, const ShaperOptions& opt) {
  return phase_family(ShaperType::ZVD, period_s, opt.damping, pi, {0.25, 0.5, 0.25});
}
Shaper zvdd(double period_s, const ShaperOptions& opt) {
  return phase_family(ShaperType::ZVDD, period_s, opt.damping, pi, {0.125, 0.375, 0.375, 0.125});
}
Shaper ei(double period_s, const ShaperOptions& opt) {
  return extra_insensitive(ShaperType::EI, 1, period_s, opt);
}
Shaper ei2(double period_s, const ShaperOptions& opt) {
  return extra_insensitive(ShaperType::EI2, 2, period_s, opt);
}
Shaper ei3(double period_s, const ShaperOptions& opt) {
  return extra_insensitive(ShaperType::EI3, 3, period_s, opt);
}
Shaper mzv(double period_s, const ShaperOptions& opt) {
  const double r2 = std::sqrt(2.0);
  return phase_family(ShaperType::MZV, period_s, opt.damping, 0.75 * pi,
                      {1 - 1 / r2, r2 - 1, 1 - 1 / r2});
}
Shaper three_equal(double period_s, const ShaperOptions& opt) {
  return phase_family(ShaperType::ThreeEqual, period_s, opt.damping, 2 * pi / 3,
                      {1.0 / 3, 1.0 / 3, 1.0 / 3});
}
Shaper custom(double, const ShaperOptions&) {
  throw InputError("shaper.type",
                   "shaper.type = \"custom\" is not designed from a period: its impulses are "
                   "shaper.times and shaper.amplitudes");
}

}  // namespace shaper_designs

const char* to_string(ShaperType t) {
  const ShaperInfo* info = find_shaper_info(t);
  return info ? info->key : "unknown";
}

ShaperType shaper_type_from_string(const std::string& s) {
  std::string allowed;
  for (const auto& info : kShaperRegistry) {
    if (s == info.key) return info.type;
    allowed += (allowed.empty() ? "" : ", ") + std::string(info.key);
  }
  throw InputError("shaper.type",
                   not_allowed_text("shaper.type", s, "is not a shaper", "one of " + allowed));
}

std::vector<ShaperType> all_shaper_types() {
  std::vector<ShaperType> out;
  for (const auto& info : kShaperRegistry)
    if (info.classical) out.push_back(info.type);
  return out;
}

bool shaper_uses_vtol(ShaperType t) {
  const ShaperInfo* info = find_shaper_info(t);
  return info && info->uses_vtol;
}

bool shaper_uses_damping(ShaperType t) {
  const ShaperInfo* info = find_shaper_info(t);
  return info && info->uses_damping;
}

Shaper custom_shaper(const std::vector<double>& times, const std::vector<double>& amplitudes) {
  namespace rm = range_messages;
  const auto element = [](const char* name, std::size_t i) {
    return std::string(name) + "[" + std::to_string(i) + "]";
  };
  if (times.empty() || times.size() > kMaxCustomImpulses)
    throw InputError("shaper.times", "shaper.times has " + std::to_string(times.size()) +
                                         " impulse times (allowed: 1 to " +
                                         std::to_string(kMaxCustomImpulses) +
                                         " for shaper.type \"custom\")");
  if (amplitudes.size() != times.size())
    throw InputError("shaper.amplitudes",
                     "shaper.amplitudes has " + std::to_string(amplitudes.size()) +
                         " values (allowed: one per impulse time, shaper.times has " +
                         std::to_string(times.size()) + ")");
  // Each element's error names the element (shaper.times[i]) and carries its value, unit and
  // allowed range apart, so a front end can say it in its own words and point at the row.
  Shaper s{ShaperType::Custom, {}};
  double sum = 0;
  for (std::size_t i = 0; i < times.size(); ++i) {
    const double t = times[i];
    if (i == 0) {
      if (t != 0) {
        const std::string time_field = element("shaper.times", 0);
        throw InputError(
            time_field,
            out_of_range_text(time_field, t, "s", "0 s, the first impulse starts the move"), t, "s",
            "value = 0 s");
      }
    } else {
      const double prev = times[i - 1];
      if (!std::isfinite(t) || !(t > prev) || t > kMaxCustomDuration) {
        const std::string time_field = element("shaper.times", i);
        const std::string allowed = bounds_text(prev, false, kMaxCustomDuration, true, "s");
        throw InputError(
            time_field,
            out_of_range_text(time_field, t, "s",
                              allowed + ", after shaper.times[" + std::to_string(i - 1) + "]"),
            t, "s", allowed);
      }
    }
    const double a = amplitudes[i];
    if (!std::isfinite(a) || !(a > 0) || a > 1) {
      const std::string field = element("shaper.amplitudes", i);
      const std::string allowed = bounds_text(0, false, 1, true);
      throw InputError(field, out_of_range_text(field, a, "", allowed), a, "", allowed);
    }
    sum += a;
    s.impulses.push_back({t, a});
  }
  if (std::abs(sum - 1) > kCustomAmplitudeSumTolerance)
    throw InputError("shaper.amplitudes",
                     "shaper.amplitudes sum to " + rm::number_text(sum) +
                         ", which is out of range (allowed: 1 within " +
                         rm::number_text(kCustomAmplitudeSumTolerance) +
                         ", so the move still ends where it should)",
                     sum, "", "|value - 1| <= " + rm::number_text(kCustomAmplitudeSumTolerance));
  return s;
}

Shaper design_shaper(ShaperType type, double period_s, const ShaperOptions& opt) {
  namespace rm = range_messages;
  rm::require_positive("shaper.period", period_s);
  shaper_limits::require_damping(opt.damping);
  if (shaper_uses_vtol(type)) shaper_limits::require_vtol(opt.vtol);
  const ShaperInfo* info = find_shaper_info(type);
  if (!info) throw InputError("shaper.type", "shaper.type has an unknown value");
  return info->design(period_s, opt);
}

}  // namespace dualcrane
