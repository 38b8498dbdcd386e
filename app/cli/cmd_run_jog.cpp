// SPDX-License-Identifier: GPL-3.0-or-later
// dualcrane jog: a scripted operator jogging both trolleys and, with hoist drives, the hoists
// (tests, training, commissioning).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <future>
#include <memory>
#include <mutex>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "cmd_run_session.hpp"
#include "common.hpp"
#include "dualcrane/drivers/controller.hpp"
#include "dualcrane/files.hpp"
#include "dualcrane/messages.hpp"
#include "dualcrane/scenario.hpp"
#include "run_result_report.hpp"

namespace dualcrane::cli {
namespace {

namespace drv = dualcrane::drivers;

struct JogArgs {
  ConfigOptions config;
  std::string drives;
  std::string script;
  std::string log;
  bool unshaped = false;
};

using HoistCommand = std::array<double, 2>;

struct ScriptRow {
  double t_s = 0;
  double command = 0;
  HoistCommand hoists{};  // crane 1's, crane 2's; 0 when the row has no hoist columns
  bool hoist_columns = false;
  bool releases() const { return command == 0 && hoists == HoistCommand{}; }
};

struct Script {
  std::string path;
  std::vector<ScriptRow> rows;
  int first_hoist_line = 0;     // the first row with hoist columns; 0: none has them
  HoistCommand first_hoists{};  // that row's hoist commands
};

constexpr const char* kHoistFields[2] = {"hoist1", "hoist2"};

constexpr std::size_t kMaxScriptBytes = 1 << 20;
constexpr double kMaxScriptSeconds = 3600;
// Heartbeat of the held command: well inside any allowed jog_heartbeat_ms (>= 2 cycles, 10 ms).
constexpr double kRepeat_s = 0.05;

// A script line echoed in an error: enough to find it, never a megabyte on stderr.
constexpr std::size_t kEchoChars = 60;

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  const auto e = s.find_last_not_of(" \t\r");
  return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
}

// `text` in quotes, cut to kEchoChars characters (not inside a UTF-8 sequence) with "…".
std::string echo(const std::string& text) {
  if (text.size() <= kEchoChars) return "\"" + text + "\"";
  std::size_t n = kEchoChars;
  while (n > 0 && (static_cast<unsigned char>(text[n]) & 0xC0) == 0x80) --n;
  return "\"" + text.substr(0, n) + "…\" (" + std::to_string(text.size()) + " characters)";
}

[[noreturn]] void bad_row(const std::string& path, int line, const std::string& field,
                          const std::string& value, const std::string& allowed) {
  throw InputError("--script", path + ":" + std::to_string(line) + ": " + field + " = " + value +
                                   " is out of range (allowed: " + allowed + ")");
}

double number_field(const std::string& path, int line, const std::string& field,
                    const std::string& text) {
  const std::string t = trim(text);
  const double v = number_or_nan(t);
  if (!std::isfinite(v)) {
    bad_row(path, line, field, echo(t), "a finite number");
  }
  return v;
}

double command_field(const std::string& path, int line, const std::string& field,
                     const std::string& text) {
  const double v = number_field(path, line, field, text);
  if (v < -1 || v > 1) bad_row(path, line, field, number_text(v), "-1 <= " + field + " <= 1");
  return v;
}

std::vector<std::string> split_fields(const std::string& l) {
  std::vector<std::string> f;
  std::size_t from = 0;
  for (auto comma = l.find(','); comma != std::string::npos; comma = l.find(',', from)) {
    f.push_back(l.substr(from, comma - from));
    from = comma + 1;
  }
  f.push_back(l.substr(from));
  return f;
}

// One data line: `t_s,command`, or `t_s,command,hoist1,hoist2` (each hoist's command in
// [-1, 1] of its jog speed, + raising the hook). Times are checked against the rows before.
ScriptRow parse_row(const std::string& path, int line, const std::string& l) {
  // Counted before splitting: a megabyte of commas is refused, not split.
  const auto commas = std::count(l.begin(), l.end(), ',');
  if (commas != 1 && commas != 3) {
    throw InputError("--script", path + ":" + std::to_string(line) +
                                     ": expected two fields t_s,command or four "
                                     "t_s,command,hoist1,hoist2, got " +
                                     echo(l));
  }
  const std::vector<std::string> f = split_fields(l);
  ScriptRow r;
  r.t_s = number_field(path, line, "t_s", f[0]);
  r.command = command_field(path, line, "command", f[1]);
  for (std::size_t k = 0; k + 2 < f.size(); ++k) {
    r.hoists[k] = command_field(path, line, kHoistFields[k], f[k + 2]);
  }
  r.hoist_columns = f.size() == 4;
  return r;
}

bool is_header(const std::string& l) {
  return l == "t_s,command" || l == "t_s,command,hoist1,hoist2";
}

// The last row is where the script ends: a command there would be held for no time (or, were
// it held, until somebody stops the run). The operator writes the release.
void refuse_held_at_end(const std::string& path, int line, const ScriptRow& last) {
  const std::array<std::pair<const char*, double>, 3> fields{{{"command", last.command},
                                                              {kHoistFields[0], last.hoists[0]},
                                                              {kHoistFields[1], last.hoists[1]}}};
  for (const auto& [field, value] : fields) {
    if (value == 0) continue;
    throw InputError("--script", path + ":" + std::to_string(line) + ": " + field + " = " +
                                     number_text(value) +
                                     " on the last row, which ends the script (allowed: 0, the "
                                     "release; add a row `t_s,0` (`t_s,0,0,0` with hoists) for "
                                     "when the jog ends)");
  }
}

// Hoist columns move hoist drives: against a drives file without any they are refused before
// anything connects (the controller would refuse every hoist command, the trolleys' run on).
void check_hoists_driven(const Script& script, const drv::DrivesConfig& drives,
                         const std::string& drives_path) {
  if (script.first_hoist_line == 0 || drives.hoists) return;
  throw InputError("--script", script.path + ":" + std::to_string(script.first_hoist_line) + ": " +
                                   kHoistFields[0] + "," + kHoistFields[1] + " = " +
                                   number_text(script.first_hoists[0]) + "," +
                                   number_text(script.first_hoists[1]) +
                                   ": hoist commands, but the drives file " + drives_path +
                                   " has no hoist drives (allowed: `t_s,command` rows, or a "
                                   "drives file with \"role\": \"hoist\" drives)");
}

// `t_s,command[,hoist1,hoist2]` rows, times from the arm ascending from 0, commands in [-1, 1];
// blank lines and `#` comments skipped, an optional header naming the columns first.
Script read_script(const std::string& path) {
  const std::string text = read_regular_file(path, kMaxScriptBytes, "--script", "jog script");
  std::istringstream in(text);
  Script script{path, {}, 0, {}};
  std::vector<ScriptRow>& rows = script.rows;
  std::string raw;
  int line = 0, last_line = 0;
  bool any_jog = false;
  while (std::getline(in, raw)) {
    ++line;
    const std::string l = trim(raw);
    if (l.empty() || l.front() == '#') continue;
    if (rows.empty() && is_header(l)) continue;
    const ScriptRow r = parse_row(path, line, l);
    if (script.first_hoist_line == 0 && r.hoist_columns) {
      script.first_hoist_line = line;
      script.first_hoists = r.hoists;
    }
    const double after = rows.empty() ? 0.0 : rows.back().t_s;
    if (r.t_s < after || r.t_s > kMaxScriptSeconds) {
      bad_row(path, line, "t_s", number_text(r.t_s),
              (rows.empty() ? std::string(">= 0") : ">= the previous row's " + number_text(after)) +
                  " and <= " + number_text(kMaxScriptSeconds) + " s");
    }
    any_jog = any_jog || !r.releases();
    rows.push_back(r);
    last_line = line;
  }
  if (!any_jog) {
    throw InputError("--script", path + ": no row commands a jog (every command is 0 or none)");
  }
  refuse_held_at_end(path, last_line, rows.back());
  return script;
}

// The run keeps recording at rest for the longest stretch of 0 the script holds (the last
// row's time ends the trailing one), so a pause between presses continues the run and the
// trailing rest is measured.
double hold_from(const std::vector<ScriptRow>& rows) {
  double hold = 0;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (!rows[i].releases()) continue;
    const double until = i + 1 < rows.size() ? rows[i + 1].t_s : rows.back().t_s;
    hold = std::max(hold, until - rows[i].t_s);
  }
  return hold;
}

