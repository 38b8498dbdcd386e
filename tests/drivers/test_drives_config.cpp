// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>

#include "dualcrane/drivers/drives_config.hpp"
#include "dualcrane/params.hpp"

using namespace dualcrane::drivers;
using dualcrane::InputError;

namespace {

const char* kMinimal = R"({ "drives": [ { "transport": "sim" }, { "transport": "sim" } ] })";

// Expects an InputError naming `field`, with every fragment in the message.
void expect_error(const std::string& json, const std::string& field,
                  std::vector<std::string> fragments = {}) {
  try {
    (void)parse_drives_config(json, "test.json");
    FAIL() << "accepted: " << json;
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), field) << e.what();
    for (const auto& f : fragments) {
      EXPECT_NE(std::string(e.what()).find(f), std::string::npos)
          << "'" << f << "' missing in: " << e.what();
    }
  }
}

std::string with_drive0(const std::string& extra) {
  return R"({ "drives": [ { "transport": "sim", )" + extra + R"( }, { "transport": "sim" } ] })";
}

}  // namespace

TEST(DrivesConfig, Defaults) {
  const auto c = parse_drives_config(kMinimal);
  EXPECT_EQ(c.cycle_period_ms, 20);
  EXPECT_EQ(c.missed_reply_cycles, 3);
  EXPECT_EQ(c.drives[0].name, "trolley1");
  EXPECT_EQ(c.drives[1].name, "trolley2");
  EXPECT_EQ(c.drives[0].unit_id, 1);
  EXPECT_EQ(c.drives[1].unit_id, 2);
  EXPECT_EQ(c.drives[0].registers.target_position->address, 2);
  EXPECT_NEAR(c.reply_timeout_s(0), 0.016, 1e-12);  // 80 % of 20 ms
}

TEST(DrivesConfig, TcpAndRtuFields) {
  const auto c = parse_drives_config(R"({ "cycle_period_ms": 50, "drives": [
    { "transport": "tcp", "host": "10.0.0.5", "port": 1502, "unit_id": 7 },
    { "transport": "rtu", "device": "/dev/ttyUSB0", "baud": 115200, "parity": "N",
      "data_bits": 8, "stop_bits": 2, "unit_id": 2 } ] })");
  EXPECT_EQ(c.drives[0].transport, Transport::Tcp);
  EXPECT_EQ(c.drives[0].tcp.host, "10.0.0.5");
  EXPECT_EQ(c.drives[0].tcp.port, 1502);
  EXPECT_EQ(c.drives[0].unit_id, 7);
  EXPECT_EQ(c.drives[1].transport, Transport::Rtu);
  EXPECT_EQ(c.drives[1].serial.device, "/dev/ttyUSB0");
  EXPECT_EQ(c.drives[1].serial.format.baud, 115200u);
  EXPECT_EQ(c.drives[1].serial.format.parity, 'N');
  EXPECT_EQ(c.drives[1].serial.format.stop_bits, 2u);
}

TEST(DrivesConfig, RegisterMapOverridesInHex) {
  const auto c = parse_drives_config(with_drive0(R"("registers": {
      "target_position": { "address": "0x6000", "word_order": "low_first", "scale": 1e-3 },
      "comm_timeout": null }, "fieldbus_loss_stop_in_drive": true)"));
  const auto& m = c.drives[0].registers;
  EXPECT_EQ(m.target_position->address, 0x6000);
  EXPECT_EQ(m.target_position->word_order, WordOrder::LowFirst);
  EXPECT_EQ(m.target_position->width, 32u);  // unchanged keys keep their defaults
  EXPECT_DOUBLE_EQ(m.target_position->scale, 1e-3);
  EXPECT_FALSE(m.comm_timeout);
}

TEST(DrivesConfig, BadValuesNameFieldValueAndRange) {
  expect_error(R"({ "cycle_period_ms": 2, "drives": [ {}, {} ] })", "cycle_period_ms",
               {"cycle_period_ms = 2", "5 <= value <= 100"});
  expect_error(with_drive0(R"("limits": { "max_speed_m_s": -1 })"),
               "drives[0].limits.max_speed_m_s", {"= -1", "0 < value <= 20"});
  expect_error(R"({ "drives": [ { "transport": "can" }, { "transport": "sim" } ] })",
               "drives[0].transport", {"\"can\"", "\"tcp\", \"rtu\" or \"sim\""});
  expect_error(R"({ "drives": [ { "transport": "rtu", "device": "/dev/x", "parity": "X" }, {} ] })",
               "drives[0].parity", {"\"X\""});
  expect_error(R"({ "drives": [ { "transport": "tcp", "port": 70000 }, {} ] })", "drives[0].port",
               {"70000", "1..65535"});
  expect_error(with_drive0(R"("registers": { "target_position": { "width": 24 } })"),
               "drives[0].registers.target_position.width", {"24"});
  expect_error(with_drive0(R"("limits": { "travel_min_m": 5, "travel_max_m": 1 })"),
               "drives[0].limits.travel_max_m", {"travel_min_m = 5"});
  // The jog speed: positive, and never faster than the drive's own speed limit.
  expect_error(with_drive0(R"("limits": { "jog_speed_m_s": 0 })"), "drives[0].limits.jog_speed_m_s",
               {"= 0", "0 < value <= 20"});
  expect_error(with_drive0(R"("limits": { "max_speed_m_s": 1, "jog_speed_m_s": 1.5 })"),
               "drives[0].limits.jog_speed_m_s", {"1.5", "max_speed_m_s = 1 m/s"});
  expect_error(R"({ "cycle_period_ms": 50, "jog_heartbeat_ms": 60, "drives": [ {}, {} ] })",
               "jog_heartbeat_ms", {"60", "2 x cycle_period_ms) = 100 ms"});
  expect_error(R"({ "jog_heartbeat_ms": 5, "drives": [ {}, {} ] })", "jog_heartbeat_ms",
               {"= 5", "10"});
}

