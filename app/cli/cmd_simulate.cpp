// SPDX-License-Identifier: GPL-3.0-or-later
#include <cstdio>
#include <memory>

#include "common.hpp"
#include "dualcrane/scenario.hpp"

namespace dualcrane::cli {
namespace {

struct SimulateArgs {
  ConfigOptions config;
  std::string shaper;
  std::string period_model;
  std::string csv;
};

}  // namespace

void add_simulate_command(CLI::App& app, Context& ctx) {
  auto a = std::make_shared<SimulateArgs>();
  auto* cmd = app.add_subcommand(
      "simulate", "Simulate the shaped move on the full nonlinear model and report swing metrics");
  add_config_options(cmd, a->config);
  cmd->add_option("--shaper", a->shaper, "Override shaper.type (unshaped runs without shaping)");
  cmd->add_option("--period-model", a->period_model,
                  "Override shaper.period_model: linearized, formula16, single_pendulum");
  cmd->add_option("--csv", a->csv, "Write every output sample to this CSV file");
  cmd->callback([a, &ctx] {
    Overrides extra;
    if (!a->shaper.empty()) extra.emplace_back("shaper.type", a->shaper);
    if (!a->period_model.empty()) extra.emplace_back("shaper.period_model", a->period_model);
    Config c = load_with_overrides(a->config, extra);
    // A bad --csv is refused before the simulation, not after it.
    const OutputFile csv_file{"--csv", {a->config.path}};
    if (!a->csv.empty()) check_output_file(a->csv, csv_file);
    c.simulation.record_samples = true;
    const CaseResult r = run_case(c);
    if (!a->csv.empty()) write_samples_csv(a->csv, r.sim.samples, csv_file);

    nlohmann::json j = metrics_json(r.sim.metrics);
    j["design_period_s"] = r.design_period_s;
    j["shaper"] = to_string(r.shaper.type);
    j["period_model"] = to_string(c.shaper.period_model);
    j["shaper_duration_s"] = r.shaper.duration();
    j["theta1_eq_deg"] = r.sim.equilibrium.theta1 * kRadToDeg;
    if (!a->csv.empty()) j["csv"] = a->csv;
    if (a->config.json) {
      print_json(j);
    } else {
      const auto& m = r.sim.metrics;
      std::printf("shaper %s, designed for T = %.4f s (%s), added delay %.3f s\n",
                  to_string(r.shaper.type), r.design_period_s, to_string(c.shaper.period_model),
                  r.shaper.duration());
      std::printf("theta1max %8.3f deg   theta1res %8.4f deg\n", m.theta1_max * kRadToDeg,
                  m.theta1_res * kRadToDeg);
      std::printf("theta3max %8.3f deg   theta3res %8.4f deg\n", m.theta3_max * kRadToDeg,
                  m.theta3_res * kRadToDeg);
      std::printf("move ends %8.3f s     rope tension %.1f .. %.1f N%s\n", m.move_end,
                  m.tension_min, m.tension_max, m.slack_rope ? "  SLACK ROPE" : "");
      std::printf("max constraint residual %.3g m\n", m.residual_max);
      if (!a->csv.empty()) std::printf("samples written to %s\n", a->csv.c_str());
    }
    ctx.exit_code = kOk;
  });
}

}  // namespace dualcrane::cli
