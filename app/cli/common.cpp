// SPDX-License-Identifier: GPL-3.0-or-later
#include "common.hpp"

#include <sys/stat.h>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

namespace dualcrane::cli {

void print_json(const nlohmann::json& j) {
  std::cout << j.dump(2) << "\n";
}

void add_config_options(CLI::App* cmd, ConfigOptions& o) {
  cmd->add_option("CONFIG", o.path, "Config file (JSON, SI units); see resources/presets/")
      ->required();
  cmd->add_option("--set", o.sets,
                  "Edit the config before running, dotted path: --set crane.trolley_spacing=4.5 "
                  "(repeatable; design.* creates the design block from the plant)")
      ->type_name("KEY=VALUE");
  cmd->add_flag("--json", o.json, "Print one JSON object on stdout");
}

bool same_file(const std::string& a, const std::string& b) {
  struct stat sa {
  }, sb{};
  const bool ea = ::stat(a.c_str(), &sa) == 0, eb = ::stat(b.c_str(), &sb) == 0;
  if (ea && eb) return sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
  if (ea != eb) return false;  // one exists, the other does not
  std::error_code ec1, ec2;
  const auto ca = std::filesystem::weakly_canonical(std::filesystem::absolute(a), ec1);
  const auto cb = std::filesystem::weakly_canonical(std::filesystem::absolute(b), ec2);
  return !ec1 && !ec2 && ca == cb;
}

void require_different_files(const std::string& field_a, const std::string& a,
                             const std::string& field_b, const std::string& b,
                             const std::string& why) {
  if (a.empty() || b.empty() || !same_file(a, b)) return;
  throw InputError(field_a, field_a + " \"" + a + "\" and " + field_b + " \"" + b +
                                "\" are the same file: " + why + "; give " + field_a +
                                " another path");
}

Config load_with_overrides(const ConfigOptions& o, const Overrides& extra) {
  Overrides all;
  for (const auto& s : o.sets) all.push_back(parse_override(s));
  all.insert(all.end(), extra.begin(), extra.end());
  return load_config(o.path, all);
}

std::string shaper_period_text(const Config& c, double design_period_s, double reference_period_s) {
  const char* model = to_string(c.shaper.period_model);
  char buf[160];
  if (c.shaper.type != ShaperType::Custom)
    std::snprintf(buf, sizeof buf, "designed for T = %.4f s (%s)", design_period_s, model);
  else if (reference_period_s > 0)
    std::snprintf(buf, sizeof buf, "judged against T = %.4f s (%s)", reference_period_s, model);
  else
    std::snprintf(buf, sizeof buf, "no period to judge it against (%s gives none)", model);
  return buf;
}

nlohmann::json opt_json(const std::optional<double>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

nlohmann::json metrics_json(const SimMetrics& m) {
  return {{"theta1_max_deg", m.theta1_max * kDegPerRad},
          {"theta1_res_deg", m.theta1_res * kDegPerRad},
          {"theta3_max_deg", m.theta3_max * kDegPerRad},
          {"theta3_res_deg", m.theta3_res * kDegPerRad},
          {"move_end_s", m.move_end},
          {"rope_tension_min_n", m.tension_min},
          {"rope_tension_max_n", m.tension_max},
          {"slack_rope", m.slack_rope},
          {"constraint_residual_max", m.residual_max}};
}

void write_samples_csv(const std::string& path, const std::vector<SimSample>& samples,
                       const OutputFile& out_file) {
  std::ostringstream out;
  out.precision(10);
  out << "t_s,x1_m,x2_m,v1_mps,v2_mps,a1_mps2,a2_mps2,theta1_rad,theta2_rad,theta3_rad,"
         "theta1_dot_radps,payload_x_m,payload_y_m,tension1_n,tension2_n,force1_n,force2_n,"
         "residual_m,l1_m,l2_m,l1_mps,l2_mps,l1_mps2,l2_mps2\n";
  for (const auto& s : samples) {
    out << s.t << ',' << s.x1 << ',' << s.x2 << ',' << s.v1 << ',' << s.v2 << ',' << s.a1 << ','
        << s.a2 << ',' << s.theta1 << ',' << s.theta2 << ',' << s.theta3 << ',' << s.theta1_dot
        << ',' << s.payload_x << ',' << s.payload_y << ',' << s.tension1 << ',' << s.tension2 << ','
        << s.force1 << ',' << s.force2 << ',' << s.residual << ',' << s.l1 << ',' << s.l2 << ','
        << s.l1_dot << ',' << s.l2_dot << ',' << s.l1_ddot << ',' << s.l2_ddot << '\n';
  }
  write_file_atomically(path, out.str(), out_file);
}

void ProgressBar::update(std::size_t done, std::size_t total) {
  const int percent = total ? static_cast<int>(100 * done / total) : 100;
  if (percent == last_percent_) return;
  last_percent_ = percent;
  constexpr int kWidth = 40;
  const int filled = percent * kWidth / 100;
  std::fprintf(stderr, "\r%s [%.*s%*s] %3d%% (%zu/%zu)", label_.c_str(), filled,
               "########################################", kWidth - filled, "", percent, done,
               total);
  std::fflush(stderr);
}

void ProgressBar::finish() {
  std::fputc('\n', stderr);
  std::fflush(stderr);
}

}  // namespace dualcrane::cli
