// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "commands.hpp"
#include "dualcrane/drivers/controller.hpp"

// One supervised run on the two drives, shared by `run`, `calibrate` and `jog`: stop requests from
// signals, connect, the first reading (the plan starts where the trolleys stand), the limit
// check, arm, the move with its progress line, and disarm after a completed move. Whatever ends
// it stops both trolleys first (see the signal notes in cmd_run_session.cpp).
namespace dualcrane::cli {

// Trolley 1's swing readings as the controller polled them, one per cycle, on the controller's
// cycle clock (total_cycles x cycle period, from connecting), and the time the next cycle is
// due: a plan started now begins then.
// The signals `run`, `jog` and `calibrate` take as stop requests, for their help footers.
inline constexpr const char* kStopSignalsHelp =
    "Stop requests: SIGINT (Ctrl-C), SIGTERM, SIGHUP, SIGTSTP (Ctrl-Z) and every other signal\n"
    "that would end the process (SIGUSR1, SIGUSR2, SIGALRM, SIGPROF, SIGVTALRM, SIGXCPU, SIGPWR,\n"
    "real-time signals, ...) are the operator's Stop: a shaped stop of both trolleys to rest.\n"
    "SIGQUIT (Ctrl-\\) and any second stop request (Ctrl-C again) are the E-STOP: the quick\n"
    "stop of both at once. Either ends with exit 3 once both stand still; a closed stdout or\n"
    "stderr pipe does not end the run.";

struct SwingReadings {
  std::vector<double> t_s, theta1_deg;  // NaN: no reading that cycle
  double next_cycle_s = 0;
};

struct RunRequest {
  drivers::DrivesConfig drives;
  std::vector<std::string> inputs;  // the run's input files: never overwritten by the log
  std::string log;                  // run log path ("" = none)
  drivers::ControllerOptions options;
  // Builds the plan from the first reading of both drives (where they stand). May throw
  // InputError, which ends the run before arming.
  std::function<drivers::MotionPlan(const drivers::Snapshot&)> make_plan;
  // For a plan made from the swing (settle), instead of make_plan: called after observe_s
  // seconds of readings (the plan checked before arming), and once more right after arming
  // with the readings up to then; that plan is checked again and started at once, so the swing
  // it was made for is the one there is. A refusal then disarms both (nothing moved).
  std::function<drivers::MotionPlan(const drivers::Snapshot&, const SwingReadings&)>
      make_swing_plan;
  double observe_s = 0;
  // Instead of a planned move (make_plan is then not called): a run the caller drives itself,
  // a scripted jog. `begin` is called once both drives are armed and returns the run's outcome;
  // `during` then runs on the waiting thread every `during_period_s` until that outcome is
  // ready, with the time since `begin` and whether a stop was requested (the stop itself has
  // gone to the controller already: `during` must send no further motion then).
  struct DrivenRun {
    std::function<std::future<drivers::RunSummary>(drivers::DualDriveController&)> begin;
    std::function<void(drivers::DualDriveController&, double elapsed_s, bool stop_requested)>
        during;
    double during_period_s = 0.05;
  };
  std::optional<DrivenRun> driven;
  bool print_plan = true;   // the plan on stdout before arming
  bool progress = true;     // the progress line on stderr
  std::string who = "run";  // "dualcrane <who>:" prefixes the stderr lines
};

struct RunOutcome {
  int exit_code = kOk;
  bool completed = false;
  std::string reason = "none";  // stop_reason identifier
  std::string message;
  bool run_finished = false;    // the controller reported the move's end (completed or stopped)
  drivers::RunSummary summary;  // the controller's, when run_finished
  std::vector<drivers::Violation> violations;
  std::optional<drivers::MotionPlan> plan;  // as started
};

// SIGPIPE ignored for the rest of the process: a command that drives the trolleys reports
// what happened after the run too, and a closed stdout pipe (`... | head`, then Ctrl-C) must
// not kill it between the stop and that report. Call first thing in such a command.
void ignore_broken_pipes();

// Runs the request to its end. Never prints JSON; failures are also said on stderr.
RunOutcome perform_run(const RunRequest& r);

nlohmann::json violations_json(const std::vector<drivers::Violation>& v);
std::string describe_link(const drivers::DriveConfig& d);
// The text report's last lines for `run` and `jog`: the measured swing (when sensors gave one)
// and the run log's path.
void print_swing_and_log(const drivers::RunSummary& s);

}  // namespace dualcrane::cli
