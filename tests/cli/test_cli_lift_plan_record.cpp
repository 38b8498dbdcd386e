// SPDX-License-Identifier: GPL-3.0-or-later
// lift-plan --record: a commissioning record (data/commissioning-record.json, written by
// `calibrate --verify --record-out` on drivesim with 10.7 m ropes, its plot thinned) printed in
// the plan in both languages and given whole under "record" in --json; a bad record is exit 2
// naming its field, and no plan is written.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_runner.hpp"

using clitest::contains;
using clitest::preset;
using clitest::run_cli;
using nlohmann::json;

namespace {

const std::string kCommissioningRecordFile =
    std::string(DUALCRANE_CLI_DATA_DIR) + "/commissioning-record.json";

std::string record_pdf_text(const std::string& pdf) {
  const std::string txt = pdf + ".txt";
  const std::string cmd = "pdftotext -layout '" + pdf + "' '" + txt + "'";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd << " (poppler-utils installed?)";
  return clitest::read_file(txt);
}

std::string fixed4(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.4f", v);
  return buf;
}

TEST(LiftPlanRecord, ThePlanPrintsTheRecordAndItsJsonHoldsIt) {
  const json rec = json::parse(clitest::read_file(kCommissioningRecordFile));
  const double period = rec.at("fit").at("period_s").get<double>();
  const json& v = rec.at("verification");
  for (const char* lang : {"en", "zh_CN"}) {
    const std::string pdf = clitest::temp_path(std::string("plan-record-") + lang + ".pdf");
    const auto r = run_cli({"lift-plan", preset("paper-simulation.json"), "--set",
                            "crane.rated_loads=[8000,8000]", "--record", kCommissioningRecordFile,
                            "--out", pdf, "--language", lang, "--json"});
    ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
    const json j = json::parse(r.out);
    EXPECT_EQ(j.at("record"), rec) << "the record's numbers as its file holds them";
    const std::string text = record_pdf_text(pdf);
    EXPECT_TRUE(contains(text, std::string(lang) == "en" ? "Commissioning record" : "调试记录"))
        << text;
    EXPECT_TRUE(contains(text, fixed4(period))) << text;
    EXPECT_TRUE(contains(text, fixed4(v.at("before").at("residual_deg").get<double>()))) << text;
    EXPECT_TRUE(contains(text, fixed4(v.at("after").at("residual_deg").get<double>()))) << text;
  }
  // Without --record there is no section and "record" is null.
  const std::string pdf = clitest::temp_path("plan-no-record.pdf");
  const auto r = run_cli({"lift-plan", preset("paper-simulation.json"), "--set",
                          "crane.rated_loads=[8000,8000]", "--out", pdf, "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(json::parse(r.out).at("record").is_null());
  EXPECT_FALSE(contains(record_pdf_text(pdf), "Commissioning record"));
}

// The studio's commissioning mode logs each limit changed (old, new, time) into the record:
// the plan prints them, in both languages, and its --json holds them as the file does.
TEST(LiftPlanRecord, TheLimitsChangedInCommissioningModeArePrinted) {
  json rec = json::parse(clitest::read_file(kCommissioningRecordFile));
  rec["settings_changed"] = json::array({{{"field", "drives[1].limits.travel_max_m"},
                                          {"unit", "m"},
                                          {"old", 26.0},
                                          {"new", 24.5},
                                          {"time", "2026-12-24T16:23:38Z"}},
                                         {{"field", "crane.rated_loads.0"},
                                          {"unit", "N"},
                                          {"old", nullptr},
                                          {"new", 6876.0},
                                          {"time", "2026-12-24T16:24:01Z"}}});
  const std::string file = clitest::temp_path("record-with-changes.json");
  clitest::write_file(file, rec.dump(2));
  for (const char* lang : {"en", "zh_CN"}) {
    const std::string pdf = clitest::temp_path(std::string("plan-changes-") + lang + ".pdf");
    const auto r = run_cli({"lift-plan", preset("paper-simulation.json"), "--set",
                            "crane.rated_loads=[8000,8000]", "--record", file, "--out", pdf,
                            "--language", lang, "--json"});
    ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
    EXPECT_EQ(json::parse(r.out).at("record").at("settings_changed"), rec["settings_changed"]);
    const std::string text = record_pdf_text(pdf);
    EXPECT_TRUE(contains(text, std::string(lang) == "en" ? "Limits changed in commissioning mode"
                                                         : "调试模式中更改的限值"))
        << text;
    EXPECT_TRUE(contains(text, "drives[1].limits.travel_max_m")) << text;
    EXPECT_TRUE(contains(text, "2026-12-24T16:23:38Z")) << text;
    EXPECT_TRUE(contains(text, "24.5")) << text;
    EXPECT_TRUE(contains(text, "6876")) << text;
  }
}

TEST(LiftPlanRecord, ABadRecordIsRefusedNamingItsFieldAndNoPlanIsWritten) {
  json rec = json::parse(clitest::read_file(kCommissioningRecordFile));
  rec["fit"]["damping"] = 1.5;
  const std::string bad = clitest::temp_path("bad-record.json");
  clitest::write_file(bad, rec.dump(2));
  const std::string pdf = clitest::temp_path("plan-bad-record.pdf");
  const auto r = run_cli({"lift-plan", preset("paper-simulation.json"), "--set",
                          "crane.rated_loads=[8000,8000]", "--record", bad, "--out", pdf});
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_TRUE(contains(r.err, "fit.damping = 1.5 is out of range (allowed: -1 < value < 1)"))
      << r.err;
  EXPECT_FALSE(std::filesystem::exists(pdf));
}

}  // namespace