TEST(DrivesConfig, JogSpeedDefaultsToTheSpeedLimitAndRoundTrips) {
  auto c =
      parse_drives_config(with_drive0(R"("limits": { "max_speed_m_s": 2, "jog_speed_m_s": 0.4 })"));
  EXPECT_EQ(c.drives[0].limits.jog_speed(), 0.4);
  EXPECT_EQ(c.drives[1].limits.jog_speed(), c.drives[1].limits.max_speed_m_s);
  EXPECT_EQ(c.jog_heartbeat_ms, 500);
  const auto back = parse_drives_config(to_json_text(c));
  EXPECT_EQ(back.drives[0].limits.jog_speed_m_s, 0.4);
  EXPECT_FALSE(back.drives[1].limits.jog_speed_m_s.has_value());
}

TEST(DrivesConfig, UnknownKeysAreErrors) {
  expect_error(with_drive0(R"("limits": { "max_sped_m_s": 1 })"), "drives[0].limits.max_sped_m_s",
               {"unknown key", "max_sped_m_s"});
  expect_error(R"({ "cycle": 20, "drives": [ {}, {} ] })", "cycle", {"unknown key"});
  // A TCP key on an RTU drive is a copy-paste mistake, not something to ignore.
  expect_error(R"({ "drives": [ { "transport": "rtu", "device": "/dev/x", "port": 502 }, {} ] })",
               "drives[0].port", {"unknown key"});
}

TEST(DrivesConfig, MalformedJsonHasLineAndColumn) {
  expect_error("{\n  \"drives\": [\n    { \"transport\": \"sim\" },,\n  ]\n}", "drives",
               {"test.json", "line 3"});
  expect_error(R"({ "drives": [ {} ] })", "drives", {"exactly 2"});
}

TEST(DrivesConfig, NumberBeyondDoubleRangeIsAnInputError) {
  // fuzz_drives_config: nlohmann's out_of_range.406 escaped parse_drives_config, which the CLI
  // reports as an internal error (exit 1) instead of bad input (exit 2).
  // It names the field, as the config's reader does (it once said only "drives").
  expect_error(
      R"({ "cycle_period_ms": 1e309, "drives": [ {}, {} ] })", "cycle_period_ms",
      {"test.json: cycle_period_ms = 1e309 (line 1, column 22)", "out of range", "finite"});
  expect_error(with_drive0(R"("limits": { "max_speed_m_s": -6666666666e6666 })"),
               "drives[0].limits.max_speed_m_s", {"out of range"});
  expect_error(R"({ "drives": [ {}, { "sim": { "fault_at_s": 1e400 } } ] })",
               "drives[1].sim.fault_at_s", {"1e400"});
}

TEST(DrivesConfig, DuplicateKeyIsRefusedNamingIt) {
  // nlohmann keeps the last of two equal keys: a file saying cycle_period_ms twice ran with the
  // second value, whichever the author meant.
  expect_error(R"({ "cycle_period_ms": 10, "cycle_period_ms": 20, "drives": [ {}, {} ] })",
               "cycle_period_ms", {"test.json: duplicate key \"cycle_period_ms\""});
  expect_error(with_drive0(R"("limits": { "max_speed_m_s": 1, "max_speed_m_s": 2 })"),
               "drives[0].limits.max_speed_m_s", {"duplicate key"});
}

TEST(DrivesConfig, MalformedJsonMessageIsBounded) {
  // nlohmann quotes the token it stopped at; a long one is clipped, not echoed whole.
  const std::string huge = "{ \"drives\": \"" + std::string(100000, 'a') + "\x01\" }";
  try {
    (void)parse_drives_config(huge, "test.json");
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "drives");
    EXPECT_NE(std::string(e.what()).find("line 1"), std::string::npos) << e.what();
    EXPECT_LT(std::string(e.what()).size(), 1000u);
  }
}

TEST(DrivesConfig, CrossChecks) {
  // Both entries pointing at one drive.
  expect_error(R"({ "drives": [ { "transport": "tcp", "unit_id": 1 },
                                { "transport": "tcp", "unit_id": 1 } ] })",
               "drives[1].unit_id");
  // Watchdog shorter than the missed-reply budget.
  expect_error(with_drive0(R"("comm_loss_timeout_ms": 50)"), "drives[0].comm_loss_timeout_ms",
               {">= cycle_period_ms x (missed_reply_cycles + 1) = 80 ms"});
  // Two drives on one 9600 baud bus cannot be served every 20 ms.
  expect_error(R"({ "drives": [
      { "transport": "rtu", "device": "/dev/ttyS0", "baud": 9600, "unit_id": 1 },
      { "transport": "rtu", "device": "/dev/ttyS0", "baud": 9600, "unit_id": 2 } ] })",
               "cycle_period_ms", {"RTU bus /dev/ttyS0", "9600 baud"});
}

