// SPDX-License-Identifier: GPL-3.0-or-later
// The commissioning record: made from an identification of a known swing, written as JSON and
// read back equal; a bad file is refused naming the field, its value and the range.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "core_support.hpp"
#include "dualcrane/commissioning_record.hpp"
#include "dualcrane/periods.hpp"
#include "dualcrane/sha256.hpp"

namespace dualcrane {
namespace {

using testing::error_of;

// A free swing of the crane `p` hanging from 10.7 m ropes: the period the model gives, damping
// 0.01, 1.2 deg, no noise.
RunRecord swing_of(CraneParams p, double rope_m) {
  p.rope_length = rope_m;
  const double wn = 2 * std::numbers::pi / compute_periods(p).linearized_s;
  const double zeta = 0.01, wd = wn * std::sqrt(1 - zeta * zeta);
  RunRecord r;
  for (int i = 0; i < 2000; ++i) {
    const double t = 0.02 * i;
    r.t_s.push_back(t);
    r.theta1_deg.push_back(11 + 1.2 * std::exp(-zeta * wn * t) * std::cos(wd * t + 0.3));
  }
  return r;
}

CommissioningRecord sample_record() {
  const Config c = testing::paper();
  const RunRecord rec = swing_of(c.crane, 10.7);
  CommissioningRecord r;
  stamp_now(r.identity);
  r.identity.software_version = "0.1.0";
  r.identity.git_commit = "abc+dirty";
  r.identity.config = {"config.json", sha256_hex("config")};
  r.identity.drives = {"drives.json", sha256_hex("drives")};
  r.identity.crane_name = "Bay 3 tandem";
  r.test_move = {3.5, 1.8, 1.2, 30, "/tmp/cal.csv"};
  r.fit = record_fit(identify_swing(rec.t_s, rec.theta1_deg), rec, c.crane);
  Config w = c;
  w.design = c.crane;
  w.design->rope_length = r.fit.rope_length_m;
  w.shaper.type = ShaperType::ZV;
  w.shaper.damping = r.fit.damping;
  r.ranking.period_s = r.fit.natural_period_s;
  r.ranking.period_lo_s = r.fit.natural_period_s - 0.01;
  r.ranking.period_hi_s = r.fit.natural_period_s + 0.01;
  r.ranking.threshold_deg = 0.1;
  r.ranking.shapers = {{"unshaped", true, "", 0.9, 0.95, 0},
                       {"zv", true, "", 0.01, 0.05, 2.1},
                       {"ei3", false, "could not be designed", 0, 0, 0}};
  r.ranking.recommended = "zv";
  r.ranking.within_threshold = true;
  r.ranking.recommendation = "zv: the shortest delay within 0.1 deg";
  r.applied = applied_changes(c, w);
  r.written = "calibrated.json";
  r.verification = RecordVerification{2.0,
                                      20,
                                      {"zvd", 0.84, 0.001, 1.9, "/tmp/before.csv"},
                                      {"zv", 0.0087, 0.0005, 1.8, "/tmp/after.csv"}};
  r.settings_changed = {{"drives[0].limits.max_speed_m_s", "m/s", 1.0, 0.8, "2026-12-24T09:40:00Z"},
                        {"crane.rated_loads.1", "N", std::nullopt, 6876, "2026-12-24T09:41:30Z"}};
  return r;
}

TEST(Sha256, KnownVectors) {
  EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(sha256_hex(std::string(1000, 'a')),
            "41edece42d63e8d9bf515a9ba6932e1c20cbc9f5a5d134645adb5db1b9737ea3");
}

TEST(CommissioningRecord, FitGivesTheRopeLengthOfTheSwingWithItsUncertainty) {
  const CommissioningRecord r = sample_record();
  EXPECT_NEAR(r.fit.rope_length_m, 10.7, 0.01);
  EXPECT_GE(r.fit.rope_length_sigma_m, 0);
  EXPECT_LT(r.fit.rope_length_sigma_m, 0.05);
  EXPECT_NEAR(r.fit.damping, 0.01, 1e-3);
  EXPECT_EQ(r.fit.config_rope_length_m, 10);
  ASSERT_FALSE(r.fit.t_s.empty());
  EXPECT_LE(r.fit.t_s.size(), kMaxRecordPlotSamples);
  for (std::size_t i = 0; i < r.fit.t_s.size(); ++i)
    EXPECT_NEAR(r.fit.measured_deg[i], r.fit.fitted_deg[i], 1e-3);
}

TEST(CommissioningRecord, AppliedListsTheDesignAndShaperValuesThatChanged) {
  const CommissioningRecord r = sample_record();
  ASSERT_EQ(r.applied.size(), 3u);
  EXPECT_EQ(r.applied[0].field, "design.rope_length");
  EXPECT_EQ(r.applied[0].unit, "m");
  EXPECT_EQ(*r.applied[0].old_number, 10);
  EXPECT_EQ(*r.applied[0].new_number, r.fit.rope_length_m);
  EXPECT_EQ(r.applied[1].field, "shaper.type");
  EXPECT_EQ(r.applied[1].old_text, "zvd");
  EXPECT_EQ(r.applied[1].new_text, "zv");
  EXPECT_EQ(r.applied[2].field, "shaper.damping");
  EXPECT_EQ(*r.applied[2].new_number, r.fit.damping);
}

TEST(CommissioningRecord, JsonRoundTrips) {
  const CommissioningRecord r = sample_record();
  EXPECT_TRUE(validate(r).empty()) << validate(r).front().message;
  const std::string text = to_json_text(r);
  const CommissioningRecord back = parse_commissioning_record(text, "rec.json");
  EXPECT_EQ(to_json_text(back), text);
  EXPECT_EQ(back.identity.crane_name, "Bay 3 tandem");
  EXPECT_EQ(back.fit.t_s, r.fit.t_s);
  EXPECT_EQ(back.fit.fitted_deg, r.fit.fitted_deg);
  ASSERT_TRUE(back.verification);
  EXPECT_EQ(*back.verification->before.residual_deg, 0.84);
  EXPECT_EQ(*back.verification->after.residual_deg, 0.0087);
  EXPECT_EQ(back.ranking.shapers[2].error, "could not be designed");
  EXPECT_EQ(back.settings_changed, r.settings_changed);
  // Without verification and without a recommendation.
  CommissioningRecord bare = r;
  bare.verification.reset();
  bare.ranking.recommended.clear();
  bare.written.clear();
  const CommissioningRecord b = parse_commissioning_record(to_json_text(bare));
  EXPECT_FALSE(b.verification);
  EXPECT_TRUE(b.ranking.recommended.empty());
  EXPECT_TRUE(b.written.empty());
  // A record made without commissioning mode has no "settings_changed" and reads back so.
  bare.settings_changed.clear();
  const std::string no_changes = to_json_text(bare);
  EXPECT_EQ(no_changes.find("settings_changed"), std::string::npos);
  EXPECT_TRUE(parse_commissioning_record(no_changes).settings_changed.empty());
}

// `text` with the first `from` replaced by `to`.
std::string edited(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? text : text.replace(at, from.size(), to);
}

TEST(CommissioningRecord, ABadFileIsRefusedNamingTheFieldValueAndRange) {
  const std::string text = to_json_text(sample_record());
  const auto refused = [](const std::string& t) {
    return error_of([&] { parse_commissioning_record(t, "rec.json"); });
  };
  auto e = refused(edited(text, "\"threshold_deg\": 0.1", "\"threshold_deg\": 20"));
  EXPECT_EQ(e.field, "ranking.threshold_deg");
  EXPECT_NE(e.message.find("ranking.threshold_deg = 20 deg is out of range"), std::string::npos)
      << e.message;
  EXPECT_NE(e.message.find("0 < value <= 10 deg"), std::string::npos) << e.message;
  e = refused(edited(text, "\"residual_sigma_deg\": 0.001", "\"residual_sigma_deg\": -1"));
  EXPECT_EQ(e.field, "verification.before.residual_sigma_deg");
  e = refused(edited(text, "\"type\": \"zv\"", "\"type\": \"zz\""));
  EXPECT_EQ(e.field, "ranking.shapers.1.type");
  e = refused(edited(text, "\"natural_period_s\"", "\"natural_period\""));
  EXPECT_EQ(e.field, "fit.natural_period_s");
  EXPECT_NE(e.message.find("missing"), std::string::npos);
  e = refused(edited(text, "\"record_s\": 30.0", "\"record_s\": \"30\""));
  EXPECT_EQ(e.field, "test_move.record_s") << e.message;
  EXPECT_NE(e.message.find("must be a number"), std::string::npos) << e.message;
  e = refused(edited(text, "\"record_s\": 30.0", "\"record_s\": 0"));
  EXPECT_EQ(e.field, "test_move.record_s") << e.message;
  e = refused(edited(text, "dualcrane-commissioning-record", "dualcrane-config"));
  EXPECT_EQ(e.field, "format");
  e = refused(edited(text, "\"version\": 1", "\"version\": 2"));
  EXPECT_EQ(e.field, "version");
  e = refused(edited(text, "2026-12-24T09:40:00Z", "2026-12-24 09:40"));
  EXPECT_EQ(e.field, "settings_changed.0.time") << e.message;
  e = refused(edited(text, "\"new\": 0.8", "\"new\": 1.0"));
  EXPECT_EQ(e.field, "settings_changed.0") << e.message;
  e = refused(text.substr(0, text.size() / 2));
  EXPECT_EQ(e.field, "record");
  EXPECT_NE(e.message.find("line"), std::string::npos) << e.message;
}

TEST(CommissioningRecord, SavingIsAtomicAndRefusesAnInvalidRecord) {
  testing::TempDir dir;
  const std::string path = (dir / "rec.json").string();
  CommissioningRecord r = sample_record();
  save_commissioning_record(path, r, {"--record-out", {}});
  EXPECT_EQ(to_json_text(read_commissioning_record(path)), to_json_text(r));
  r.fit.damping = -1e-6;  // an undamped swing's fit may give this: kept as found
  save_commissioning_record(path, r, {"--record-out", {}});
  const std::string good = testing::read_text(path);
  r.fit.damping = 2;
  EXPECT_EQ(error_of([&] {
              save_commissioning_record(path, r, {"--record-out", {}});
            }).field,
            "fit.damping");
  EXPECT_EQ(testing::read_text(path), good) << "the old record was clobbered";
}

}  // namespace
}  // namespace dualcrane
