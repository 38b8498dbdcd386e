// SPDX-License-Identifier: GPL-3.0-or-later
#include <cmath>
#include <cstdio>
#include <memory>

#include "common.hpp"
#include "dualcrane/replay.hpp"
#include "dualcrane/run_record.hpp"
#include "dualcrane/scenario.hpp"

namespace dualcrane::cli {
namespace {

struct SimulateArgs {
  ConfigOptions config;
  std::string shaper;
  std::string period_model;
  std::string csv;
  std::string replay;
  double tail = 0;
};

void print_metrics(const SimMetrics& m) {
  std::printf("theta1max %8.3f deg   theta1res %8.4f deg\n", m.theta1_max * kDegPerRad,
              m.theta1_res * kDegPerRad);
  std::printf("theta3max %8.3f deg   theta3res %8.4f deg\n", m.theta3_max * kDegPerRad,
              m.theta3_res * kDegPerRad);
  std::printf("move ends %8.3f s     rope tension %.1f .. %.1f N%s\n", m.move_end, m.tension_min,
              m.tension_max, m.slack_rope ? "  SLACK ROPE" : "");
  std::printf("max constraint residual %.3g m\n", m.residual_max);
}

// JSON has no NaN: a deviation with no sensor reading to compare is null.
nlohmann::json number_or_null(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

void print_deviation(const char* name, const ReplayDeviation& d) {
  if (d.compared == 0) {
    std::printf("%s measured vs model: no readings in the record\n", name);
    return;
  }
  std::printf("%s measured vs model: max %.4f deg, rms %.4f deg (%zu readings)\n", name, d.max_deg,
              d.rms_deg, d.compared);
}

// The ropes of a move with hoisting: from and to, when they stop, how the shaper followed
// them, and the rest the residual swing is judged about.
nlohmann::json hoisting_json(const Config& c, const CaseResult& r) {
  const RopeSchedule& ropes = *r.ropes;
  const Angles& rest = r.sim.final_rest;
  nlohmann::json impulses = nlohmann::json::array();
  for (const Impulse& i : r.shaper.impulses)
    impulses.push_back({{"time_s", i.time}, {"amplitude", i.amplitude}});
  return {
      {"rope_lengths_from_m", {ropes.from()[0], ropes.from()[1]}},
      {"rope_lengths_to_m", {ropes.to()[0], ropes.to()[1]}},
      {"hoist_end_s", ropes.end()},
      {"hoists_shaped", ropes.unequal()},
      {"rope_schedule", to_string(c.shaper.rope_schedule)},
      {"trim_simulations", r.trim_simulations},
      {"impulses", impulses},
      {"theta1_final_rest_deg", rest.theta1 * kDegPerRad},
      {"theta2_final_rest_deg", rest.theta2 * kDegPerRad},
      {"theta3_final_rest_deg", rest.theta3 * kDegPerRad},
      {"energy_balance_max", r.sim.metrics.energy_drift},
      {"reference_max_velocity_mps",
       r.reference_limits ? nlohmann::json(r.reference_limits->first) : nlohmann::json(nullptr)},
      {"reference_max_acceleration_mps2",
       r.reference_limits ? nlohmann::json(r.reference_limits->second) : nlohmann::json(nullptr)}};
}

void print_hoisting(const Config& c, const CaseResult& r) {
  const RopeSchedule& ropes = *r.ropes;
  std::printf("hoisting: ropes %.3f, %.3f m -> %.3f, %.3f m, done at %.3f s%s\n", ropes.from()[0],
              ropes.from()[1], ropes.to()[0], ropes.to()[1], ropes.end(),
              ropes.unequal() ? " (unequal: the hoists' references shaped too)" : "");
  std::printf(
      "rope schedule %s%s; residual judged about the final rest theta1 = %.4f deg\n",
      to_string(c.shaper.rope_schedule),
      r.trim_simulations > 0
          ? (", trimmed on the model in " + std::to_string(r.trim_simulations) + " runs").c_str()
          : "",
      r.sim.final_rest.theta1 * kDegPerRad);
  std::printf("energy balance (E - E0 - W) / (m g l) max %.3g\n", r.sim.metrics.energy_drift);
  if (r.reference_limits)
    std::printf(
        "reference slowed to %.4f m/s, %.4f m/s^2 so that the shaped move keeps the "
        "move's limits while the ropes shorten\n",
        r.reference_limits->first, r.reference_limits->second);
}

// simulate CONFIG --replay LOG.csv: the recorded trolley motion through the model.
void run_replay(const SimulateArgs& a, Context& ctx) {
  Config c = load_with_overrides(a.config);
  const OutputFile csv_file{"--csv", {a.config.path, a.replay}};
  if (!a.csv.empty()) check_output_file(a.csv, csv_file);
  const RunRecord rec = read_run_record(a.replay, "--replay");
  const ReplayResult r = replay(c.crane, rec, c.simulation, a.tail, "--replay");
  if (!a.csv.empty()) write_samples_csv(a.csv, r.sim.samples, csv_file);

  nlohmann::json j = metrics_json(r.sim.metrics);
  j["theta1_eq_deg"] = r.sim.equilibrium.theta1 * kDegPerRad;
  nlohmann::json rj = {{"source", r.source},
                       {"rows", r.rows},
                       {"span_s", r.span_s},
                       {"spacing_m", r.spacing_m},
                       {"compared_rows", r.theta1.compared},
                       {"repeated_readings", r.repeated_readings}};
  // theta1's deviation; null without a theta1_meas_deg column or without a reading in it.
  rj["max_deviation_deg"] = r.has_theta1 ? number_or_null(r.theta1.max_deg) : nullptr;
  rj["rms_deviation_deg"] = r.has_theta1 ? number_or_null(r.theta1.rms_deg) : nullptr;
  if (r.has_theta2) {
    rj["theta2_max_deviation_deg"] = number_or_null(r.theta2.max_deg);
    rj["theta2_rms_deviation_deg"] = number_or_null(r.theta2.rms_deg);
  }
  if (!r.spacing_note.empty()) rj["spacing_note"] = r.spacing_note;
  j["replay"] = rj;
  if (!a.csv.empty()) j["csv"] = a.csv;
  if (a.config.json) {
    print_json(j);
  } else {
    std::printf("replay of %s: %zu rows over %.3f s, trolleys %.4f m apart\n", r.source.c_str(),
                r.rows, r.span_s, r.spacing_m);
    if (!r.spacing_note.empty()) std::printf("note: %s\n", r.spacing_note.c_str());
    print_metrics(r.sim.metrics);
    if (r.has_theta1) print_deviation("theta1", r.theta1);
    if (r.has_theta2) print_deviation("theta2", r.theta2);
    if (!r.has_theta1 && !r.has_theta2) {
      std::printf("no theta1_meas_deg column: nothing measured to compare with\n");
    }
    if (!a.csv.empty()) std::printf("samples written to %s\n", a.csv.c_str());
  }
  ctx.exit_code = kOk;
}

}  // namespace

void add_simulate_command(CLI::App& app, Context& ctx) {
  auto a = std::make_shared<SimulateArgs>();
  auto* cmd = app.add_subcommand(
      "simulate", "Simulate the shaped move on the full nonlinear model and report swing metrics");
  add_config_options(cmd, a->config);
  auto* shaper = cmd->add_option("--shaper", a->shaper,
                                 "Override shaper.type (unshaped runs without shaping)");
  auto* period = cmd->add_option("--period-model", a->period_model,
                                 "Override shaper.period_model: linearized, formula16, "
                                 "single_pendulum");
  cmd->add_option("--csv", a->csv, "Write every output sample to this CSV file");
  auto* rep = cmd->add_option("--replay", a->replay,
                              "Simulate the trolleys' recorded motion from a run log (columns "
                              "t_s, x1_act_m, x2_act_m, v1_act_m_s, v2_act_m_s) instead of the "
                              "planned move; compares with theta1_meas_deg when present")
                  ->type_name("LOG.csv");
  rep->excludes(shaper)->excludes(period);
  cmd->add_option("--tail", a->tail, "With --replay: simulate this long after the record ends [s]")
      ->needs(rep)
      ->type_name("SECONDS");
  cmd->callback([a, &ctx] {
    if (!a->replay.empty()) {
      run_replay(*a, ctx);
      return;
    }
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
    j["theta1_eq_deg"] = r.sim.equilibrium.theta1 * kDegPerRad;
    if (r.ropes) j["hoisting"] = hoisting_json(c, r);
    if (!a->csv.empty()) j["csv"] = a->csv;
    if (a->config.json) {
      print_json(j);
    } else {
      const std::string period_text =
          shaper_period_text(c, r.design_period_s, r.reference_period_s);
      if (r.shaper.type == ShaperType::Custom)
        std::printf("shaper custom, %zu impulses, %s, added delay %.3f s\n",
                    r.shaper.impulses.size(), period_text.c_str(), r.shaper.duration());
      else
        std::printf("shaper %s, %s, added delay %.3f s\n", to_string(r.shaper.type),
                    period_text.c_str(), r.shaper.duration());
      if (r.ropes) print_hoisting(c, r);
      print_metrics(r.sim.metrics);
      if (!a->csv.empty()) std::printf("samples written to %s\n", a->csv.c_str());
    }
    ctx.exit_code = kOk;
  });
}

}  // namespace dualcrane::cli