TEST(DrivesConfig, RtuBudgetAt115200) {
  auto c = parse_drives_config(R"({ "cycle_period_ms": 40, "drives": [
      { "transport": "rtu", "device": "/dev/ttyS0", "baud": 115200, "unit_id": 1 },
      { "transport": "rtu", "device": "/dev/ttyS0", "baud": 115200, "unit_id": 2 } ] })");
  // Per drive: FC16 of 4 registers (17 + 8 bytes) and FC03 of 12 (8 + 29 bytes: control word to
  // the watchdog register), 11-bit chars (95.49 us), 1.75 ms silence before each frame, 1 ms
  // turnaround: 2 x (6.887 + 8.033) ms.
  EXPECT_NEAR(rtu_bus_time_per_cycle_ms(c, 0), 29.840, 0.01);
  c.cycle_period_ms = 20;
  EXPECT_FALSE(cross_check(c).empty());
}

TEST(DrivesConfig, RoundTrip) {
  auto c = default_sim_config(4.5);
  c.drives[1].sim.faults.fault_at_s = 2.5;
  c.drives[0].registers.comm_timeout.reset();
  c.drives[0].fieldbus_loss_stop_in_drive = true;
  const auto back = parse_drives_config(to_json_text(c));
  EXPECT_EQ(to_json_text(back), to_json_text(c));
  EXPECT_DOUBLE_EQ(back.drives[1].sim.initial_position_m, 4.5);
  EXPECT_DOUBLE_EQ(back.drives[1].sim.faults.fault_at_s, 2.5);
  EXPECT_FALSE(back.drives[0].registers.comm_timeout);
}

TEST(DrivesConfig, ShippedExamplesParse) {
  for (const char* name :
       {"sim.json", "drivesim-tcp.json", "drivesim-rtu.json", "drivesim-rope-sensors.json"}) {
    SCOPED_TRACE(name);
    const auto c = load_drives_config(std::string(DUALCRANE_DRIVES_DIR) + "/" + name);
    EXPECT_NE(c.drives[0].name, c.drives[1].name);
  }
  const auto sim = load_drives_config(std::string(DUALCRANE_DRIVES_DIR) + "/sim.json");
  EXPECT_EQ(sim.drives[0].transport, Transport::Sim);
  const auto rtu = load_drives_config(std::string(DUALCRANE_DRIVES_DIR) + "/drivesim-rtu.json");
  EXPECT_EQ(rtu.drives[1].serial.format.baud, 115200u);
}

TEST(DrivesConfig, MissingFileNamesThePath) {
  try {
    (void)load_drives_config("/nonexistent/drives.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/drives.json"), std::string::npos);
  }
}

// A FIFO would block the reader forever and /dev/zero would be read until memory ran out: both
// are refused by what they are, before any read.
TEST(DrivesConfigFile, OnlyRegularFilesAreRead) {
  const std::string fifo = ::testing::TempDir() + "dualcrane-drives-fifo";
  ::unlink(fifo.c_str());
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  for (const std::string& p : {fifo, std::string("/dev/zero"), ::testing::TempDir()}) {
    try {
      (void)dualcrane::drivers::load_drives_config(p);
      ADD_FAILURE() << p << " was read";
    } catch (const dualcrane::InputError& e) {
      EXPECT_NE(std::string(e.what()).find("not a regular file"), std::string::npos) << e.what();
    }
  }
  ::unlink(fifo.c_str());
}

// ---- swing sensors and the swing limit --------------------------------------------------

TEST(DrivesConfigSensor, ParsesWithDefaultsAndRoundTrips) {
  const auto c = parse_drives_config(
      R"({ "swing_limit_deg": 4.5, "drives": [
           { "transport": "tcp", "unit_id": 3, "sensor": { "register": 12 } },
           { "transport": "tcp", "unit_id": 4,
             "sensor": { "unit_id": 9, "register": "0x20", "scale": -1e-5 } } ] })");
  ASSERT_TRUE(c.swing_limit_deg);
  EXPECT_EQ(*c.swing_limit_deg, 4.5);
  ASSERT_TRUE(c.drives[0].sensor && c.drives[1].sensor);
  EXPECT_FALSE(c.drives[0].sensor->unit_id);
  EXPECT_EQ(c.drives[0].sensor_unit(), 3);  // the drive's own unit
  EXPECT_EQ(c.drives[0].sensor->scale, 1e-6);
  EXPECT_EQ(c.drives[1].sensor_unit(), 9);  // a separate inclinometer
  EXPECT_EQ(c.drives[1].sensor->register_address, 0x20);
  const auto f = c.drives[1].sensor_field();
  EXPECT_EQ(f.width, 32u);
  EXPECT_TRUE(f.is_signed);
  EXPECT_EQ(f.scale, -1e-5);
  const auto back = parse_drives_config(to_json_text(c));
  EXPECT_EQ(to_json_text(back), to_json_text(c));
  ASSERT_TRUE(back.drives[1].sensor && back.drives[1].sensor->unit_id);
  EXPECT_EQ(*back.drives[1].sensor->unit_id, 9);
  EXPECT_FALSE(back.drives[0].sensor->unit_id);
  EXPECT_EQ(back.swing_limit_deg, c.swing_limit_deg);
  // None configured: none written, none read back.
  const auto plain = parse_drives_config(kMinimal);
  EXPECT_FALSE(plain.swing_limit_deg);
  EXPECT_FALSE(plain.drives[0].sensor);
  EXPECT_EQ(to_json_text(plain).find("sensor"), std::string::npos);
  EXPECT_EQ(to_json_text(plain).find("\"swing_limit_deg\""), std::string::npos);
  // The start's swing limit has a default, written and read back like any value.
  EXPECT_DOUBLE_EQ(plain.start_swing_limit_deg, 2.0);
  auto strict = plain;
  strict.start_swing_limit_deg = 0.5;
  EXPECT_DOUBLE_EQ(parse_drives_config(to_json_text(strict)).start_swing_limit_deg, 0.5);
}