// Plays the script on the waiting thread: the commands due at each instant (the trolleys' and
// the hoists'), each repeated every kRepeat_s while non-zero (the heartbeat of a held key), 0
// once the script has ended. The first row that moves starts the jog run; its outcome is
// forwarded to the run's future. A press shorter than the interval between calls is still sent
// once (the release follows at the next call): a script whose jogs all fell between two calls
// would otherwise never start its run. Nothing is sent once the controller refuses jogs (a
// fault stop latched, stopping): the run is over, its outcome follows.
class Player {
 public:
  Player(std::vector<ScriptRow> rows, drv::JogOptions opt) : rows_(std::move(rows)), opt_(opt) {}

  std::future<drv::RunSummary> begin() { return outcome_.get_future(); }

  void during(drv::DualDriveController& ctl, double t, bool stopping) {
    if (done_) return;
    if (started_ && run_.wait_for(std::chrono::seconds(0)) == std::future_status::ready) {
      done_ = true;
      outcome_.set_value(run_.get());
      return;
    }
    if (stopping) {
      if (!started_) stopped_before_first_jog();
      return;
    }
    const ScriptRow due = due_at(t);
    if (!started_) {
      if (due.releases()) return;
      start(ctl, due);
    } else if (const auto snap = ctl.snapshot();
               !drv::allowed(snap.state, snap.stop_latched, drv::Command::Jog).ok) {
      return;  // stopped: the run ends without further commands
    } else {
      send(ctl, due);
    }
    last_ = due;
  }

