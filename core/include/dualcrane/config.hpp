// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "dualcrane/files.hpp"
#include "dualcrane/hoist.hpp"
#include "dualcrane/params.hpp"
#include "dualcrane/periods.hpp"
#include "dualcrane/rope_shaping.hpp"
#include "dualcrane/shaper.hpp"
#include "dualcrane/simulation.hpp"
#include "dualcrane/trajectory.hpp"

namespace dualcrane {

enum class MoveProfile { Exponential, Trapezoid, SCurve };
const char* to_string(MoveProfile p);  // "exponential", "trapezoid", "scurve"

struct MoveSpec {
  MoveProfile profile = MoveProfile::Exponential;
  double alpha = 10.0, beta = 0.08;                                   // exponential
  double distance = 8.0, max_velocity = 0.8, max_acceleration = 0.4;  // trapezoid, scurve
  double max_jerk = 1.0;                                              // scurve
  // The ropes changing during the move (JSON move.hoist); none: fixed ropes.
  std::optional<HoistSpec> hoist;
};
TrajectoryPtr make_trajectory(const MoveSpec& m);  // throws InputError("move.*")

struct ShaperSpec {
  ShaperType type = ShaperType::ZVD;
  PeriodModel period_model = PeriodModel::Linearized;
  double damping = 0.0;
  double vtol = 0.05;
  // The impulses of ShaperType::Custom (config keys shaper.times [s], shaper.amplitudes); kept
  // and checked whenever present, so switching the type and back loses nothing.
  std::vector<double> times;
  std::vector<double> amplitudes;
  // How a move with hoisting is shaped (JSON shaper.rope_schedule; ignored without move.hoist).
  RopeScheduleMode rope_schedule = RopeScheduleMode::Phase;
};
// The impulses of `shaper` as the spec's custom sequence (times and amplitudes replaced; the
// type is the caller's).
void set_impulses(ShaperSpec& spec, const Shaper& shaper);

struct Config {
  CraneParams crane;                  // the plant
  std::optional<CraneParams> design;  // nominal values the shaper is designed for; nullopt = plant
  MoveSpec move;
  ShaperSpec shaper;
  SimOptions simulation;

  const CraneParams& design_or_plant() const { return design ? *design : crane; }
};

// Every problem with a config, all of them at once (crane, design, move, shaper, simulation;
// each with field, value, unit and allowed range where it is one range): the one check of a
// Config, made by parse_config (which reports the first), run_case, and the studio's editors
// and save, so what one accepts the others accept. Empty = valid. The run-time rule that the
// run outlasts the shaped move needs the shaper designed, so only run_case and sweeps check it.
std::vector<ValidationIssue> validate(const Config& c);
void require_valid(const Config& c);  // throws InputError for the first issue
// The checked value (checked.hpp), and its parts, checked with it.
Checked<Config> check(const Config& c);
Checked<CraneParams> plant_of(const Checked<Config>& c);
Checked<CraneParams> design_of(const Checked<Config>& c);  // the design, or the plant
Checked<SimOptions> simulation_of(const Checked<Config>& c);

// "KEY=VALUE" overrides with dotted paths (e.g. "crane.trolley_spacing=4.5",
// "design.trolley_spacing=6", "shaper.type=ei"). Values are parsed as JSON, else as a string.
using Overrides = std::vector<std::pair<std::string, std::string>>;
std::pair<std::string, std::string> parse_override(
    const std::string& key_eq_value);  // throws InputError

// What a config text may be: at most this many bytes, and arrays and objects nested at most
// this deep (the format itself needs 3).
inline constexpr std::size_t kMaxConfigBytes = std::size_t{4} << 20;  // 4 MiB
inline constexpr std::size_t kMaxConfigDepth = 64;

// Parses JSON text. Errors (InputError) name the source, line and column for malformed JSON
// (including text past the closing brace, a NUL byte, nesting deeper than kMaxConfigDepth),
// the unknown key(s) (the first 10, then how many more), or the field, value and allowed range
// (a number beyond double range, 1e309, included). Overrides apply before validation; a
// "design.*" override creates "design" from the plant values when the file has none.
// User text echoed in messages is clipped (dualcrane/messages.hpp).
Config parse_config(const std::string& json_text, const std::string& source_name = "config",
                    const Overrides& overrides = {});
// Reads a regular file of at most kMaxConfigBytes (read_regular_file: a FIFO, device or
// directory is refused without blocking) and parses it. InputError("config") when unreadable.
Config load_config(const std::string& path, const Overrides& overrides = {});
std::string to_json_text(const Config& c);  // pretty, round-trips through parse_config
// Writes atomically (write_file_atomically), never over one of o.inputs. Throws
// InputError(o.field).
void save_config(const std::string& path, const Config& c, const OutputFile& o = {});

// Applies a numeric dotted path ("crane.rope_length", "design.trolley_spacing", "move.alpha",
// "shaper.damping", ...). Throws InputError on unknown path.
void set_numeric(Config& c, const std::string& dotted, double value);
double get_numeric(const Config& c, const std::string& dotted);

}  // namespace dualcrane