TEST(DrivesConfigSensor, BadValuesNameFieldAndRange) {
  expect_error(R"({ "swing_limit_deg": 0, "drives": [ {}, {} ] })", "swing_limit_deg",
               {"swing_limit_deg = 0", "45"});
  expect_error(R"({ "swing_limit_deg": 46, "drives": [ {}, {} ] })", "swing_limit_deg",
               {"46", "45"});
  expect_error(R"({ "start_swing_limit_deg": 0, "drives": [ {}, {} ] })", "start_swing_limit_deg",
               {"start_swing_limit_deg = 0", "45"});
  expect_error(with_drive0(R"("sensor": { "register": 12, "scale": 0 })"), "drives[0].sensor.scale",
               {"finite and non-zero"});
  expect_error(with_drive0(R"("sensor": { "register": 70000 })"), "drives[0].sensor.register",
               {"70000", "65534"});
  expect_error(with_drive0(R"("sensor": { "scale": 1e-6 })"), "drives[0].sensor.register",
               {"required"});
  expect_error(with_drive0(R"("sensor": { "register": 12, "regsiter": 12 })"),
               "drives[0].sensor.regsiter", {"unknown key"});
  // A simulated drive serves its own crane's angle only.
  expect_error(with_drive0(R"("sensor": { "register": 12, "unit_id": 5 })"),
               "drives[0].sensor.unit_id", {"5", "own unit_id 1"});
}

