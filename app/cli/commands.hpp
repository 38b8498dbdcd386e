// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <string>

namespace dualcrane::cli {

// Exit codes shared by every command (documented in docs/cli.md).
enum ExitCode : int { kOk = 0, kInternal = 1, kBadInput = 2, kStoppedByFault = 3 };

struct Context {
  int exit_code = kOk;
};

// Each command lives in its own cmd_<name>.cpp and registers a CLI11 subcommand whose callback
// sets ctx.exit_code. Throw dualcrane::InputError for bad input (main maps it to exit 2 with the
// message on stderr) and anything else derived from std::exception for internal failures (1).
void add_period_command(CLI::App& app, Context& ctx);
void add_shaper_command(CLI::App& app, Context& ctx);
void add_simulate_command(CLI::App& app, Context& ctx);
void add_sweep_command(CLI::App& app, Context& ctx);
void add_reproduce_command(CLI::App& app, Context& ctx);
void add_identify_command(CLI::App& app, Context& ctx);  // swing from a run log
void add_design_command(CLI::App& app, Context& ctx);
void add_run_command(CLI::App& app, Context& ctx);        // drive layer, cmd_run.cpp
void add_reset_command(CLI::App& app, Context& ctx);      // drive layer, cmd_run_reset.cpp
void add_calibrate_command(CLI::App& app, Context& ctx);  // drive layer, cmd_run_calibrate.cpp
void add_jog_command(CLI::App& app, Context& ctx);        // drive layer, cmd_run_jog.cpp

// One JSON object on stdout, pretty-printed, newline-terminated.
void print_json(const nlohmann::json& j);

}  // namespace dualcrane::cli
