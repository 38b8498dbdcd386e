// SPDX-License-Identifier: GPL-3.0-or-later
#include <algorithm>
#include <cmath>

#include "dualcrane/shaper.hpp"
#include "range_messages.hpp"
#include "shaper_limits.hpp"

namespace dualcrane {
namespace {

// Relative slack so a hump designed to touch Vtol (EI families) counts as inside the band despite
// rounding in the last bits.
bool within(double v, double vtol) {
  return v <= vtol * (1 + 1e-11) + 1e-15;
}

// The band is only searched this far above the design frequency: with damping, V tends to the
// last impulse's amplitude as omega grows, which can stay below Vtol for ever.
constexpr double kMaxRatio = 10.0;

}  // namespace

double residual_vibration(const Shaper& s, double omega, double zeta) {
  shaper_limits::require_damping(zeta);
  if (s.impulses.empty()) return 0;
  const double tn = s.impulses.back().time;
  const double wd = omega * std::sqrt(1 - zeta * zeta);
  // Decay measured back from the last impulse (rather than exp(+zeta omega t_i)) so large
  // zeta omega t never overflows.
  double c = 0, sn = 0;
  for (const auto& imp : s.impulses) {
    const double w = imp.amplitude * std::exp(-zeta * omega * (tn - imp.time));
    c += w * std::cos(wd * imp.time);
    sn += w * std::sin(wd * imp.time);
  }
  return std::hypot(c, sn);
}

std::vector<SensitivityPoint> sensitivity_curve(const Shaper& s, double omega_design, double zeta,
                                                double ratio_from, double ratio_to, int points) {
  namespace rm = range_messages;
  rm::require_positive("omega_design", omega_design);
  rm::require_in("ratio_from", ratio_from, 0, true, 1e6, true);
  rm::require_in("ratio_to", ratio_to, ratio_from, true, 1e6, true);
  if (points < 1) rm::fail("points", points, ">= 1");
  std::vector<SensitivityPoint> out;
  out.reserve(static_cast<std::size_t>(points));
  for (int i = 0; i < points; ++i) {
    const double r =
        points == 1 ? ratio_from : ratio_from + (ratio_to - ratio_from) * i / (points - 1);
    out.push_back({r, residual_vibration(s, r * omega_design, zeta)});
  }
  return out;
}

double insensitivity(const Shaper& s, double omega_design, double zeta, double vtol) {
  namespace rm = range_messages;
  rm::require_positive("omega_design", omega_design);
  shaper_limits::require_vtol(vtol);
  const auto v = [&](double r) { return residual_vibration(s, r * omega_design, zeta); };
  if (!within(v(1.0), vtol)) return 0;

  // V varies on the scale of one radian of phase over the shaper's length, so march in steps of
  // a fiftieth of that and bisect the first step that leaves the band.
  const double span = std::max(s.duration() * omega_design, 1.0);
  const double h = std::min(1e-3, 0.02 / span);
  const auto edge = [&](double dir, double limit) {
    double inside = 1.0;
    for (;;) {
      double next = inside + dir * h;
      if ((dir < 0 && next <= limit) || (dir > 0 && next >= limit)) next = limit;
      if (!within(v(next), vtol)) {
        double outside = next;
        for (int i = 0; i < 100 && std::abs(outside - inside) > 1e-14; ++i) {
          const double mid = (inside + outside) / 2;
          (within(v(mid), vtol) ? inside : outside) = mid;
        }
        return (inside + outside) / 2;
      }
      if (next == limit) return limit;
      inside = next;
    }
  };
  return edge(1, kMaxRatio) - edge(-1, 0.0);
}

Shaper convolve(const Shaper& a, const Shaper& b) {
  std::vector<Impulse> all;
  for (const auto& x : a.impulses)
    for (const auto& y : b.impulses) all.push_back({x.time + y.time, x.amplitude * y.amplitude});
  std::sort(all.begin(), all.end(),
            [](const Impulse& p, const Impulse& q) { return p.time < q.time; });
  // Times that agree to rounding are one impulse (ZV * ZV puts two impulses at T/2).
  const double scale = all.empty() ? 1.0 : std::max(1.0, all.back().time);
  Shaper out;
  out.type = a.type == ShaperType::Unshaped ? b.type : a.type;
  out.impulses.clear();
  for (const auto& imp : all) {
    if (!out.impulses.empty() && imp.time - out.impulses.back().time <= 1e-12 * scale)
      out.impulses.back().amplitude += imp.amplitude;
    else
      out.impulses.push_back(imp);
  }
  return out;
}

}  // namespace dualcrane
