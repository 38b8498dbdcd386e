// SPDX-License-Identifier: GPL-3.0-or-later
// Every rule a config must satisfy, in one place: validate(Config) and validate(SimOptions),
// used by parse_config, run_case, sweeps, simulate() and the studio's editors and save.
#include "config_checks.hpp"

#include <cmath>

#include "dualcrane/messages.hpp"
#include "range_messages.hpp"
#include "shaper_limits.hpp"

namespace dualcrane {

namespace rm = range_messages;

namespace {

// Runs one throwing check and keeps its error as an issue, so every field is reported at once.
template <class F>
void collect(std::vector<ValidationIssue>& out, F&& check) {
  try {
    check();
  } catch (const InputError& e) {
    out.push_back(issue_of(e));
  }
}

void append(std::vector<ValidationIssue>& out, std::vector<ValidationIssue> more) {
  for (auto& i : more) out.push_back(std::move(i));
}

[[noreturn]] void raise(const ValidationIssue& i) {
  throw InputError(i.field, i.message, i.value, i.unit, i.allowed);
}

}  // namespace

std::vector<ValidationIssue> validate(const SimOptions& s) {
  std::vector<ValidationIssue> out;
  collect(out, [&] {
    rm::require_in("simulation.duration", s.duration, 0, false, kMaxSimDuration, true, "s");
  });
  if (out.empty()) {
    collect(out, [&] {
      rm::require_in("simulation.output_step", s.output_step, 0, false, s.duration, true, "s");
      // Sample storage is what runs out first (see kMaxSimSamples).
      if (s.duration / s.output_step > kMaxSimSamples)
        rm::fail("simulation.output_step", s.output_step,
                 ">= duration / " + rm::number_text(kMaxSimSamples) + " = " +
                     rm::number_text(s.duration / kMaxSimSamples, "s") + " (at most " +
                     rm::number_text(kMaxSimSamples) + " samples)",
                 "s");
    });
  }
  collect(out, [&] {
    rm::require_in("simulation.tolerance", s.tolerance, 1e-14, true, 1e-3, true, "rad");
  });
  collect(out, [&] {
    if (!std::isfinite(s.fixed_step) || s.fixed_step < 0)
      rm::fail("simulation.fixed_step", s.fixed_step, ">= 0 s (0 = adaptive)", "s");
  });
  return out;
}

void require_valid(const SimOptions& s) {
  const auto issues = validate(s);
  if (!issues.empty()) raise(issues.front());
}

namespace {

// The hoist's own ranges, then that the crane can hang at rest from the ropes it ends with (a
// target the loop cannot close with is named as the target).
std::vector<ValidationIssue> validate_hoist(const CraneParams& crane, const HoistSpec& h) {
  std::vector<ValidationIssue> out = validate(h, "move.");
  if (!out.empty()) return out;
  if (!validate(crane, "crane.").empty()) return out;  // reported as the crane's
  CraneParams end = crane;
  set_rope_lengths(end, h.rope_lengths_to[0], h.rope_lengths_to[1]);
  const std::vector<ValidationIssue> at_end = validate(end, "crane.");
  if (!at_end.empty()) {
    out.push_back({"move.hoist.rope_lengths_to", std::nan(""),
                   "move.hoist.rope_lengths_to = [" + figure_text(h.rope_lengths_to[0]) + ", " +
                       figure_text(h.rope_lengths_to[1]) +
                       "] m: the payload cannot hang at rest from these ropes (" +
                       at_end.front().message + ")"});
  }
  return out;
}

}  // namespace

std::vector<ValidationIssue> validate(const Config& c) {
  std::vector<ValidationIssue> out = validate(c.crane, "crane.");
  if (c.design) append(out, validate(*c.design, "design."));
  collect(out, [&] { (void)make_trajectory(c.move); });
  if (c.move.hoist) append(out, validate_hoist(c.crane, *c.move.hoist));
  collect(out, [&] { config_checks::validate_shaper(c.shaper); });
  append(out, validate(c.simulation));
  return out;
}

void require_valid(const Config& c) {
  const auto issues = validate(c);
  if (!issues.empty()) raise(issues.front());
}

Checked<SimOptions> check(const SimOptions& s) {
  require_valid(s);
  return detail::CheckedDoor::admit(s);
}

Checked<Config> check(const Config& c) {
  require_valid(c);
  return detail::CheckedDoor::admit(c);
}

// A checked config's parts passed validate(Config) with it.
Checked<CraneParams> plant_of(const Checked<Config>& c) {
  return detail::CheckedDoor::admit(c->crane);
}
Checked<CraneParams> design_of(const Checked<Config>& c) {
  return detail::CheckedDoor::admit(c->design_or_plant());
}
Checked<SimOptions> simulation_of(const Checked<Config>& c) {
  return detail::CheckedDoor::admit(c->simulation);
}

namespace config_checks {

void validate_shaper(const ShaperSpec& s) {
  shaper_limits::require_damping(s.damping);
  shaper_limits::require_vtol(s.vtol);
  // Impulses kept beside another type are checked too: they come back with the type.
  if (s.type == ShaperType::Custom || !s.times.empty() || !s.amplitudes.empty())
    (void)custom_shaper(s.times, s.amplitudes);
}

void require_covers_move(const SimOptions& s, const Trajectory& shaped) {
  const double end = shaped.duration();
  if (s.duration >= end) return;
  rm::fail("simulation.duration", s.duration,
           ">= " + rm::number_text(end) +
               " s, the end of the shaped move, so that the residual swing after it can be "
               "measured",
           "s");
}

}  // namespace config_checks
}  // namespace dualcrane
