// SPDX-License-Identifier: GPL-3.0-or-later
#include <algorithm>
#include <cstdio>
#include <memory>
#include <vector>

#include "common.hpp"
#include "dualcrane/hoist_periods.hpp"
#include "dualcrane/periods.hpp"

namespace dualcrane::cli {

namespace {

// The exact linearised period and rest along the hoisting, every 0.5 s from the hoist's start
// to its end (the last point at the end): what a shaper following the ropes follows.
nlohmann::json period_along_hoist(const Config& c) {
  const std::vector<HoistPeriodPoint> points =
      dualcrane::period_along_hoist(c.crane, *c.move.hoist);
  nlohmann::json curve = nlohmann::json::array();
  for (const HoistPeriodPoint& k : points) {
    curve.push_back({{"t_s", k.t_s},
                     {"l1_m", k.l1_m},
                     {"l2_m", k.l2_m},
                     {"linearized_s", k.linearized_s},
                     {"theta1_eq_deg", k.theta1_eq_rad * kDegPerRad}});
  }
  return {{"start_s", points.front().t_s}, {"end_s", points.back().t_s}, {"curve", curve}};
}

void print_period_along_hoist(const Config& c) {
  const nlohmann::json h = period_along_hoist(c);
  const auto& first = h["curve"].front();
  const auto& last = h["curve"].back();
  std::printf(
      "along the hoist (%.2f .. %.2f s): %.4f s at l1 %.3f, l2 %.3f m -> %.4f s at l1 "
      "%.3f, l2 %.3f m (rest theta1 %.3f -> %.3f deg)\n",
      h["start_s"].get<double>(), h["end_s"].get<double>(), first["linearized_s"].get<double>(),
      first["l1_m"].get<double>(), first["l2_m"].get<double>(), last["linearized_s"].get<double>(),
      last["l1_m"].get<double>(), last["l2_m"].get<double>(), first["theta1_eq_deg"].get<double>(),
      last["theta1_eq_deg"].get<double>());
}

}  // namespace

void add_period_command(CLI::App& app, Context& ctx) {
  auto opts = std::make_shared<ConfigOptions>();
  auto* cmd = app.add_subcommand(
      "period",
      "Oscillation periods of the plant: exact linearised model, eq. 16, single pendulum");
  add_config_options(cmd, *opts);
  cmd->callback([opts, &ctx] {
    const Config c = load_with_overrides(*opts);
    const Periods p = compute_periods(c.crane);
    if (opts->json) {
      nlohmann::json j{{"linearized_s", p.linearized_s},
                       {"single_pendulum_s", p.single_pendulum_s},
                       {"theta1_eq_deg", p.theta1_eq_rad * kDegPerRad},
                       {"theta2_eq_deg", p.theta2_eq_rad * kDegPerRad},
                       {"theta3_eq_deg", p.theta3_eq_rad * kDegPerRad},
                       {"formula16_valid", p.formula16_valid}};
      j["formula16_s"] = p.formula16_valid ? nlohmann::json(p.formula16_s) : nlohmann::json();
      if (!p.formula16_note.empty()) j["formula16_note"] = p.formula16_note;
      if (c.move.hoist) j["hoisting"] = period_along_hoist(c);
      print_json(j);
    } else {
      std::printf("equilibrium theta1d      %8.3f deg\n", p.theta1_eq_rad * kDegPerRad);
      if (p.theta3_eq_rad != 0) {  // unequal ropes: the payload rests tilted
        std::printf("equilibrium theta2d      %8.3f deg\n", p.theta2_eq_rad * kDegPerRad);
        std::printf("equilibrium theta3d      %8.3f deg\n", p.theta3_eq_rad * kDegPerRad);
      }
      std::printf("linearized (exact)       %8.4f s\n", p.linearized_s);
      if (p.formula16_valid)
        std::printf("formula16 (paper eq. 16) %8.4f s  (%+.2f %% vs exact)\n", p.formula16_s,
                    100.0 * (p.formula16_s / p.linearized_s - 1.0));
      else
        std::printf("formula16 (paper eq. 16)      n/a\n");
      std::printf("single pendulum          %8.4f s\n", p.single_pendulum_s);
      if (!p.formula16_note.empty()) std::printf("note: %s\n", p.formula16_note.c_str());
      if (c.move.hoist) print_period_along_hoist(c);
    }
    ctx.exit_code = kOk;
  });
}

}  // namespace dualcrane::cli
