// SPDX-License-Identifier: GPL-3.0-or-later
#include <iostream>

#include "commands.hpp"
#include "dualcrane/params.hpp"

int main(int argc, char** argv) {
  using namespace dualcrane::cli;
  CLI::App app{
      "dualcrane - anti-swing input shaping for a payload carried by two overhead cranes.\n"
      "Offline tuning, simulation and drive execution. Exit codes: 0 ok, 1 internal failure,\n"
      "2 bad input, 3 move stopped by a fault."};
  app.set_version_flag("--version", std::string(DUALCRANE_VERSION));
  app.require_subcommand(1);
  app.fallthrough(false);

  Context ctx;
  add_period_command(app, ctx);
  add_shaper_command(app, ctx);
  add_simulate_command(app, ctx);
  add_sweep_command(app, ctx);
  add_reproduce_command(app, ctx);
  add_identify_command(app, ctx);
  add_design_command(app, ctx);
  add_run_command(app, ctx);
  add_reset_command(app, ctx);
  add_calibrate_command(app, ctx);
  add_jog_command(app, ctx);
#ifdef DUALCRANE_LIFT_PLAN
  add_lift_plan_command(app, ctx);
#endif

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version are "errors" with exit code 0 in CLI11.
    const int rc = app.exit(e);
    return rc == 0 ? kOk : kBadInput;
  } catch (const dualcrane::InputError& e) {
    std::cerr << "dualcrane: error: " << e.what() << "\n";
    return kBadInput;
  } catch (const std::exception& e) {
    std::cerr << "dualcrane: internal error: " << e.what() << "\n";
    return kInternal;
  }
  return ctx.exit_code;
}
