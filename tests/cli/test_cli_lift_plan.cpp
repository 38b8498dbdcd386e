// SPDX-License-Identifier: GPL-3.0-or-later
// `dualcrane lift-plan` through the executable: the PDF read back with pdftotext (poppler-utils)
// holds each crane's share, peak, utilisation and verdict exactly as --json gives them, in
// English and in Chinese; bad input is exit 2 and leaves no PDF.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "cli_runner.hpp"

using clitest::contains;
using clitest::preset;
using clitest::run_cli;
using nlohmann::json;

namespace {

const char* kRated = "crane.rated_loads=[6876,6876]";

// The PDF's text, its layout kept (a table row stays one line).
std::string pdf_text(const std::string& pdf) {
  const std::string txt = pdf + ".txt";
  const std::string cmd = "pdftotext -layout '" + pdf + "' '" + txt + "'";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd << " (poppler-utils installed?)";
  return clitest::read_file(txt);
}

// The figures on the table row that starts with `label`: "5.00 kN"-style loads when `unit` is
// "kN", else plain numbers; the first such row with two of them (one per crane).
std::vector<std::string> row_figures(const std::string& text, const std::string& label,
                                     const std::string& unit) {
  const std::regex figure(unit.empty() ? R"((^|\s)(\d+\.\d+)(?=\s|$))" : R"((^|\s)(\d+\.\d\d) kN)");
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    const auto start = line.find_first_not_of(' ');
    if (start == std::string::npos || line.compare(start, label.size(), label) != 0) continue;
    std::vector<std::string> out;
    const std::string rest = line.substr(start + label.size());
    for (std::sregex_iterator it(rest.begin(), rest.end(), figure), end; it != end; ++it)
      out.push_back((*it)[2]);
    if (out.size() == 2) return out;
  }
  return {};
}

// The words on the row that starts with `label`, after it.
std::vector<std::string> row_words(const std::string& text, const std::string& label) {
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    const auto start = line.find_first_not_of(' ');
    if (start == std::string::npos || line.compare(start, label.size(), label) != 0) continue;
    std::istringstream words(line.substr(start + label.size()));
    std::vector<std::string> out;
    for (std::string w; words >> w;) out.push_back(w);
    if (out.size() == 2) return out;
  }
  return {};
}

std::string kn(double newton) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.2f", newton * 1e-3);
  return buf;
}
std::string fixed3(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.3f", v);
  return buf;
}

struct Labels {
  std::string language, share, peak, utilisation, verdict, pass, fail;
};
const Labels kEnglish{"en",      "Static share", "Dynamic peak", "Utilisation",
                      "Verdict", "PASS",         "FAIL"};
const Labels kChinese{"zh_CN", "静态分担", "动态峰值", "利用率", "结论", "合格", "不合格"};

