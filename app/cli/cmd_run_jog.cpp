// SPDX-License-Identifier: GPL-3.0-or-later
// dualcrane jog: a scripted operator jogging both trolleys (tests, training, commissioning).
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

struct ScriptRow {
  double t_s = 0;
  double command = 0;
};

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

// `t_s,command` rows, times from the arm ascending from 0, commands in [-1, 1]; blank lines and
// `#` comments skipped, an optional `t_s,command` header first.
std::vector<ScriptRow> read_script(const std::string& path) {
  const std::string text = read_regular_file(path, kMaxScriptBytes, "--script", "jog script");
  std::istringstream in(text);
  std::vector<ScriptRow> rows;
  std::string raw;
  int line = 0, last_line = 0;
  bool any_jog = false;
  while (std::getline(in, raw)) {
    ++line;
    const std::string l = trim(raw);
    if (l.empty() || l.front() == '#') continue;
    if (rows.empty() && l == "t_s,command") continue;
    const auto comma = l.find(',');
    if (comma == std::string::npos || l.find(',', comma + 1) != std::string::npos) {
      throw InputError("--script", path + ":" + std::to_string(line) +
                                       ": expected two fields t_s,command, got " + echo(l));
    }
    ScriptRow r;
    r.t_s = number_field(path, line, "t_s", l.substr(0, comma));
    r.command = number_field(path, line, "command", l.substr(comma + 1));
    const double after = rows.empty() ? 0.0 : rows.back().t_s;
    if (r.t_s < after || r.t_s > kMaxScriptSeconds) {
      bad_row(path, line, "t_s", number_text(r.t_s),
              (rows.empty() ? std::string(">= 0") : ">= the previous row's " + number_text(after)) +
                  " and <= " + number_text(kMaxScriptSeconds) + " s");
    }
    if (r.command < -1 || r.command > 1) {
      bad_row(path, line, "command", number_text(r.command), "-1 <= command <= 1");
    }
    any_jog = any_jog || r.command != 0;
    rows.push_back(r);
    last_line = line;
  }
  if (!any_jog) {
    throw InputError("--script", path + ": no row commands a jog (every command is 0 or none)");
  }
  // The last row is where the script ends: a command there would be held for no time (or,
  // were it held, until somebody stops the run). The operator writes the release.
  if (rows.back().command != 0) {
    throw InputError("--script", path + ":" + std::to_string(last_line) +
                                     ": command = " + number_text(rows.back().command) +
                                     " on the last row, which ends the script (allowed: 0, the "
                                     "release; add a row `t_s,0` for when the jog ends)");
  }
  return rows;
}

// The run keeps recording at rest for the longest stretch of 0 the script holds (the last
// row's time ends the trailing one), so a pause between presses continues the run and the
// trailing rest is measured.
double hold_from(const std::vector<ScriptRow>& rows) {
  double hold = 0;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (rows[i].command != 0) continue;
    const double until = i + 1 < rows.size() ? rows[i + 1].t_s : rows.back().t_s;
    hold = std::max(hold, until - rows[i].t_s);
  }
  return hold;
}

// Plays the script on the waiting thread: the command due at each instant, repeated every
// kRepeat_s while non-zero (the heartbeat of a held key), 0 once the script has ended. The
// first non-zero row starts the jog run; its outcome is forwarded to the run's future. A press
// shorter than the interval between calls is still sent once (the release follows at the next
// call): a script whose jogs all fell between two calls would otherwise never start its run.
// Nothing is sent once the controller refuses jogs (a fault stop latched, stopping): the run
// is over, its outcome follows.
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
      if (!started_) {
        // Stopped before the first press: nothing moved, and nothing will.
        done_ = true;
        drv::RunSummary s;
        s.stop_reason = drv::StopReason::OperatorStop;
        s.stop_message = "stopped before the script's first jog; nothing moved";
        outcome_.set_value(s);
      }
      return;
    }
    const bool ended = t > rows_.back().t_s;
    double c = 0, pressed = 0;
    for (; next_ < rows_.size() && rows_[next_].t_s <= t; ++next_) {
      if (rows_[next_].command != 0) pressed = rows_[next_].command;
    }
    if (next_ > 0) c = rows_[next_ - 1].command;
    if (ended) c = 0;
    if (c == 0) c = pressed;
    if (!started_) {
      if (c == 0) return;
      started_ = true;
      run_ = ctl.start_jog(c, opt_);
    } else if (const auto snap = ctl.snapshot();
               !drv::allowed(snap.state, snap.stop_latched, drv::Command::Jog).ok) {
      return;  // stopped: the run ends without further commands
    } else if (c != 0 || last_ != 0) {
      ctl.jog(c);  // the held command again (heartbeat), or its release once
    }
    last_ = c;
  }

 private:
  std::vector<ScriptRow> rows_;
  drv::JogOptions opt_;
  std::promise<drv::RunSummary> outcome_;
  std::future<drv::RunSummary> run_;
  std::size_t next_ = 0;  // the first row not yet due
  bool started_ = false, done_ = false;
  double last_ = 0;
};

void jog_command(const JogArgs& a, Context& ctx) {
  ignore_broken_pipes();
  const Config c = load_with_overrides(a.config);
  const drv::DrivesConfig drives = drv::load_drives_config(a.drives);
  const std::vector<ScriptRow> rows = read_script(a.script);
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
      "Jog both trolleys together as a scripted operator would: each command of the script "
      "(-1..1 of the jog speed) ramp-limited and input-shaped in real time, a release a shaped "
      "stop. Exit 0 completed, 2 bad input, 3 stopped.",
      jog_command);
  add_config_options(cmd, a->config);
  cmd->add_option("--drives", a->drives, "Drives file (JSON), as for `dualcrane run`")->required();
  cmd->add_option("--script", a->script,
                  "CSV of `t_s,command` rows: from t_s seconds after arming, the command in "
                  "[-1, 1] (0 = released); times ascending from 0. The script ends at its last "
                  "row with a release; the run records the swing at rest for the longest "
                  "stretch of 0 in the script")
      ->required();
  cmd->add_flag("--unshaped", a->unshaped,
                "Ramp-limited only, no shaper (for comparison with the config's shaper)");
  cmd->add_option("--log", a->log, "Run log CSV, one row per cycle (as for `dualcrane run`)");
  cmd->footer(kStopSignalsHelp);
}

}  // namespace dualcrane::cli