// A swing sensor on the drive's own unit cannot share a register with the drive's map: the
// position (6-7) or the status word read as an angle would look like a swing.
TEST(DrivesConfigSensor, OverlapsWithTheDrivesRegistersAreRefused) {
  for (const char* reg : {"0", "1", "5", "6", "10", "11"}) {
    SCOPED_TRACE(reg);
    expect_error(with_drive0(std::string(R"("sensor": { "register": )") + reg + " }"),
                 "drives[0].sensor.register",
                 {std::string("drives[0].sensor.register = ") + reg,
                  "overlaps drives[0].registers.", "registers of its own"});
  }
  // Register 11 is the watchdog's only while it is mapped; another unit has its own registers.
  EXPECT_NO_THROW((void)parse_drives_config(with_drive0(
      R"("registers": { "comm_timeout": null }, "fieldbus_loss_stop_in_drive": true,
         "sensor": { "register": 11 })")));
  EXPECT_NO_THROW((void)parse_drives_config(R"({ "drives": [
      { "transport": "tcp", "unit_id": 1, "sensor": { "unit_id": 9, "register": 6 } },
      { "transport": "tcp", "unit_id": 2 } ] })"));
}

TEST(DrivesConfigSensor, ScaleMustBePlausible) {
  // 1 rad per count (the shipped 1e-6 mistaken by 10^6) made a 0.03 rad swing read as 2 million
  // degrees; 1e-15 could not hold a 1 deg swing in the register.
  for (const char* scale : {"1", "-1", "0.02", "1e-15", "-1e-10"}) {
    SCOPED_TRACE(scale);
    expect_error(
        with_drive0(std::string(R"("sensor": { "register": 12, "scale": )") + scale + " }"),
        "drives[0].sensor.scale", {"rad per count", "1e-09 <= value <= 0.01", "90 deg"});
  }
  for (const double ok : {1e-6, -1e-6, 1.745e-5, 1.745e-4, 0.01, 1e-9}) {
    DrivesConfig c = default_sim_config();
    c.drives[1].sensor = SwingSensor{};
    c.drives[1].sensor->scale = ok;
    EXPECT_TRUE(validate(c).empty()) << ok;
  }
}

// Unit 0 is the broadcast (nobody answers, every drive obeys) and 248..255 are reserved.
TEST(DrivesConfig, UnitIdsAreOneTo247) {
  for (const char* unit : {"0", "248", "255"}) {
    SCOPED_TRACE(unit);
    expect_error(std::string(R"({ "drives": [ { "transport": "tcp", "unit_id": )") + unit +
                     R"( }, { "transport": "tcp", "unit_id": 2 } ] })",
                 "drives[0].unit_id", {"1..247", "broadcast"});
    expect_error(
        with_drive0(std::string(R"("unit_id": 1, "sensor": { "register": 12, "unit_id": )") + unit +
                    " }"),
        "drives[0].sensor.unit_id", {"1..247"});
  }
  DrivesConfig c = default_sim_config();
  c.drives[0].unit_id = 0;
  ASSERT_FALSE(validate(c).empty());
  EXPECT_EQ(validate(c).front().field, "drives[0].unit_id");
  EXPECT_NO_THROW((void)parse_drives_config(
      R"({ "drives": [ { "transport": "tcp", "unit_id": 247 }, { "transport": "tcp" } ] })"));
}

// Without the watchdog register the drive must stop itself on a fieldbus loss, and the file
// must say so: `"comm_timeout": null` alone armed with no watchdog at all.
TEST(DrivesConfig, NoWatchdogRegisterNeedsTheDrivesOwnFieldbusLossStop) {
  expect_error(with_drive0(R"("registers": { "comm_timeout": null })"),
               "drives[0].registers.comm_timeout",
               {"drives[0].registers.comm_timeout is null", "fieldbus-loss function",
                "\"fieldbus_loss_stop_in_drive\": true in drives[0]"});
  const auto c = parse_drives_config(
      with_drive0(R"("registers": { "comm_timeout": null }, "fieldbus_loss_stop_in_drive": true)"));
  EXPECT_FALSE(c.drives[0].registers.comm_timeout);
  EXPECT_TRUE(c.drives[0].fieldbus_loss_stop_in_drive);
  const auto back = parse_drives_config(to_json_text(c));
  EXPECT_TRUE(back.drives[0].fieldbus_loss_stop_in_drive);
  EXPECT_FALSE(back.drives[1].fieldbus_loss_stop_in_drive);
  expect_error(with_drive0(R"("fieldbus_loss_stop_in_drive": "yes")"),
               "drives[0].fieldbus_loss_stop_in_drive", {"true or false"});
  DrivesConfig built = default_sim_config();
  built.drives[1].registers.comm_timeout.reset();
  ASSERT_FALSE(validate(built).empty());
  EXPECT_EQ(validate(built).front().field, "drives[1].registers.comm_timeout");
}

// The sensor read shares the bus: it is counted in the RTU cycle budget.
TEST(DrivesConfigSensor, SensorReadsAreInTheRtuBudget) {
  auto c = load_drives_config(std::string(DUALCRANE_DRIVES_DIR) + "/drivesim-rtu.json");
  const double with = rtu_bus_time_per_cycle_ms(c, 0);
  for (auto& d : c.drives) d.sensor.reset();
  const double without = rtu_bus_time_per_cycle_ms(c, 0);
  // Two reads of 2 registers at 115200 baud 8E1: 8 + 9 bytes of 11 bits, two 3.5-character
  // silences (1.75 ms each above 19200 baud) and the turnaround, per drive.
  EXPECT_GT(with - without, 2 * (17 * 11 / 115.2 + 2 * 1.75));
  EXPECT_LT(with, c.cycle_period_ms);
}

// ---- hook load registers -----------------------------------------------------------------

TEST(DrivesConfigHookLoad, ParsesWithDefaultsAndRoundTrips) {
  const auto c = parse_drives_config(R"({ "drives": [
           { "transport": "tcp", "unit_id": 3, "hook_load": { "address": 16 },
             "registers": { "actual_position": { "address": 6, "word_order": "low_first" } } },
           { "transport": "tcp", "unit_id": 4,
             "hook_load": { "unit_id": 9, "address": "0x30", "width": 16, "signed": false,
                            "scale": 10 } } ] })");
  ASSERT_TRUE(c.drives[0].hook_load && c.drives[1].hook_load);
  const auto& a = c.drives[0].hook_load->field;
  EXPECT_EQ(c.drives[0].hook_load_unit(), 3);  // the drive's own unit
  EXPECT_EQ(a.address, kHookLoadRegister);
  EXPECT_EQ(a.width, 32u);
  EXPECT_TRUE(a.is_signed);
  EXPECT_EQ(a.scale, kHookLoadScale);
  // The word order defaults to the drive's own (that of actual_position).
  EXPECT_EQ(a.word_order, WordOrder::LowFirst);
  const auto& b = c.drives[1].hook_load->field;
  EXPECT_EQ(c.drives[1].hook_load_unit(), 9);  // a load cell of its own
  EXPECT_EQ(b.address, 0x30);
  EXPECT_EQ(b.width, 16u);
  EXPECT_FALSE(b.is_signed);
  EXPECT_EQ(b.scale, 10);
  const auto back = parse_drives_config(to_json_text(c));
  EXPECT_EQ(to_json_text(back), to_json_text(c));
  ASSERT_TRUE(back.drives[1].hook_load && back.drives[1].hook_load->unit_id);
  EXPECT_EQ(*back.drives[1].hook_load->unit_id, 9);
  EXPECT_EQ(back.drives[0].hook_load->field.word_order, WordOrder::LowFirst);
  const auto plain = parse_drives_config(kMinimal);
  EXPECT_FALSE(plain.drives[0].hook_load);
  EXPECT_EQ(to_json_text(plain).find("hook_load"), std::string::npos);
}

