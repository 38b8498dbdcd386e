// SPDX-License-Identifier: GPL-3.0-or-later
#include <cstdio>
#include <memory>

#include "common.hpp"
#include "dualcrane/messages.hpp"
#include "dualcrane/robust_design.hpp"

namespace dualcrane::cli {
namespace {

struct DesignArgs {
  ConfigOptions config;
  std::vector<std::string> uncertainty;
  double max_residual = RobustDesignOptions{}.max_residual_deg;
  std::string write;
  unsigned threads = RobustDesignOptions{}.threads;
};

nlohmann::json where_json(const std::map<std::string, double>& at) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [k, v] : at) j["crane." + k] = v;
  return j;
}

std::string where_text(const std::map<std::string, double>& at) {
  std::string s;
  for (const auto& [k, v] : at) s += (s.empty() ? "" : ", ") + k + " = " + figure_text(v, 6);
  return s;
}

// The designed sequence as a config's custom shaper.
Config with_designed_shaper(Config c, const Shaper& designed) {
  c.shaper.type = ShaperType::Custom;
  set_impulses(c.shaper, designed);
  return c;
}

nlohmann::json design_json(const DesignArgs& a, const RobustDesign& d) {
  const ShaperOnBox& r = d.result;
  nlohmann::json times = nlohmann::json::array(), amps = nlohmann::json::array();
  for (const auto& imp : r.shaper.impulses) {
    times.push_back(imp.time);
    amps.push_back(imp.amplitude);
  }
  nlohmann::json classical = nlohmann::json::array();
  for (const auto& k : d.classical) {
    nlohmann::json jk{{"type", k.name},
                      {"duration_s", k.duration_s},
                      {"worst_residual_deg", k.worst_residual_deg},
                      {"meets_limit", k.meets_limit}};
    if (!k.ok) jk["error"] = k.error;
    classical.push_back(jk);
  }
  nlohmann::json box_j = nlohmann::json::object();
  for (const auto& u : d.box) box_j["crane." + u.key] = {u.lo, u.hi};
  nlohmann::json j{{"times_s", times},
                   {"amplitudes", amps},
                   {"duration_s", r.duration_s},
                   {"worst_residual_deg", r.worst_residual_deg},
                   {"worst_at", where_json(r.worst_at)},
                   {"meets_limit", r.meets_limit},
                   {"max_residual_deg", a.max_residual},
                   {"found_by", r.name},
                   {"box", box_j},
                   {"period_min_s", d.period_min_s},
                   {"period_max_s", d.period_max_s},
                   {"grid_steps", d.grid_steps},
                   {"classical", classical},
                   {"shorter_than_classical", d.shorter_than_classical},
                   {"note", d.note},
                   {"simulations", d.simulations}};
  if (!a.write.empty()) j["written"] = a.write;
  return j;
}

void print_design(const DesignArgs& a, const RobustDesign& d) {
  const ShaperOnBox& r = d.result;
  std::printf("box:");
  for (const auto& u : d.box)
    std::printf(" %s %s..%s", u.key.c_str(), number_text(u.lo).c_str(), number_text(u.hi).c_str());
  std::printf("\nexact period over the box %.4f .. %.4f s\n", d.period_min_s, d.period_max_s);
  std::printf("designed sequence (%s):\n  %-4s %12s %12s\n", r.name.c_str(), "i", "time [s]",
              "amplitude");
  int i = 1;
  for (const auto& imp : r.shaper.impulses)
    std::printf("  %-4d %12.5f %12.6f\n", i++, imp.time, imp.amplitude);
  std::string grid;
  for (int s : d.grid_steps) grid += (grid.empty() ? "" : " x ") + std::to_string(s);
  std::printf("duration %.4f s, worst residual %.4f deg on the %s grid at %s (limit %s deg)\n",
              r.duration_s, r.worst_residual_deg, grid.c_str(), where_text(r.worst_at).c_str(),
              number_text(a.max_residual).c_str());
  std::printf("classical shapers at the nominal plant, same grid:\n");
  std::printf("  %-12s %12s %14s\n", "type", "duration [s]", "worst [deg]");
  for (const auto& k : d.classical) {
    if (!k.ok) {
      std::printf("  %-12s %s\n", k.name.c_str(), k.error.c_str());
      continue;
    }
    std::printf("  %-12s %12.4f %14.4f%s\n", k.name.c_str(), k.duration_s, k.worst_residual_deg,
                k.meets_limit ? "" : "  over the limit");
  }
  std::printf("%s\n", d.note.c_str());
  if (!a.write.empty()) std::printf("config written to %s\n", a.write.c_str());
}

void design_command(const DesignArgs& a, Context& ctx) {
  Config c = load_with_overrides(a.config);
  std::vector<Uncertainty> box;
  for (const auto& spec : a.uncertainty)
    box.push_back(parse_uncertainty(spec, c.crane, "--uncertainty"));
  // A bad --write is refused before the design runs, not after it.
  const OutputFile out_file{"--write", {a.config.path}};
  if (!a.write.empty()) check_output_file(a.write, out_file);

  RobustDesignOptions opt;
  opt.box_field = "--uncertainty";
  opt.max_residual_field = "--max-residual";
  opt.max_residual_deg = a.max_residual;
  opt.threads = a.threads;
  const RobustDesign d = design_robust_shaper(c, box, opt);
  if (!a.write.empty()) save_config(a.write, with_designed_shaper(c, d.result.shaper), out_file);
  if (a.config.json) {
    print_json(design_json(a, d));
  } else {
    print_design(a, d);
  }
  ctx.exit_code = kOk;
}

}  // namespace

void add_design_command(CLI::App& app, Context& ctx) {
  const auto [cmd, a] = add_command(
      app, ctx, "design",
      "Robust shaper: the shortest impulse sequence whose residual swing stays within a limit "
      "over an uncertainty box, checked on the full nonlinear model",
      design_command);
  add_config_options(cmd, a->config);
  cmd->add_option("--uncertainty", a->uncertainty,
                  "Uncertain plant parameter, crane.KEY=±WIDTH or crane.KEY=±PERCENT% (+- also "
                  "works), e.g. crane.rope_length=±5% (repeatable, 1 to 4 keys)")
      ->required()
      ->type_name("SPEC");
  cmd->add_option("--max-residual", a->max_residual,
                  "Limit on theta1's residual swing anywhere in the box [deg]")
      ->capture_default_str();
  cmd->add_option("--write", a->write,
                  "Save the config with the designed sequence (shaper.type custom) to this file")
      ->type_name("OUT.json");
  cmd->add_option("--threads", a->threads, "Simulation threads (0 = all cores)")
      ->capture_default_str();
}

}  // namespace dualcrane::cli