 private:
  // Stopped before the first press: nothing moved, and nothing will.
  void stopped_before_first_jog() {
    done_ = true;
    drv::RunSummary s;
    s.stop_reason = drv::StopReason::OperatorStop;
    s.stop_message = "stopped before the script's first jog; nothing moved";
    outcome_.set_value(s);
  }

  // The commands in effect at `t` (each axis' press that fell between two calls counts once).
  ScriptRow due_at(double t) {
    ScriptRow pressed;
    for (; next_ < rows_.size() && rows_[next_].t_s <= t; ++next_) {
      if (rows_[next_].command != 0) pressed.command = rows_[next_].command;
      if (rows_[next_].hoists != HoistCommand{}) pressed.hoists = rows_[next_].hoists;
    }
    ScriptRow c;
    if (next_ > 0 && t <= rows_.back().t_s) c = rows_[next_ - 1];
    if (c.command == 0) c.command = pressed.command;
    if (c.hoists == HoistCommand{}) c.hoists = pressed.hoists;
    return c;
  }

  // The first commands that move: whichever axis moves starts the run (its future is the
  // outcome); the other joins it.
  void start(drv::DualDriveController& ctl, const ScriptRow& c) {
    started_ = true;
    if (c.command != 0) {
      run_ = ctl.start_jog(c.command, opt_);
      if (c.hoists != HoistCommand{}) ctl.jog_hoists(c.hoists, opt_);
    } else {
      run_ = ctl.start_jog_hoists(c.hoists, opt_);
    }
  }

  // Each axis repeats its own held command (heartbeat), or sends its release once.
  void send(drv::DualDriveController& ctl, const ScriptRow& c) {
    if (c.command != 0 || last_.command != 0) ctl.jog(c.command);
    if (c.hoists != HoistCommand{} || last_.hoists != HoistCommand{}) ctl.jog_hoists(c.hoists);
  }

  std::vector<ScriptRow> rows_;
  drv::JogOptions opt_;
  std::promise<drv::RunSummary> outcome_;
  std::future<drv::RunSummary> run_;
  std::size_t next_ = 0;  // the first row not yet due
  bool started_ = false, done_ = false;
  ScriptRow last_;  // the commands sent last
};

