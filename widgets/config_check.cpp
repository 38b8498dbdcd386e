// SPDX-License-Identifier: GPL-3.0-or-later
#include "config_check.hpp"

#include <cmath>
#include <sstream>

#include "dualcrane/periods.hpp"
#include "dualcrane/shaper.hpp"

namespace dualcrane {

namespace {

// A preview holds every sample of two runs in memory and on screen; beyond this the step is a
// typo rather than a wish.
constexpr double kMaxSamples = 200000;

double value_at(const Config& c, const std::string& field) {
  try {
    return get_numeric(c, field);
  } catch (const std::exception&) {
    return std::nan("");
  }
}

bool has_prefix(const std::vector<ValidationIssue>& v, const std::string& prefix) {
  for (const auto& i : v) {
    if (i.field.rfind(prefix, 0) == 0) return true;
  }
  return false;
}

std::string fmt(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

}  // namespace

std::vector<ValidationIssue> check_config(const Config& c) {
  std::vector<ValidationIssue> out = validate(c.crane, "crane.");
  if (c.design) {
    for (auto& i : validate(*c.design, "design.")) out.push_back(std::move(i));
  }
  auto add = [&](const InputError& e) {
    out.push_back({e.field(), value_at(c, e.field()), e.what()});
  };

  try {
    (void)make_trajectory(c.move);
  } catch (const InputError& e) {
    add(e);
  }
  // A unit period isolates the options from the crane: a bad zeta is reported even while the
  // geometry is being fixed.
  try {
    if (c.shaper.type == ShaperType::Custom)
      (void)custom_shaper(c.shaper.times, c.shaper.amplitudes);
    else
      (void)design_shaper(c.shaper.type, 1.0, ShaperOptions{c.shaper.damping, c.shaper.vtol});
  } catch (const InputError& e) {
    add(e);
  }
  if (!has_prefix(out, c.design ? "design." : "crane.")) {
    try {
      (void)period(c.design_or_plant(), c.shaper.period_model);
    } catch (const InputError& e) {
      add(e);
    }
  }

  const auto& sim = c.simulation;
  if (!std::isfinite(sim.duration) || sim.duration <= 0) {
    out.push_back({"simulation.duration", sim.duration,
                   "simulation.duration = " + fmt(sim.duration) +
                       " s is out of range: it must be a finite number > 0 s"});
  } else if (!std::isfinite(sim.output_step) || sim.output_step <= 0 ||
             sim.output_step > sim.duration) {
    out.push_back({"simulation.output_step", sim.output_step,
                   "simulation.output_step = " + fmt(sim.output_step) +
                       " s is out of range: it must be > 0 s and at most the duration (" +
                       fmt(sim.duration) + " s)"});
  } else if (sim.duration / sim.output_step > kMaxSamples) {
    out.push_back({"simulation.output_step", sim.output_step,
                   "simulation.output_step = " + fmt(sim.output_step) + " s gives " +
                       fmt(std::ceil(sim.duration / sim.output_step)) +
                       " samples: the preview allows at most " + fmt(kMaxSamples) +
                       "; use a step of at least " + fmt(sim.duration / kMaxSamples) + " s"});
  }
  return out;
}

}  // namespace dualcrane
