// SPDX-License-Identifier: GPL-3.0-or-later
#include "plant_flags.hpp"

#include <cmath>
#include <cstdio>

#include "dualcrane/config.hpp"
#include "dualcrane/messages.hpp"
#include "dualcrane/periods.hpp"

namespace dualcrane::drivesim {
namespace {

constexpr const char* kCranePrefix = "crane.";

double set_number(const std::string& key, const std::string& text) {
  const double v = number_or_nan(text);
  if (!std::isfinite(v)) {
    throw InputError("--set", not_allowed_text("--set " + key, clipped(text), "is not a number",
                                               "a finite number"));
  }
  return v;
}

std::string known_keys() {
  std::vector<std::string> keys;
  for (const auto& info : crane_param_table()) keys.push_back(kCranePrefix + info.key);
  return bounded_list(keys, ", ", keys.size());
}

void apply_set(CraneParams& crane, const std::string& kv) {
  const auto [key, text] = parse_override(kv);
  if (key.rfind(kCranePrefix, 0) != 0) {
    throw InputError("--set", "--set " + clipped(key) +
                                  ": only the plant's crane can be set (allowed: " + known_keys() +
                                  ")");
  }
  const std::string name = key.substr(std::char_traits<char>::length(kCranePrefix));
  const ParamInfo* info = find_param_info(name);
  if (!info) {
    throw InputError("--set", "--set " + clipped(key) +
                                  ": unknown crane parameter (allowed: " + known_keys() + ")");
  }
  const double v = set_number(key, text);
  if (auto issue = range_issue(*info, v, kCranePrefix)) {
    throw InputError("--set", "--set " + issue->message);
  }
  set_param(crane, name, v);
}

}  // namespace

void add_plant_flags(CLI::App& app, PlantFlags& f) {
  app.add_option("--plant", f.config,
                 "The simulated crane: a dualcrane config whose \"crane\" block is the truth the "
                 "swing sensors measure (default: the paper's crane, rope 10 m)");
  app.add_option("--set", f.sets,
                 "Change the plant: crane.KEY=VALUE (repeatable, after --plant), e.g. "
                 "crane.rope_length=10.7");
  app.add_option("--swing-damping", f.swing_damping,
                 "Viscous damping ratio of the plant's swing (0 <= ZETA <= " +
                     number_text(kMaxSwingDamping) + ")")
      ->capture_default_str();
  app.add_option("--sensor-noise-deg", f.noise_deg,
                 "Gaussian noise (sigma) of every swing sensor read [deg]")
      ->capture_default_str();
  app.add_option("--sensor-bias-deg", f.bias_deg, "Offset added to every swing sensor read [deg]")
      ->capture_default_str();
  app.add_option("--seed", f.seed, "Seed of the sensor noise (the same seed, the same noise)")
      ->capture_default_str();
  app.add_option("--hoist-to", f.hoist_to,
                 "Hoists someone else runs: both ropes go to L1 L2 [m] (their encoders at register "
                 "22 read them), e.g. --hoist-to 8 9")
      ->expected(2);
  app.add_option("--hoist-speed", f.hoist_speed,
                 "Their speed and acceleration [m/s, m/s^2] (with --hoist-to)")
      ->capture_default_str();
  app.add_option("--hoist-start", f.hoist_start,
                 "Seconds after the simulator starts that they begin (with --hoist-to)")
      ->capture_default_str();
}

namespace {

// --hoist-to and its companions as the plant's HoistSpec; the spec's own check, in the flags'
// names.
std::optional<HoistSpec> hoist_from_flags(const PlantFlags& f) {
  if (f.hoist_to.empty()) return std::nullopt;
  HoistSpec h;
  h.rope_lengths_to = {f.hoist_to[0], f.hoist_to[1]};
  h.speed = f.hoist_speed;
  h.acceleration = f.hoist_speed;
  h.start = f.hoist_start;
  const auto issues = validate(h, "");
  if (issues.empty()) return h;
  const std::string& field = issues.front().field;
  const char* flag = field.find("rope_lengths_to") != std::string::npos ? "--hoist-to"
                     : field.find("start") != std::string::npos         ? "--hoist-start"
                                                                        : "--hoist-speed";
  throw InputError(flag, std::string(flag) + ": " + issues.front().message);
}

}  // namespace

ChosenPlant make_sim_plant(const PlantFlags& f, double x1, double x2) {
  ChosenPlant c;
  drivers::SimPlant& p = c.plant;
  if (!f.config.empty()) p.crane = load_config(f.config).crane;
  for (const auto& s : f.sets) apply_set(p.crane, s);
  // The flags' own names in the messages, in the core's sentence shape.
  const auto in = [](const char* flag, double v, double lo, double hi, const char* unit) {
    if (v >= lo && v <= hi) return;
    throw InputError(flag, out_of_range_text(flag, v, unit, bounds_text(lo, true, hi, true, unit)));
  };
  in("--swing-damping", f.swing_damping, 0, kMaxSwingDamping, "");
  in("--sensor-noise-deg", f.noise_deg, 0, drivers::kMaxSensorNoiseDeg, "deg");
  in("--sensor-bias-deg", f.bias_deg, -drivers::kMaxSensorBiasDeg, drivers::kMaxSensorBiasDeg,
     "deg");
  p.options.swing_damping = f.swing_damping;
  p.sensor_noise_deg = f.noise_deg;
  p.sensor_bias_deg = f.bias_deg;
  p.seed = f.seed;
  p.hoist = hoist_from_flags(f);
  c.configured_spacing_m = p.crane.trolley_spacing;
  // The plant hangs from where the trolleys are; a crane that cannot hang there is refused
  // now, not found out at the first sensor read.
  p.crane.trolley_spacing = x2 - x1;
  try {
    drivers::require_valid(p);
  } catch (const InputError& e) {
    throw InputError(e.field(), std::string(e.what()) + " (the trolleys start at --x1 " +
                                    number_text(x1, "m") + " and --x2 " + number_text(x2, "m") +
                                    ")");
  }
  return c;
}

std::string describe_plant(const PlantFlags& f, const ChosenPlant& c) {
  const drivers::SimPlant& p = c.plant;
  const Periods per = compute_periods(p.crane);
  // Each crane's rope where they differ.
  const auto l = rope_lengths(p.crane);
  const std::string ropes = equal_ropes(p.crane)
                                ? number_text(l[0], "m")
                                : number_text(l[0], "m") + " and " + number_text(l[1], "m");
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "plant (%s): rope %s, spacing %s, attachment span %s, linearised period %.4f s, "
                "swing damping %s; swing sensors on registers 12-15 (noise %s deg, bias %s deg, "
                "seed %llu), hook loads on 16-17, rope lengths on 22-23",
                f.config.empty() ? "the paper's crane" : f.config.c_str(), ropes.c_str(),
                number_text(p.crane.trolley_spacing, "m").c_str(),
                number_text(2 * p.crane.attachment_half_span, "m").c_str(), per.linearized_s,
                number_text(p.options.swing_damping).c_str(),
                number_text(p.sensor_noise_deg).c_str(), number_text(p.sensor_bias_deg).c_str(),
                static_cast<unsigned long long>(p.seed));
  std::string out = buf;
  if (p.hoist) {
    out += "\ndualcrane-drivesim: hoists (someone else's): ropes " + ropes + " -> " +
           number_text(p.hoist->rope_lengths_to[0], "m") + " and " +
           number_text(p.hoist->rope_lengths_to[1], "m") + " at " +
           number_text(p.hoist->speed, "m/s") + ", from " + number_text(p.hoist->start, "s") +
           " after the simulator starts";
  }
  if (std::fabs(c.configured_spacing_m - p.crane.trolley_spacing) > 1e-9) {
    out += "\ndualcrane-drivesim: note: the plant's trolley_spacing " +
           number_text(c.configured_spacing_m, "m") +
           " is replaced by x2 - x1 = " + number_text(p.crane.trolley_spacing, "m") +
           ", where the trolleys really are";
  }
  return out;
}

}  // namespace dualcrane::drivesim