void jog_command(const JogArgs& a, Context& ctx) {
  ignore_broken_pipes();
  const Config c = load_with_overrides(a.config);
  const drv::DrivesConfig drives = drv::load_drives_config(a.drives);
  const Script script = read_script(a.script);
  check_hoists_driven(script, drives, a.drives);
  const std::vector<ScriptRow>& rows = script.rows;
  double design_period = 0;
  const Shaper shaper = a.unshaped ? Shaper{} : design_for(c, &design_period);
  const bool json = a.config.json;
  const drv::JogOptions opt{hold_from(rows)};
  if (!json) {
    std::printf(
        "jog: %zu script rows over %.3f s, shaper %s (%zu impulses, %.3f s), records "
        "%.3f s at rest\n",
        rows.size(), rows.back().t_s, to_string(shaper.type), shaper.impulses.size(),
        shaper.duration(), opt.hold_s);
    std::fflush(stdout);
  }

  RunRequest req;
  req.drives = drives;
  req.inputs = {a.config.path, a.drives, a.script};
  req.log = a.log;
  req.print_plan = false;
  req.progress = !json;
  req.who = "jog";
  req.options.sim_plant.emplace();
  req.options.sim_plant->crane = c.crane;
  auto player = std::make_shared<Player>(rows, opt);
  RunRequest::DrivenRun driven;
  driven.during_period_s = kRepeat_s;
  req.options.shaper = shaper;
  // The jog's swing limit and hook-load limit on its acceleration come from the config's crane.
  req.options.crane = c.crane;
  driven.begin = [player](drv::DualDriveController&) { return player->begin(); };
  driven.during = [player](drv::DualDriveController& ctl, double t, bool stopping) {
    player->during(ctl, t, stopping);
  };
  req.driven = driven;
  const RunOutcome o = perform_run(req);
  const drv::RunSummary& s = o.summary;
  const std::string reason = o.completed ? "none" : o.reason;
  if (json) {
    print_json(
        {{"completed", o.completed},
         {"stop_reason", o.completed ? nlohmann::json(nullptr) : nlohmann::json(reason)},
         {"stop_message", o.completed ? std::string() : o.message},
         {"travel_m", s.travel_m},
         {"duration_s", s.duration_s},
         {"max_swing_deg", opt_json(s.max_swing_deg)},
         {"residual_swing_deg", opt_json(s.residual_swing_deg)},
         {"residual_window_s", s.residual_window_s},
         {"shaper", to_string(shaper.type)},
         {"measured", result_json(s.measured)},
         {"log", s.log_path.empty() ? nlohmann::json(nullptr) : nlohmann::json(s.log_path)}});
  } else if (o.run_finished) {
    if (o.completed) {
      std::printf("completed: trolley 1 travelled %.4f m in %.3f s\n", s.travel_m, s.duration_s);
    } else {
      std::printf("STOPPED (%s): %s\n", reason.c_str(), o.message.c_str());
    }
    print_result(std::nullopt, s.measured);
    print_swing_and_log(s);
  }
  std::fflush(stdout);
  ctx.exit_code = o.exit_code;
}

}  // namespace

void add_jog_command(CLI::App& app, Context& ctx) {
  const auto [cmd, a] = add_command(
      app, ctx, "jog",
      "Jog both trolleys together, and with hoist drives each crane's hoist, as a scripted "
      "operator would: each command of the script (-1..1 of the jog speed) ramp-limited and "
      "input-shaped in real time, a release a shaped stop. Exit 0 completed, 2 bad input, 3 "
      "stopped.",
      jog_command);
  add_config_options(cmd, a->config);
  cmd->add_option("--drives", a->drives, "Drives file (JSON), as for `dualcrane run`")->required();
  cmd->add_option("--script", a->script,
                  "CSV of `t_s,command[,hoist1,hoist2]` rows: from t_s seconds after arming, "
                  "the trolleys' command in [-1, 1] (0 = released) and, in the optional hoist "
                  "columns (the drives file's \"role\": \"hoist\" drives), each crane's hoist "
                  "command in [-1, 1] of its jog speed (+ raises the hook; equal commands one "
                  "ramp, unequal ones each shaped); times ascending from 0. The script ends at "
                  "its last row with every command released; the run records the swing at rest "
                  "for the longest stretch of all 0 in the script")
      ->required();
  cmd->add_flag(
      "--unshaped", a->unshaped,
      "Ramp-limited only, no shaper, the hoists' unequal jog too (for comparison with the "
      "config's shaper)");
  cmd->add_option("--log", a->log, "Run log CSV, one row per cycle (as for `dualcrane run`)");
  cmd->footer(kStopSignalsHelp);
}

}  // namespace dualcrane::cli
