// SPDX-License-Identifier: GPL-3.0-or-later
#include <charconv>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>

#include "common.hpp"
#include "dualcrane/identify.hpp"
#include "dualcrane/messages.hpp"
#include "dualcrane/periods.hpp"
#include "dualcrane/run_record.hpp"
#include "identify_json.hpp"

namespace dualcrane::cli {
namespace {

struct IdentifyArgs {
  std::string log;
  std::string config;
  std::string window;
  bool json = false;
};

// The one refusal of a --window that is not START:END (its shape or either bound).
[[noreturn]] void bad_window(const std::string& window) {
  throw InputError("--window", not_allowed_text("--window", window, "is not START:END",
                                                "seconds of the log's t_s, either may be "
                                                "left out: 20:80, 20:, :80"));
}

// One bound of --window; empty = automatic.
std::optional<double> window_bound(const std::string& text, const std::string& whole) {
  if (text.empty()) return std::nullopt;
  double v = 0;
  const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
  if (r.ec != std::errc() || r.ptr != text.data() + text.size() || !std::isfinite(v)) {
    bad_window(whole);
  }
  return v;
}

void parse_window(const std::string& s, IdentifyOptions& o) {
  if (s.empty()) return;
  const auto colon = s.find(':');
  if (colon == std::string::npos || s.find(':', colon + 1) != std::string::npos) {
    bad_window(s);
  }
  if (const auto a = window_bound(s.substr(0, colon), s)) o.window_start_s = *a;
  if (const auto b = window_bound(s.substr(colon + 1), s)) o.window_end_s = *b;
}

void identify_command(const IdentifyArgs& a, Context& ctx) {
  IdentifyOptions o;
  o.window_field = "--window";
  parse_window(a.window, o);
  // The config is read first: a bad config is refused before the log is analysed.
  std::optional<Config> config;
  if (!a.config.empty()) config = load_config(a.config);
  const RunRecord rec = read_run_record(a.log, "LOG");
  const SwingIdentification id = identify_swing(rec, o, "LOG");

  double rope = NAN, config_period = NAN;
  if (config) {
    rope = rope_length_for_period(config->crane, id.natural_period_s);
    config_period = compute_periods(config->crane).linearized_s;
  }
  for (const std::string& w : id.warnings) std::cerr << "dualcrane: warning: " << w << "\n";

  if (a.json) {
    nlohmann::json j = identification_json(id);
    if (config) j["rope_length_m"] = rope;
    print_json(j);
  } else {
    print_identification(id);
    if (config) {
      std::printf(
          "rope length   %9.3f m gives this period (config: %.3f m, linearised period "
          "%.4f s; measured %+.2f %%)\n",
          rope, config->crane.rope_length, config_period,
          100.0 * (id.natural_period_s / config_period - 1.0));
    }
  }
  ctx.exit_code = kOk;
}

}  // namespace

void add_identify_command(CLI::App& app, Context& ctx) {
  const auto [cmd, a] = add_command(
      app, ctx, "identify",
      "Swing period and damping from a run log's measured angle (theta1_meas_deg): a damped-cosine "
      "fit of the free swing after the move, cross-checked by zero crossings",
      identify_command);
  cmd->add_option("LOG", a->log, "Run log CSV (dualcrane run --log) with theta1_meas_deg")
      ->required();
  cmd->add_option("--config", a->config,
                  "Config file: also report the rope length whose linearised period matches");
  cmd->add_option("--window", a->window,
                  "Analysed time span of t_s [s]; default: from the trolleys' stop to the end")
      ->type_name("START:END");
  cmd->add_flag("--json", a->json, "Print one JSON object on stdout");
}

}  // namespace dualcrane::cli