TEST(DrivesConfigHookLoad, BadValuesNameFieldValueAndRange) {
  const auto range = ranges::kHookLoadScaleN.text();
  expect_error(with_drive0(R"("hook_load": { "address": 16, "scale": 0 })"),
               "drives[0].hook_load.scale", {"drives[0].hook_load.scale = 0", range});
  expect_error(with_drive0(R"("hook_load": { "address": 16, "scale": 2e4 })"),
               "drives[0].hook_load.scale", {"20000", range});
  expect_error(with_drive0(R"("hook_load": { "address": 70000 })"), "drives[0].hook_load.address",
               {"70000", "65535"});
  expect_error(with_drive0(R"("hook_load": { "address": 16, "width": 24 })"),
               "drives[0].hook_load.width", {"24", "16 or 32"});
  expect_error(with_drive0(R"("hook_load": { "scale": 0.1 })"), "drives[0].hook_load.address",
               {"required", "16"});
  expect_error(with_drive0(R"("hook_load": { "address": 16, "adress": 16 })"),
               "drives[0].hook_load.adress", {"unknown key"});
  expect_error(with_drive0(R"("hook_load": { "address": 65535 })"), "drives[0].hook_load.address",
               {"65535", "end at 65535"});
  // A simulated drive serves its own crane's load only.
  expect_error(with_drive0(R"("hook_load": { "address": 16, "unit_id": 5 })"),
               "drives[0].hook_load.unit_id", {"5", "own unit_id 1"});
}

// A hook load on a register the drive maps already, or on the swing sensor's, would report a
// position or an angle as a load: refused, naming both fields.
TEST(DrivesConfigHookLoad, OverlapsWithMappedRegistersAreRefusedNamingBoth) {
  expect_error(
      with_drive0(R"("hook_load": { "address": 7 })"), "drives[0].hook_load.address",
      {"drives[0].hook_load (register 7)", "drives[0].registers.actual_position (register 6)"});
  expect_error(with_drive0(R"("sensor": { "register": 12 }, "hook_load": { "address": 13 })"),
               "drives[0].hook_load.address",
               {"drives[0].hook_load (register 13)", "drives[0].sensor (register 12)"});
  // On a unit of its own the same address is another device's register.
  const auto c = parse_drives_config(R"({ "drives": [
      { "transport": "tcp", "unit_id": 1, "hook_load": { "address": 6, "unit_id": 8 } },
      { "transport": "tcp", "unit_id": 2 } ] })");
  EXPECT_EQ(c.drives[0].hook_load_unit(), 8);
  // validate() finds the same in a config built in code.
  DrivesConfig code = default_sim_config();
  code.drives[1].hook_load = HookLoadSensor{};
  code.drives[1].hook_load->field.address = 10;  // the fault code
  const auto issues = validate(code);
  ASSERT_FALSE(issues.empty());
  EXPECT_EQ(issues.front().field, "drives[1].hook_load.address");
  EXPECT_NE(issues.front().message.find("drives[1].registers.fault_code (register 10)"),
            std::string::npos)
      << issues.front().message;
  code.drives[1].hook_load->field.address = kHookLoadRegister;
  code.drives[1].hook_load->field.scale = -1;
  const auto bad_scale = validate(code);
  ASSERT_FALSE(bad_scale.empty());
  EXPECT_EQ(bad_scale.front().field, "drives[1].hook_load.scale");
  code.drives[1].hook_load->field.scale = kHookLoadScale;
  EXPECT_TRUE(validate(code).empty());
}

// The hook load read shares the bus too: the shipped RTU file (50 ms cycle, swing sensors on
// both drives) has no room left for it, and says so.
TEST(DrivesConfigHookLoad, HookLoadReadsAreInTheRtuBudget) {
  auto c = load_drives_config(std::string(DUALCRANE_DRIVES_DIR) + "/drivesim-rtu.json");
  ASSERT_FALSE(c.drives[0].hook_load);
  const double without = rtu_bus_time_per_cycle_ms(c, 0);
  for (auto& d : c.drives) d.hook_load = HookLoadSensor{};
  const double with = rtu_bus_time_per_cycle_ms(c, 0);
  // As the swing sensor's: two reads of 2 registers at 115200 baud 8E1, one per drive.
  EXPECT_GT(with - without, 2 * (17 * 11 / 115.2 + 2 * 1.75));
  ASSERT_GT(with, c.cycle_period_ms);
  const auto issues = validate(c);
  ASSERT_FALSE(issues.empty());
  EXPECT_EQ(issues.front().field, "cycle_period_ms");
  EXPECT_NE(issues.front().message.find("one hook load read"), std::string::npos)
      << issues.front().message;
}

