// SPDX-License-Identifier: GPL-3.0-or-later
// Config pieces that need no JSON: move construction, overrides, numeric dotted paths.
#include "dualcrane/config.hpp"

#include "dualcrane/messages.hpp"
#include "enum_names.hpp"
#include "range_messages.hpp"

namespace dualcrane {
namespace {

// Templates so one lookup serves both const reads and writes.
template <class M>
auto move_field(M& m, const std::string& key) -> decltype(&m.alpha) {
  if (key == "alpha") return &m.alpha;
  if (key == "beta") return &m.beta;
  if (key == "distance") return &m.distance;
  if (key == "max_velocity") return &m.max_velocity;
  if (key == "max_acceleration") return &m.max_acceleration;
  if (key == "max_jerk") return &m.max_jerk;
  // The hoist's numbers (hoist_param_table()'s keys), when the move hoists.
  if (m.hoist && key.rfind("hoist.", 0) == 0) {
    auto& h = *m.hoist;
    const std::string k = key.substr(6);
    if (k == "rope_lengths_to.0") return &h.rope_lengths_to[0];
    if (k == "rope_lengths_to.1") return &h.rope_lengths_to[1];
    if (k == "speed") return &h.speed;
    if (k == "acceleration") return &h.acceleration;
    if (k == "jerk") return &h.jerk;
    if (k == "start") return &h.start;
  }
  return nullptr;
}

template <class S>
auto shaper_field(S& s, const std::string& key) -> decltype(&s.damping) {
  if (key == "damping") return &s.damping;
  if (key == "vtol") return &s.vtol;
  return nullptr;
}

template <class S>
auto simulation_field(S& s, const std::string& key) -> decltype(&s.duration) {
  if (key == "duration") return &s.duration;
  if (key == "output_step") return &s.output_step;
  if (key == "tolerance") return &s.tolerance;
  return nullptr;
}

[[noreturn]] void unknown_path(const std::string& dotted) {
  throw InputError(
      dotted,
      "unknown numeric parameter \"" + clipped(dotted) +
          "\" (allowed: crane.<key>, design.<key> with <key> one of the crane "
          "parameters, move.alpha, move.beta, move.distance, move.max_velocity, "
          "move.max_acceleration, move.max_jerk, move.hoist.<key> with a hoist (rope_lengths_to.0, "
          "rope_lengths_to.1, speed, acceleration, jerk, start), shaper.damping, shaper.vtol, "
          "simulation.duration, simulation.output_step, simulation.tolerance)");
}

struct Path {
  std::string head, key;
};

Path split(const std::string& dotted) {
  const auto dot = dotted.find('.');
  if (dot == std::string::npos) unknown_path(dotted);
  Path p{dotted.substr(0, dot), dotted.substr(dot + 1)};
  if ((p.head == "crane" || p.head == "design") && find_param_info(p.key) == nullptr)
    unknown_path(dotted);
  return p;
}

// Non-crane paths; nullptr for crane.* / design.*, which go through get_param/set_param.
template <class C>
auto scalar_field(C& c, const Path& p, const std::string& dotted) -> decltype(&c.move.alpha) {
  if (p.head == "crane" || p.head == "design") return nullptr;
  decltype(&c.move.alpha) f = nullptr;
  if (p.head == "move") f = move_field(c.move, p.key);
  if (p.head == "shaper") f = shaper_field(c.shaper, p.key);
  if (p.head == "simulation") f = simulation_field(c.simulation, p.key);
  if (f == nullptr) unknown_path(dotted);
  return f;
}

}  // namespace

const char* to_string(MoveProfile p) {
  return name_of(kMoveProfileNames, p, "unknown");
}

TrajectoryPtr make_trajectory(const MoveSpec& m) {
  switch (m.profile) {
    case MoveProfile::Exponential:
      return make_exponential(m.alpha, m.beta);
    case MoveProfile::Trapezoid:
      return make_trapezoid(m.distance, m.max_velocity, m.max_acceleration);
    case MoveProfile::SCurve:
      return make_scurve(m.distance, m.max_velocity, m.max_acceleration, m.max_jerk);
  }
  throw InputError("move.profile", "move.profile has an unknown value");
}

std::pair<std::string, std::string> parse_override(const std::string& key_eq_value) {
  const auto eq = key_eq_value.find('=');
  const std::string key = key_eq_value.substr(0, eq);
  bool well_formed = eq != std::string::npos && !key.empty() && key.front() != '.' &&
                     key.back() != '.' && key.find("..") == std::string::npos &&
                     key.find_first_of(" \t") == std::string::npos;
  if (!well_formed)
    throw InputError("--set", "--set \"" + clipped(key_eq_value) +
                                  "\" is not KEY=VALUE with a dotted KEY (e.g. "
                                  "crane.trolley_spacing=4.5 or shaper.type=ei)");
  return {key, key_eq_value.substr(eq + 1)};
}

void set_numeric(Config& c, const std::string& dotted, double value) {
  const Path p = split(dotted);
  if (double* f = scalar_field(c, p, dotted)) {
    *f = value;
  } else if (p.head == "crane") {
    set_param(c.crane, p.key, value);
  } else {
    // Editing one design value leaves the others equal to the plant's.
    if (!c.design) c.design = c.crane;
    set_param(*c.design, p.key, value);
  }
}

double get_numeric(const Config& c, const std::string& dotted) {
  const Path p = split(dotted);
  if (const double* f = scalar_field(c, p, dotted)) return *f;
  return get_param(p.head == "crane" ? c.crane : c.design_or_plant(), p.key);
}

void set_impulses(ShaperSpec& spec, const Shaper& shaper) {
  spec.times.clear();
  spec.amplitudes.clear();
  for (const Impulse& imp : shaper.impulses) {
    spec.times.push_back(imp.time);
    spec.amplitudes.push_back(imp.amplitude);
  }
}

}  // namespace dualcrane
