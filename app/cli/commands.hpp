// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <CLI/CLI.hpp>
#include <memory>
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
#ifdef DUALCRANE_LIFT_PLAN
void add_lift_plan_command(CLI::App& app, Context& ctx);  // the PDF plan (Qt builds only)
#endif

// A subcommand and the options its flags parse into (shared with its callback, which CLI11 runs
// after parsing, so the options outlive this function).
template <class Args>
struct Command {
  CLI::App* cmd;
  std::shared_ptr<Args> args;
};

// Registers subcommand `name` whose callback is run(args, ctx), the one way every command is wired.
template <class Args>
Command<Args> add_command(CLI::App& app, Context& ctx, const std::string& name,
                          const std::string& description, void (*run)(const Args&, Context&)) {
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(name, description);
  cmd->callback([args, &ctx, run] { run(*args, ctx); });
  return {cmd, args};
}

// One JSON object on stdout, pretty-printed, newline-terminated.
void print_json(const nlohmann::json& j);

}  // namespace dualcrane::cli
