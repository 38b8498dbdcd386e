// SPDX-License-Identifier: GPL-3.0-or-later
// The drives file's number tables (drives_fields.hpp) drive the writer, the reader and
// validate() alike: every row is written where its path says, read back, and its range
// refused by both the reader and validate(), under that path.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "dualcrane/drivers/drives_config.hpp"
#include "dualcrane/drivers/drives_fields.hpp"
#include "dualcrane/params.hpp"

using namespace dualcrane::drivers;

namespace {

// A value outside `r`, well clear of either bound.
double outside(const NumberRange& r) {
  return r.hi + std::fabs(r.hi) + 1;
}

// For each row of `table`, in the object `owner(c)` at JSON path `prefix`: the value written
// reads back, and one out of range is refused by validate() and by the reader, naming its path.
// `hoists`: in a config with hoist drives (whose ropes tilt_limit_deg reads), else with rope
// length sensors on both trolleys.
template <class Owner, class Get>
void check_table(std::span<const NumberField<Owner>> table, const std::string& prefix, Get owner,
                 bool hoists = false) {
  ASSERT_FALSE(table.empty());
  for (const NumberField<Owner>& f : table) {
    const std::string path = prefix + f.key;
    SCOPED_TRACE(path);
    DrivesConfig c = default_sim_config();
    if (hoists) add_sim_hoists(c);
    // Rope length sensors on both, which tilt_limit_deg needs.
    for (DriveConfig& d : c.drives) {
      if (hoists) break;
      d.rope_sensor = PositionSensor{};
      d.rope_sensor->field.address = kRopeLengthRegister;
    }
    // An optional number unset by default gets one the cross-checks accept (a jog speed at
    // most the maximum speed).
    if (!f.get(owner(c)))
      f.set(owner(c),
            f.range->lo_inclusive ? f.range->lo : std::min(f.range->hi, f.range->lo + 0.5));
    const double v = *f.get(owner(c));
    DrivesConfig back = parse_drives_config(to_json_text(c));
    ASSERT_TRUE(f.get(owner(back)));
    EXPECT_EQ(*f.get(owner(back)), v);

    f.set(owner(c), outside(*f.range));
    const auto issues = validate(c);
    ASSERT_FALSE(issues.empty());
    EXPECT_EQ(issues.front().field, path);
    try {
      (void)parse_drives_config(to_json_text(c));
      ADD_FAILURE() << "the reader accepted " << path << " = " << outside(*f.range);
    } catch (const dualcrane::InputError& e) {
      EXPECT_EQ(e.field(), path) << e.what();
    }
  }
}

}  // namespace

TEST(DrivesFields, EveryNumberIsWrittenReadAndRangeCheckedUnderItsPath) {
  check_table<DrivesConfig>(fields::kTop, "", [](DrivesConfig& c) -> DrivesConfig& { return c; });
  check_table<DriveConfig>(fields::kDrive, "drives[1].",
                           [](DrivesConfig& c) -> DriveConfig& { return c.drives[1]; });
  check_table<DriveLimits>(fields::kLimits, "drives[1].limits.",
                           [](DrivesConfig& c) -> DriveLimits& { return c.drives[1].limits; });
  check_table<SimDriveParams>(fields::kSim, "drives[1].sim.",
                              [](DrivesConfig& c) -> SimDriveParams& { return c.drives[1].sim; });
  check_table<FaultInjection>(
      fields::kFaults, "drives[1].sim.faults.",
      [](DrivesConfig& c) -> FaultInjection& { return c.drives[1].sim.faults; });
}

// A hoist drive's numbers are the same tables' (issue 23), under its place in the file.
TEST(DrivesFields, AHoistDrivesNumbersAreTheTablesOwnUnderItsPath) {
  check_table<DrivesConfig>(
      fields::kTop, "", [](DrivesConfig& c) -> DrivesConfig& { return c; }, true);
  check_table<DriveConfig>(
      fields::kDrive, "drives[2].", [](DrivesConfig& c) -> DriveConfig& { return c.drive(2); },
      true);
  check_table<DriveLimits>(
      fields::kLimits, "drives[3].limits.",
      [](DrivesConfig& c) -> DriveLimits& { return c.drive(3).limits; }, true);
  check_table<SimDriveParams>(
      fields::kSim, "drives[2].sim.",
      [](DrivesConfig& c) -> SimDriveParams& { return c.drive(2).sim; }, true);
  check_table<RopeMapping>(
      fields::kRopeMapping, "drives[3].rope_length.",
      [](DrivesConfig& c) -> RopeMapping& { return (*c.hoists)[1].rope; }, true);
}

