// SPDX-License-Identifier: GPL-3.0-or-later
#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>

#include "common.hpp"
#include "dualcrane/messages.hpp"
#include "dualcrane/params.hpp"
#include "dualcrane/shaper.hpp"
#include "dualcrane/shaper_registry.hpp"

namespace dualcrane::cli {
namespace {

struct ShaperArgs {
  std::string type;
  double period = 0;
  double damping = 0;
  double vtol = 0.05;
  std::vector<double> times, amplitudes;  // --type custom
  bool json = false;
};

// "zv, zvd, ..., unshaped, or custom with --times and --amplitudes": the classical shapers
// first, as they are what --period is for.
std::string type_help() {
  std::string text;
  for (const auto& info : kShaperRegistry)
    if (info.classical) text += std::string(info.key) + ", ";
  return text + to_string(ShaperType::Unshaped) + ", or " + to_string(ShaperType::Custom) +
         " with --times and --amplitudes";
}

// A custom sequence is checked where config files are (custom_shaper), under the flags' names.
Shaper custom_from_flags(const ShaperArgs& a) {
  try {
    return custom_shaper(a.times, a.amplitudes);
  } catch (const InputError& e) {
    const std::string flag = e.field() == "shaper.times" ? "--times" : "--amplitudes";
    throw InputError(flag, flag + ": " + e.what());
  }
}

}  // namespace

void add_shaper_command(CLI::App& app, Context& ctx) {
  auto a = std::make_shared<ShaperArgs>();
  auto* cmd = app.add_subcommand("shaper", "Design an input shaper: impulse times and amplitudes");
  cmd->add_option("--type", a->type, type_help())->required();
  auto* times_opt =
      cmd->add_option("--times", a->times,
                      "--type custom: impulse times from 0, ascending [s], e.g. 0,1.7,3.4")
          ->delimiter(',')
          ->type_name("T0,T1,...");
  auto* amps_opt = cmd->add_option("--amplitudes", a->amplitudes,
                                   "--type custom: impulse amplitudes, positive, summing to 1")
                       ->delimiter(',')
                       ->type_name("A0,A1,...");
  times_opt->needs(amps_opt);
  amps_opt->needs(times_opt);
  cmd->add_option("--period", a->period, "Oscillation period the shaper is designed for [s]")
      ->required();
  cmd->add_option("--damping", a->damping, "Damping ratio zeta, 0 <= zeta < 1")
      ->capture_default_str();
  cmd->add_option("--vtol", a->vtol,
                  "Tolerable vibration (EI shapers; also the level insensitivity is measured at)")
      ->capture_default_str();
  cmd->add_flag("--json", a->json, "Print one JSON object on stdout");
  cmd->callback([a, &ctx] {
    const ShaperType type = shaper_type_from_string(a->type);
    if (type == ShaperType::Custom && !(std::isfinite(a->period) && a->period > 0))
      throw InputError("--period", out_of_range_text("--period", a->period, "s", "> 0 s"));
    if (type != ShaperType::Custom && !a->times.empty())
      throw InputError("--times", "--times and --amplitudes are for --type custom only");
    const Shaper s = type == ShaperType::Custom
                         ? custom_from_flags(*a)
                         : design_shaper(type, a->period, ShaperOptions{a->damping, a->vtol});
    const double omega = 2.0 * std::numbers::pi / a->period;
    const double ins = insensitivity(s, omega, a->damping, a->vtol);
    if (a->json) {
      nlohmann::json times = nlohmann::json::array(), amps = nlohmann::json::array();
      for (const auto& imp : s.impulses) {
        times.push_back(imp.time);
        amps.push_back(imp.amplitude);
      }
      print_json({{"type", to_string(type)},
                  {"times_s", times},
                  {"amplitudes", amps},
                  {"duration_s", s.duration()},
                  {"insensitivity", ins},
                  {"insensitivity_vtol", a->vtol},
                  {"residual_at_design", residual_vibration(s, omega, a->damping)}});
    } else {
      if (type == ShaperType::Custom)
        std::printf("custom shaper, analysed at T = %.4f s, zeta = %.3f\n", a->period, a->damping);
      else
        std::printf("%s shaper for T = %.4f s, zeta = %.3f\n", to_string(type), a->period,
                    a->damping);
      std::printf("  %-4s %12s %12s\n", "i", "time [s]", "amplitude");
      int i = 1;
      for (const auto& imp : s.impulses)
        std::printf("  %-4d %12.5f %12.6f\n", i++, imp.time, imp.amplitude);
      std::printf("duration (added delay) %.4f s\n", s.duration());
      std::printf("insensitivity I(%.3g)  %.4f (width of omega/omega_d band with V <= %.3g)\n",
                  a->vtol, ins, a->vtol);
    }
    ctx.exit_code = kOk;
  });
}

}  // namespace dualcrane::cli
