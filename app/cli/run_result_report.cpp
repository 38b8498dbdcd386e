// SPDX-License-Identifier: GPL-3.0-or-later
#include "run_result_report.hpp"

#include <cstdio>
#include <exception>
#include <string>

#include "common.hpp"
#include "dualcrane/drivers/plan_result.hpp"
#include "dualcrane/hook_loads.hpp"
#include "dualcrane/messages.hpp"

namespace dualcrane::cli {
namespace {

std::string deg_text(const std::optional<double>& v) {
  return v ? figure_text(*v, 3) + " deg" : std::string("-");
}

std::string kn_text(const std::optional<double>& v) {
  if (!v) return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f kN", *v * 1e-3);
  return buf;
}

template <class F>
std::optional<double> result_field(const std::optional<RunResult>& r, F f) {
  return r ? f(*r) : std::nullopt;
}

}  // namespace

std::optional<RunResult> predicted_result(const drivers::DrivesConfig& drives,
                                          const std::optional<drivers::MotionPlan>& plan) {
  if (!plan) return std::nullopt;
  try {
    return drivers::predict_plan_result(drives, *plan);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dualcrane run: no predicted result: %s\n", e.what());
    return std::nullopt;
  }
}

nlohmann::json result_json(const std::optional<RunResult>& r) {
  if (!r) return nullptr;
  auto hooks = nlohmann::json::array();
  for (std::size_t i = 0; i < 2; ++i) {
    const auto& peak = r->hook_peak_n[i];
    const auto& limit = r->hook_limit_n[i];
    hooks.push_back({{"peak_n", opt_json(peak)},
                     {"limit_n", opt_json(limit)},
                     {"utilisation", opt_json(hook_utilisation(peak, limit))}});
  }
  return {{"peak_swing_deg", opt_json(r->peak_swing_deg)},
          {"residual_swing_deg", opt_json(r->residual_swing_deg)},
          {"residual_sigma_deg", r->residual_sigma_deg},
          {"fitted_period_s", r->fitted_period_s},
          {"hold_s", r->hold_s},
          {"motion_end_s", r->motion_end_s},
          {"hook_loads", hooks}};
}

void print_result(const std::optional<RunResult>& predicted,
                  const std::optional<RunResult>& measured) {
  if (!predicted && !measured) return;
  const auto peak = [](const RunResult& r) { return r.peak_swing_deg; };
  const auto res = [](const RunResult& r) { return r.residual_swing_deg; };
  std::printf("result            predicted    measured\n");
  std::printf("  peak swing      %-12s %s\n", deg_text(result_field(predicted, peak)).c_str(),
              deg_text(result_field(measured, peak)).c_str());
  std::printf("  residual swing  %-12s %s", deg_text(result_field(predicted, res)).c_str(),
              deg_text(result_field(measured, res)).c_str());
  if (measured && measured->residual_swing_deg) {
    std::printf(" (fitted over %s s after the motion, +- %s deg)",
                figure_text(measured->hold_s, 3).c_str(),
                figure_text(measured->residual_sigma_deg, 2).c_str());
  } else if (measured) {
    std::printf(" (no hold of half a swing period after the motion: --hold)");
  }
  std::printf("\n");
  for (std::size_t i = 0; i < 2; ++i) {
    const auto hook = [i](const RunResult& r) { return r.hook_peak_n[i]; };
    const auto lim = [i](const RunResult& r) { return r.hook_limit_n[i]; };
    const auto limit =
        result_field(predicted, lim) ? result_field(predicted, lim) : result_field(measured, lim);
    std::printf("  hook load %zu     %-12s %s", i + 1,
                kn_text(result_field(predicted, hook)).c_str(),
                kn_text(result_field(measured, hook)).c_str());
    if (limit) std::printf(" (limit %s)", kn_text(limit).c_str());
    std::printf("\n");
  }
}

}  // namespace dualcrane::cli