// One check however the config was made: a config built in code (as the studio's Drives tab
// builds one) is refused by validate() exactly where the file reader refuses the same values;
// the tab once let 50 m/s and an 8 m spacing limit through to the controller.
TEST(DrivesConfigValidate, CodeAndFileAgreeAtEveryLimit) {
  struct Case {
    const char* field;
    void (*set)(DrivesConfig&, double);
    double ok, bad;
  };
  const Case cases[] = {
      {"drives[0].limits.max_speed_m_s",
       [](DrivesConfig& c, double v) { c.drives[0].limits.max_speed_m_s = v; }, 20, 50},
      {"spacing_error_limit_m", [](DrivesConfig& c, double v) { c.spacing_error_limit_m = v; }, 5,
       8},
      {"drives[1].limits.max_acceleration_m_s2",
       [](DrivesConfig& c, double v) { c.drives[1].limits.max_acceleration_m_s2 = v; }, 50,
       std::nextafter(50.0, 100.0)},
      {"drives[1].limits.tracking_error_limit_m",
       [](DrivesConfig& c, double v) { c.drives[1].limits.tracking_error_limit_m = v; }, 5, 0},
      // 50 ms: the default 200 ms watchdog outlasts 3 missed cycles + 1 (a rule across fields).
      {"cycle_period_ms", [](DrivesConfig& c, double v) { c.cycle_period_ms = v; }, 50, 4.5},
      {"drives[0].sim.max_speed_m_s",
       [](DrivesConfig& c, double v) { c.drives[0].sim.max_speed_m_s = v; }, 100, 101},
  };
  for (const Case& k : cases) {
    DrivesConfig good = default_sim_config();
    k.set(good, k.ok);
    EXPECT_TRUE(validate(good).empty()) << k.field << " = " << k.ok;
    EXPECT_NO_THROW((void)parse_drives_config(to_json_text(good))) << k.field;
    DrivesConfig bad = default_sim_config();
    k.set(bad, k.bad);
    const auto issues = validate(bad);
    ASSERT_FALSE(issues.empty()) << k.field << " = " << k.bad;
    EXPECT_EQ(issues.front().field, k.field);
    EXPECT_EQ(issues.front().value, k.bad);
    EXPECT_FALSE(issues.front().allowed.empty());
    try {
      (void)parse_drives_config(to_json_text(bad));
      ADD_FAILURE() << "reader accepted " << k.field << " = " << k.bad;
    } catch (const InputError& e) {
      EXPECT_EQ(e.field(), k.field);
      EXPECT_EQ(std::string(e.what()), issues.front().message);
    }
  }
}

TEST(DrivesConfigValidate, RulesAcrossFieldsAreItsToo) {
  DrivesConfig c = default_sim_config();
  c.drives[1].limits.travel_max_m = c.drives[1].limits.travel_min_m;
  const auto issues = validate(c);
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].field, "drives[1].limits.travel_max_m");
  EXPECT_THROW(require_valid(c), InputError);
}

TEST(DrivesConfig, TheConfigReadersByteChecksApply) {
  // A NUL byte ended the text for the JSON parser: what followed was ignored and the file ran.
  const std::string minimal = kMinimal;
  expect_error(minimal + std::string(1, '\0') + "garbage", "drives",
               {"test.json: malformed JSON at line 1, column " + std::to_string(minimal.size() + 1),
                "NUL byte"});
  // Nesting is bounded as a config's is.
  expect_error(R"({ "drives": )" + std::string(100000, '['), "drives", {"more than 64 nested"});
}

namespace {

// Four simulated drives: the two trolleys, then each crane's hoist (issue 23).
std::string four_drives(const std::string& hoist1_extra = "",
                        const std::string& trolley1_extra = "") {
  return R"({ "drives": [ { "transport": "sim")" + trolley1_extra + R"( }, { "transport": "sim" },
    { "role": "hoist", "transport": "sim", "limits": { "travel_min_m": 2, "travel_max_m": 14,
      "max_speed_m_s": 0.5, "max_acceleration_m_s2": 0.4 },
      "rope_length": { "direction": -1, "offset_m": 12 })" +
         hoist1_extra + R"( },
    { "role": "hoist", "transport": "sim" } ] })";
}

}  // namespace

TEST(DrivesConfigHoists, FourDrivesGiveEachCraneItsHoistWithLimitsAndRopeMapping) {
  const auto c = parse_drives_config(four_drives());
  ASSERT_TRUE(c.hoists);
  EXPECT_EQ(c.drive_count(), 4);
  EXPECT_EQ(c.drives[0].name, "trolley1");
  EXPECT_EQ(c.drives[1].name, "trolley2");
  const HoistDrive& h1 = (*c.hoists)[0];
  EXPECT_EQ(h1.drive.name, "hoist1");
  EXPECT_EQ((*c.hoists)[1].drive.name, "hoist2");
  EXPECT_EQ(h1.drive.unit_id, 3);  // the default unit id is the place in the file, as ever
  EXPECT_EQ((*c.hoists)[1].drive.unit_id, 4);
  EXPECT_EQ(h1.drive.limits.travel_min_m, 2);
  EXPECT_EQ(h1.drive.limits.max_speed_m_s, 0.5);
  EXPECT_EQ(h1.rope.direction, -1);
  EXPECT_EQ(h1.rope.offset_m, 12);
  EXPECT_DOUBLE_EQ(h1.rope.rope(2.0), 10.0);  // rope = direction * position + offset
  EXPECT_DOUBLE_EQ(h1.rope.position(10.0), 2.0);
  EXPECT_EQ(&c.drive(2), &h1.drive);
  EXPECT_EQ(c.path(3), "drives[3]");
  // Two drives are the trolleys, as before.
  EXPECT_FALSE(parse_drives_config(kMinimal).hoists);
}