void expect_plan_matches_json(const Labels& l) {
  const std::string pdf = clitest::temp_path("plan-" + l.language + ".pdf");
  const auto r = run_cli({"lift-plan", preset("paper-simulation.json"), "--set", kRated, "--out",
                          pdf, "--language", l.language, "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  ASSERT_EQ(j["cranes"].size(), 2u);
  const std::string text = pdf_text(pdf);
  std::vector<std::string> share, peak, util, verdict;
  for (const json& c : j["cranes"]) {
    EXPECT_DOUBLE_EQ(c["rated_load_n"].get<double>(), 6876.0);
    EXPECT_DOUBLE_EQ(c["utilisation"].get<double>(),
                     c["dynamic_peak_n"].get<double>() / (6876.0 * c["derating"].get<double>()));
    share.push_back(kn(c["static_share_n"].get<double>()));
    peak.push_back(kn(c["dynamic_peak_n"].get<double>()));
    util.push_back(fixed3(c["utilisation"].get<double>()));
    verdict.push_back(c["verdict"].get<std::string>() == "PASS" ? l.pass : l.fail);
  }
  EXPECT_EQ(row_figures(text, l.share, "kN"), share) << text;
  EXPECT_EQ(row_figures(text, l.peak, "kN"), peak) << text;
  EXPECT_EQ(row_figures(text, l.utilisation, ""), util) << text;
  EXPECT_EQ(row_words(text, l.verdict), verdict) << text;
  // The identity: the date and the config's hash in full.
  EXPECT_EQ(j["config_sha256"].get<std::string>().size(), 64u);
  EXPECT_TRUE(contains(text, j["config_sha256"].get<std::string>())) << text;
  EXPECT_TRUE(contains(text, j["date"].get<std::string>())) << text;
  EXPECT_TRUE(contains(text, j["software_version"].get<std::string>())) << text;
}

TEST(CliLiftPlan, EnglishPdfHoldsTheJsonFigures) {
  expect_plan_matches_json(kEnglish);
}

TEST(CliLiftPlan, ChinesePdfHoldsTheJsonFigures) {
  expect_plan_matches_json(kChinese);
}

TEST(CliLiftPlan, JsonHasEveryPartOfThePlan) {
  const std::string pdf = clitest::temp_path("plan-parts.pdf");
  const std::string drives = std::string(DUALCRANE_PRESETS_DIR) + "/../drives/sim.json";
  const auto r =
      run_cli({"lift-plan", preset("paper-simulation.json"), "--set", kRated, "--out", pdf,
               "--margin-rule", "share", "--share-margin", "0.25", "--drives", drives, "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  for (const char* k :
       {"software_version", "git_commit", "date", "time", "config_sha256", "lift", "move", "shaper",
        "predicted", "slack_rope", "margin_rule", "robustness", "cranes", "verdict", "drives"})
    EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_EQ(j["margin_rule"]["rule"], "share");
  EXPECT_DOUBLE_EQ(j["margin_rule"]["share_margin"].get<double>(), 0.25);
  const json& c = j["cranes"][0];
  EXPECT_DOUBLE_EQ(c["required_rating_n"].get<double>(), 1.25 * c["dynamic_peak_n"].get<double>());
  EXPECT_EQ(j["shaper"]["type"], "zvd");
  EXPECT_EQ(j["shaper"]["times_s"].size(), 3u);
  EXPECT_EQ(j["drives"]["file"], "sim.json");
  EXPECT_EQ(j["drives"]["drives"].size(), 2u);
  const std::string text = pdf_text(pdf);
  EXPECT_TRUE(contains(text, j["drives"]["sha256"].get<std::string>())) << text;
  EXPECT_TRUE(contains(text, "(1 + 0.25)")) << text;  // the rule
  EXPECT_EQ(j["robustness"]["theta1_res_deg"].size(), 81u);
  EXPECT_GE(j["robustness"]["worst_theta1_res_deg"].get<double>(),
            j["predicted"]["theta1_res_deg"].get<double>());
  EXPECT_TRUE(std::regex_match(j["date"].get<std::string>(), std::regex(R"(\d{4}-\d\d-\d\d)")));
}

// Each refusal: exit 2, a sentence naming what was wrong, and no PDF.
TEST(CliLiftPlan, BadInputIsExitTwoAndNoPdf) {
  struct Case {
    std::vector<std::string> args;
    std::string named;
  };
  const std::string cfg = preset("paper-simulation.json");
  const std::vector<Case> cases{
      {{"/nonexistent/plan.json", "--set", kRated}, "/nonexistent/plan.json"},
      {{cfg, "--set", kRated, "--language", "fr"}, "--language"},
      {{cfg}, "crane.rated_loads"},
      {{cfg, "--set", kRated, "--margin-rule", "share", "--share-margin", "1.5"},
       "margin_rule.share_margin"},
      {{cfg, "--set", kRated, "--margin-rule", "20%"}, "margin_rule"},
      {{cfg, "--set", kRated, "--share-margin", "0.3"}, "--share-margin"},
      {{cfg, "--set", kRated, "--drives", "/nonexistent/drives.json"}, "/nonexistent/drives.json"},
      {{cfg, "--set", kRated, "--rope-uncertainty", "0"}, "uncertainty.rope_fraction"},
  };
  for (const Case& c : cases) {
    const std::string pdf = clitest::temp_path("refused.pdf");
    std::vector<std::string> args{"lift-plan"};
    args.insert(args.end(), c.args.begin(), c.args.end());
    args.insert(args.end(), {"--out", pdf});
    const auto r = run_cli(args);
    EXPECT_EQ(r.exit_code, 2) << c.named << ": " << r.err;
    EXPECT_TRUE(contains(r.err, c.named)) << r.err;
    EXPECT_FALSE(std::filesystem::exists(pdf)) << c.named;
  }
}

}  // namespace
