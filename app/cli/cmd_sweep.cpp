// SPDX-License-Identifier: GPL-3.0-or-later
#include <cstdio>
#include <memory>
#include <sstream>

#include "common.hpp"
#include "dualcrane/messages.hpp"
#include "dualcrane/robustness.hpp"

namespace dualcrane::cli {
namespace {

struct SweepArgs {
  ConfigOptions config;
  std::string shaper;
  SweepAxis a1;
  SweepAxis a2;
  std::string csv;
  unsigned threads = 0;
};

void check_axis(const SweepAxis& a, const std::string& suffix) {
  if (a.steps < 1 || a.steps > 1000)
    throw InputError("--steps" + suffix, out_of_range_text("--steps" + suffix, a.steps, "",
                                                           bounds_text(1, true, 1000, true)));
}

std::string sweep_csv(const SweepResult& r) {
  std::ostringstream out;
  out.precision(10);
  out << r.axis1.param;
  if (r.axis2) out << ',' << r.axis2->param;
  out << ",ok,design_period_s,theta1_max_deg,theta1_res_deg,theta3_max_deg,theta3_res_deg,"
         "move_end_s,rope_tension_min_n,rope_tension_max_n,slack_rope,error\n";
  for (const auto& p : r.points) {
    out << p.value1;
    if (r.axis2) out << ',' << p.value2;
    const auto& m = p.metrics;
    out << ',' << (p.ok ? 1 : 0) << ',' << p.design_period_s << ',' << m.theta1_max * kDegPerRad
        << ',' << m.theta1_res * kDegPerRad << ',' << m.theta3_max * kDegPerRad << ','
        << m.theta3_res * kDegPerRad << ',' << m.move_end << ',' << m.tension_min << ','
        << m.tension_max << ',' << (m.slack_rope ? 1 : 0) << ",\"" << p.error << "\"\n";
  }
  return out.str();
}

nlohmann::json sweep_json(const SweepArgs& a, const Config& c, const SweepResult& r, bool two_d) {
  nlohmann::json pts = nlohmann::json::array();
  for (const auto& p : r.points) {
    nlohmann::json jp = metrics_json(p.metrics);
    jp["value"] = p.value1;
    if (two_d) jp["value2"] = p.value2;
    jp["ok"] = p.ok;
    jp["design_period_s"] = p.design_period_s;
    if (!p.ok) jp["error"] = p.error;
    pts.push_back(jp);
  }
  nlohmann::json j{{"param", a.a1.param}, {"shaper", to_string(c.shaper.type)}, {"points", pts}};
  if (two_d) j["param2"] = a.a2.param;
  if (!a.csv.empty()) j["csv"] = a.csv;
  return j;
}

void print_curve(const SweepArgs& a, const SweepResult& r) {
  std::printf("%-24s %10s %12s %12s %12s\n", a.a1.param.c_str(), "T_design", "theta1max",
              "theta1res", "theta3max");
  for (const auto& p : r.points) {
    if (!p.ok) {
      std::printf("%-24.6g %s\n", p.value1, p.error.c_str());
      continue;
    }
    std::printf("%-24.6g %9.4fs %11.3f° %11.4f° %11.3f°\n", p.value1, p.design_period_s,
                p.metrics.theta1_max * kDegPerRad, p.metrics.theta1_res * kDegPerRad,
                p.metrics.theta3_max * kDegPerRad);
  }
}

void print_map_summary(const SweepArgs& a, const SweepResult& r) {
  std::size_t ok = 0;
  double worst = 0;
  for (const auto& p : r.points)
    if (p.ok) {
      ++ok;
      worst = std::max(worst, p.metrics.theta1_res);
    }
  std::printf("%zu points (%zu simulated, %zu without an assembly); worst theta1res %.4f deg\n",
              r.points.size(), ok, r.points.size() - ok, worst * kDegPerRad);
  if (a.csv.empty())
    std::printf("use --csv FILE to save the map\n");
  else
    std::printf("map written to %s\n", a.csv.c_str());
}

void sweep_command(const SweepArgs& a, Context& ctx) {
  check_axis(a.a1, "");
  std::optional<SweepAxis> axis2;
  if (!a.a2.param.empty()) {
    check_axis(a.a2, "2");
    axis2 = a.a2;
  }
  Overrides extra;
  if (!a.shaper.empty()) extra.emplace_back("shaper.type", a.shaper);
  const Config c = load_with_overrides(a.config, extra);
  // A bad --csv is refused before the sweep, which may run for minutes, not after it.
  const OutputFile csv_file{"--csv", {a.config.path}};
  if (!a.csv.empty()) check_output_file(a.csv, csv_file);

  std::unique_ptr<ProgressBar> bar;
  std::function<void(std::size_t, std::size_t)> progress;
  if (!a.config.json) {
    bar = std::make_unique<ProgressBar>("sweep");
    progress = [&bar](std::size_t done, std::size_t total) { bar->update(done, total); };
  }
  const SweepResult r = sweep(c, a.a1, axis2, progress, nullptr, a.threads);
  if (bar) bar->finish();
  if (!a.csv.empty()) write_file_atomically(a.csv, sweep_csv(r), csv_file);

  if (a.config.json) {
    print_json(sweep_json(a, c, r, axis2.has_value()));
  } else if (!axis2) {
    print_curve(a, r);
  } else {
    print_map_summary(a, r);
  }
  ctx.exit_code = kOk;
}

}  // namespace

void add_sweep_command(CLI::App& app, Context& ctx) {
  const auto [cmd, a] = add_command(
      app, ctx, "sweep",
      "Robustness: vary plant parameter(s) against the fixed nominal design (1-D or 2-D map)",
      sweep_command);
  add_config_options(cmd, a->config);
  cmd->add_option("--shaper", a->shaper, "Override shaper.type");
  cmd->add_option("--param", a->a1.param, "Dotted path to vary, e.g. crane.trolley_spacing")
      ->required();
  cmd->add_option("--from", a->a1.from, "First value")->required();
  cmd->add_option("--to", a->a1.to, "Last value")->required();
  cmd->add_option("--steps", a->a1.steps, "Number of values, from..to inclusive")->required();
  auto* p2 = cmd->add_option("--param2", a->a2.param, "Second parameter for a 2-D map");
  cmd->add_option("--from2", a->a2.from, "First value of --param2")->needs(p2);
  cmd->add_option("--to2", a->a2.to, "Last value of --param2")->needs(p2);
  cmd->add_option("--steps2", a->a2.steps, "Number of values of --param2")->needs(p2);
  cmd->add_option("--csv", a->csv, "Write every point to this CSV file");
  cmd->add_option("--threads", a->threads, "Worker threads (0 = all cores)")->capture_default_str();
}

}  // namespace dualcrane::cli