TEST(DrivesConfigHoists, AnyOrderWithTwoOfEachRoleRoundTripsInItsOrder) {
  const std::string text = R"({ "drives": [
    { "role": "hoist", "name": "h1", "transport": "sim" },
    { "name": "t1", "transport": "sim" },
    { "role": "hoist", "name": "h2", "transport": "sim",
      "rope_length": { "direction": 1, "offset_m": 0.5 } },
    { "role": "trolley", "name": "t2", "transport": "sim" } ] })";
  const auto c = parse_drives_config(text);
  EXPECT_EQ(c.drives[0].name, "t1");
  EXPECT_EQ(c.drives[1].name, "t2");
  EXPECT_EQ((*c.hoists)[0].drive.name, "h1");
  EXPECT_EQ((*c.hoists)[1].drive.name, "h2");
  EXPECT_EQ((*c.hoists)[1].rope.offset_m, 0.5);
  EXPECT_EQ(c.path(0), "drives[1]");
  EXPECT_EQ(c.path(2), "drives[0]");
  const std::string written = to_json_text(c);
  const auto back = parse_drives_config(written);
  EXPECT_EQ(to_json_text(back), written);
  EXPECT_EQ(back.file_index, c.file_index);
  EXPECT_LT(written.find("\"h1\""), written.find("\"t1\""));  // the file's order kept
  // Errors name the drive where it stands in the file.
  expect_error(R"({ "drives": [ { "role": "hoist", "transport": "sim",
      "limits": { "max_speed_m_s": 30 } }, {}, { "role": "hoist" }, {} ] })",
               "drives[0].limits.max_speed_m_s", {"30", "0 < value <= 20"});
  expect_error(R"({ "drives": [ {}, {}, { "role": "hoist" },
      { "role": "hoist", "limits": { "travel_min_m": 5, "travel_max_m": 1 } } ] })",
               "drives[3].limits.travel_max_m", {"travel_min_m = 5"});
  auto bad = c;
  (*bad.hoists)[1].drive.limits.tracking_error_limit_m = 9;
  ASSERT_FALSE(validate(bad).empty());
  EXPECT_EQ(validate(bad).front().field, "drives[2].limits.tracking_error_limit_m");
}

TEST(DrivesConfigHoists, RolesAndCountsAreChecked) {
  expect_error(R"({ "drives": [ {}, {}, {} ] })", "drives", {"exactly 2", "or 4"});
  expect_error(R"({ "drives": [ {}, { "role": "hoist" } ] })", "drives[1].role",
               {"1 trolley(s) and 1 hoist(s)"});
  expect_error(R"({ "drives": [ {}, {}, {}, { "role": "hoist" } ] })", "drives[2].role",
               {"3 trolley(s) and 1 hoist(s)"});
  expect_error(
      R"({ "drives": [ {}, { "role": "hoist" }, { "role": "hoist" }, { "role": "hoist" } ] })",
      "drives[3].role", {"exactly 2 trolleys"});
  expect_error(R"({ "drives": [ { "role": "winch" }, {} ] })", "drives[0].role",
               {"\"winch\"", "\"trolley\" or \"hoist\""});
  // A trolley has no rope mapping; a hoist's direction is a sign.
  expect_error(with_drive0(R"("rope_length": { "offset_m": 1 })"), "drives[0].rope_length",
               {"unknown key"});
  expect_error(R"({ "drives": [ {}, {}, { "role": "hoist", "rope_length": { "direction": 0 } },
      { "role": "hoist" } ] })",
               "drives[2].rope_length.direction", {"1 or -1"});
}

TEST(DrivesConfigHoists, ARopeLengthSensorBesideTheCranesHoistIsRefusedNamingIt) {
  const std::string sensor =
      R"(, "rope_length_sensor": { "address": 22, "scale": 1e-6, "offset_m": 0, "direction": 1 })";
  expect_error(four_drives("", sensor), "drives[0].rope_length_sensor",
               {"not allowed with a hoist drive", "drives[2]", "hoist1"});
  // The trolley's sensors are the trolley's.
  expect_error(four_drives(R"(, "sensor": { "register": 12 })"), "drives[2].sensor",
               {"not allowed on a hoist drive", "drives[0]"});
  expect_error(four_drives(R"(, "hook_load": { "address": 16 })"), "drives[2].hook_load",
               {"not allowed on a hoist drive"});
  // With hoists the tilt has its two ropes.
  EXPECT_NO_THROW(parse_drives_config(R"({ "tilt_limit_deg": 5, )" + four_drives().substr(1)));
}

TEST(DrivesConfigHoists, AHoistOnATrolleysUnitOfOneLinkIsRefused) {
  expect_error(R"({ "drives": [ { "transport": "tcp", "unit_id": 1 }, { "transport": "tcp" },
    { "role": "hoist", "transport": "tcp", "unit_id": 1 }, { "role": "hoist", "transport": "tcp" } ] })",
               "drives[2].unit_id", {"drives[0]'s 1"});
  expect_error(
      R"({ "drives": [ {}, {}, { "role": "hoist", "name": "trolley2" }, { "role": "hoist" } ] })",
      "drives[2].name", {"drives[1]"});
}

TEST(DrivesConfigHoists, TheHoistsExampleParses) {
  const auto c = load_drives_config(std::string(DUALCRANE_DRIVES_DIR) + "/drivesim-hoists.json");
  ASSERT_TRUE(c.hoists);
  EXPECT_EQ(c.drive(2).unit_id, 3);
  EXPECT_EQ(c.drive(3).unit_id, 4);
  EXPECT_FALSE(c.drives[0].rope_sensor);
}