// Commissioning guards the hoists' limits and rope mapping too.
TEST(DrivesFields, LockedChangesNameAHoistsLimitAndRopeOffset) {
  DrivesConfig a = default_sim_config();
  add_sim_hoists(a);
  DrivesConfig b = a;
  b.drive(2).limits.max_speed_m_s = 0.3;
  (*b.hoists)[1].rope.offset_m = 0.25;
  const auto c = locked_setting_changes(a, b);
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[0].field, "drives[2].limits.max_speed_m_s");
  EXPECT_EQ(c[1].field, "drives[3].rope_length.offset_m");
  EXPECT_EQ(c[1].new_value, 0.25);
}

// Hoist drives added or removed are commissioning's: the drives the controller moves change.
TEST(DrivesFields, LockedChangesNameHoistDrivesAddedOrRemoved) {
  const DrivesConfig a = default_sim_config();
  DrivesConfig b = a;
  add_sim_hoists(b);
  const auto added = locked_setting_changes(a, b);
  ASSERT_EQ(added.size(), 1u);
  EXPECT_EQ(added[0].field, "hoists");
  EXPECT_EQ(added[0].old_value, 0.0);
  EXPECT_EQ(added[0].new_value, 2.0);
  const auto removed = locked_setting_changes(b, a);
  ASSERT_EQ(removed.size(), 1u);
  EXPECT_EQ(removed[0].new_value, 0.0);
}

// The rope mapping's sign is commissioning's too, though no row of the number table holds it.
TEST(DrivesFields, LockedChangesNameAHoistsRopeDirection) {
  DrivesConfig a = default_sim_config();
  add_sim_hoists(a);
  DrivesConfig b = a;
  (*b.hoists)[0].rope.direction = -1;
  const auto c = locked_setting_changes(a, b);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].field, "drives[2].rope_length.direction");
  EXPECT_EQ(c[0].old_value, 1.0);
  EXPECT_EQ(c[0].new_value, -1.0);
}

TEST(DrivesFields, TheDrivesTabShowsTheLimitsAndThePairsOwnWithLabels) {
  int per_trolley = 0, pair = 0;
  for (const auto& f : fields::kLimits) {
    if (f.tab == DriveTabPlace::PerTrolley) ++per_trolley;
    if (f.tab != DriveTabPlace::None) {
      EXPECT_NE(f.label, nullptr) << f.key;
    }
  }
  for (const auto& f : fields::kTop) {
    if (f.tab == DriveTabPlace::Pair) ++pair;
    if (f.tab != DriveTabPlace::None) {
      EXPECT_NE(f.label, nullptr) << f.key;
    }
  }
  EXPECT_EQ(per_trolley, 6);  // travel min/max, speed, acceleration, tracking, jog speed
  // spacing error limit, cycle period, swing trip limit, start swing limit, tilt limit
  EXPECT_EQ(pair, 5);
}

// What commissioning mode guards: every drive limit and the pair's limits, not the timings.
TEST(DrivesFields, LockedChangesNameEachLimitChangedWithItsPathUnitOldAndNew) {
  const DrivesConfig a = default_sim_config();
  EXPECT_TRUE(locked_setting_changes(a, a).empty());
  DrivesConfig b = a;
  b.drives[1].limits.travel_max_m = a.drives[1].limits.travel_max_m - 2;
  b.swing_limit_deg = 4.0;                     // a supervision switched on
  b.cycle_period_ms = a.cycle_period_ms + 10;  // a timing, not a limit
  b.drives[0].unit_id = 7;                     // not a limit either
  const auto c = locked_setting_changes(a, b);
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[0].field, "swing_limit_deg");
  EXPECT_EQ(c[0].unit, "deg");
  EXPECT_EQ(c[0].old_value, a.swing_limit_deg);
  EXPECT_EQ(c[0].new_value, 4.0);
  EXPECT_EQ(c[1].field, "drives[1].limits.travel_max_m");
  EXPECT_EQ(c[1].unit, "m");
  EXPECT_EQ(c[1].old_value, a.drives[1].limits.travel_max_m);
  EXPECT_EQ(c[1].new_value, b.drives[1].limits.travel_max_m);
  // Each table row marked is a limit the tab or the file sets; every per-trolley row is one.
  for (const auto& f : fields::kLimits) EXPECT_TRUE(f.commissioning) << f.key;
  for (const auto& f : fields::kTop)
    if (f.tab == DriveTabPlace::Pair) {
      EXPECT_EQ(f.commissioning, std::string(f.key) != "cycle_period_ms") << f.key;
    }
}
