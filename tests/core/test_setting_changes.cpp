// SPDX-License-Identifier: GPL-3.0-or-later
// The commissioning mode's change log: what a rating edit changed, and one entry per edit
// however many steps a spin box took to make it.
#include <gtest/gtest.h>

#include <stdexcept>

#include "dualcrane/params.hpp"
#include "dualcrane/setting_changes.hpp"

namespace dualcrane {
namespace {

// Every row of the rating table reads and writes its own number; a load set on an unrated
// crane rates both (the other at its table default); an unknown key is refused.
TEST(SettingChanges, EachRatingKeyReadsAndWritesItsNumber) {
  CraneRating r;
  EXPECT_EQ(rating_value(r, "tandem_derating"), 0.8);
  EXPECT_FALSE(rating_value(r, "rated_loads.0"));
  set_rating_value(r, "rated_loads.1", 7000);
  ASSERT_TRUE(r.rated_loads);
  EXPECT_EQ((*r.rated_loads)[1], 7000);
  EXPECT_EQ((*r.rated_loads)[0], find_rating_info("rated_loads.0")->default_value);
  double v = 1;
  for (const ParamInfo& info : crane_rating_table()) {
    set_rating_value(r, info.key, v);
    EXPECT_EQ(rating_value(r, info.key), v) << info.key;
    v += 1;
  }
  EXPECT_EQ(r.tandem_derating, 3);  // the table's third row
  EXPECT_FALSE(rating_value(r, "rated_loads.2"));
  EXPECT_THROW(set_rating_value(r, "rated_load", 1), std::invalid_argument);
}

TEST(SettingChanges, RatingChangesNameEachNumberWithItsUnitOldAndNew) {
  CraneRating unrated;
  CraneRating rated;
  rated.rated_loads = std::array<double, 2>{6876, 7000};
  rated.tandem_derating = 0.75;
  const auto c = rating_changes(unrated, rated);
  ASSERT_EQ(c.size(), 3u);
  EXPECT_EQ(c[0].field, "crane.rated_loads.0");
  EXPECT_EQ(c[0].unit, "N");
  EXPECT_FALSE(c[0].old_value);  // unrated before
  EXPECT_EQ(c[0].new_value, 6876);
  EXPECT_EQ(c[1].field, "crane.rated_loads.1");
  EXPECT_EQ(c[2].field, "crane.tandem_derating");
  EXPECT_EQ(c[2].old_value, 0.8);
  EXPECT_EQ(c[2].new_value, 0.75);
  EXPECT_TRUE(rating_changes(rated, rated).empty());
  CraneRating one = rated;
  (*one.rated_loads)[1] = 7100;
  const auto d = rating_changes(rated, one);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].field, "crane.rated_loads.1");
}

SettingChange change(const char* field, double from, double to) {
  return {field, "m/s", from, to, {}};
}

TEST(SettingChanges, StepsOfOneFieldAreOneEditAndAnEditUndoneGoes) {
  std::vector<SettingChange> log;
  note_setting_changes(log, {change("a", 1.0, 0.9)}, "2026-12-24T10:00:00Z");
  note_setting_changes(log, {change("a", 0.9, 0.8)}, "2026-12-24T10:00:01Z");
  ASSERT_EQ(log.size(), 1u);
  EXPECT_EQ(log[0].old_value, 1.0);
  EXPECT_EQ(log[0].new_value, 0.8);
  EXPECT_EQ(log[0].time, "2026-12-24T10:00:01Z");
  // Another field in between: a later change of "a" is its own entry.
  note_setting_changes(log, {change("b", 2.0, 2.5)}, "2026-12-24T10:01:00Z");
  note_setting_changes(log, {change("a", 0.8, 0.7)}, "2026-12-24T10:02:00Z");
  ASSERT_EQ(log.size(), 3u);
  EXPECT_EQ(log[2].old_value, 0.8);
  // Stepped back to where the entry started: nothing changed, the entry goes.
  note_setting_changes(log, {change("a", 0.7, 0.8)}, "2026-12-24T10:02:05Z");
  EXPECT_EQ(log.size(), 2u);
  // Several fields at once (a drives file loaded) are each their own entry.
  note_setting_changes(log, {change("b", 2.5, 3.0), change("c", 1.0, 1.5)}, "2026-12-24T10:03:00Z");
  ASSERT_EQ(log.size(), 4u);
  EXPECT_EQ(log[2].old_value, 2.5);
}

TEST(SettingChanges, TheTimeNowHasTheRecordsShape) {
  const std::string t = setting_change_time_now();
  ASSERT_EQ(t.size(), 20u) << t;
  EXPECT_EQ(t[4], '-');
  EXPECT_EQ(t[10], 'T');
  EXPECT_EQ(t.back(), 'Z');
}

}  // namespace
}  // namespace dualcrane
