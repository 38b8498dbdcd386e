// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "dualcrane/drivers/drive_model.hpp"
#include "dualcrane/drivers/drive_profile.hpp"
#include "dualcrane/drivers/modbus.hpp"
#include "dualcrane/drivers/register_map.hpp"
#include "dualcrane/params.hpp"

// The drives file: how to reach both trolley drives and the limits the controller enforces.
// JSON, SI units in the key names' suffixes (_m, _m_s, _m_s2, _ms). See parse_drives_config.
namespace dualcrane::drivers {

enum class Transport { Tcp, Rtu, Sim };
const char* to_string(Transport t);  // "tcp", "rtu", "sim"

struct TcpEndpoint {
  std::string host = "127.0.0.1";
  std::uint16_t port = 502;
};

struct SerialEndpoint {
  std::string device;           // e.g. /dev/ttyUSB0, /dev/pts/3
  modbus::SerialFormat format;  // baud, data bits, parity, stop bits
  double turnaround_ms = 1.0;   // server processing time assumed in the bus budget
};

struct DriveLimits {
  double travel_min_m = 0.0;  // software end stops of this trolley on the rail
  double travel_max_m = 20.0;
  double max_speed_m_s = 1.0;
  double max_acceleration_m_s2 = 0.5;
  double tracking_error_limit_m = 0.05;  // |commanded - actual| above this stops both
  // The speed a full jog command (1.0) asks of this trolley, 0 < X <= max_speed_m_s; none:
  // max_speed_m_s. A tandem jog runs at the lower of the two drives' figures.
  std::optional<double> jog_speed_m_s;
  double jog_speed() const { return jog_speed_m_s.value_or(max_speed_m_s); }
};

// Where the controller reads this trolley's rope angle from the vertical (an inclinometer or
// encoder at the trolley; the simulator serves one at register 12 of each unit): an int32,
// signed, in the word order of the drive's map (that of actual_position), read every cycle
// after the feedback.
struct SwingSensor {
  std::optional<std::uint8_t> unit_id;  // nullopt = the drive's own unit
  std::uint16_t register_address = kSwingAngleRegister;
  double scale = kSwingSensorScale;  // rad per count
};

// Where the controller reads this trolley's crane's hook load [N] (a load cell at the hook or
// in the hoist rope, or the hoist drive's own measurement; the simulator serves its rope's
// tension at register 16 of each unit): any 16- or 32-bit register, read every cycle after the
// feedback, logged and, for a plan whose crane is rated, held to rated load x derating.
struct HookLoadSensor {
  std::optional<std::uint8_t> unit_id;  // nullopt = the drive's own unit
  // Engineering value = raw * scale [N per count]; the reader's default word order is that of
  // the drive's actual_position.
  RegisterField field{kHookLoadRegister, 32, true, WordOrder::HighFirst, kHookLoadScale};
};

// Where a drive without a position of its own (a frequency converter) reads its trolley's
// position: an external absolute encoder or laser distance meter on the bus, or the motor
// encoder through a drive parameter. Position [m] = direction * raw * scale + offset_m, read
// every cycle with the feedback.
struct PositionSensor {
  std::optional<std::uint8_t> unit_id;  // nullopt = the drive's own unit
  RegisterField field{kPositionEncoderRegister, 32, true, WordOrder::HighFirst,
                      kPositionEncoderScale};
  double offset_m = 0;
  int direction = 1;  // +1 or -1
  double position(const std::uint16_t* regs) const {
    return direction * field.decode(regs) + offset_m;
  }
};

// A speed-reference drive as the controller must know it (docs/drives.md, "Speed-reference
// drives"): the speed its reference word means at 100 %, the converter's own ramp, its speed
// loop's lag and dead time (which the reference leads by), and the position trim on top of the
// shaped speed.
struct SpeedDrive {
  double reference_speed_m_s = 1.0;  // 100 % of the reference word (ABB 46.01, G120 p2000)
  double ramp_time_s = 0.0;          // the converter's ramp from 0 to reference_speed_m_s
  double speed_lag_ms = 0.0;         // first-order time constant, reference to speed
  double dead_time_ms = 0.0;         // reference to the first motion
  double trim_gain_per_s = 2.0;      // trim speed per metre off the shaped position
  double trim_max_m_s = 0.05;        // the trim's bound
  // The acceleration the converter's ramp allows (infinite for ramp_time_s = 0).
  double ramp_acceleration() const;
  double lead_s() const { return (speed_lag_ms + dead_time_ms) * 1e-3; }
};

struct DriveConfig {
  std::string name;     // "trolley1" by default; used in messages and the log
  std::string comment;  // free text: the drive's parameter settings, where it is, ...
  Transport transport = Transport::Sim;
  ProfileId profile = ProfileId::Cia402Csp;
  SpeedDrive speed;                               // speed-reference profiles only
  std::optional<PositionSensor> position_sensor;  // none: the map's actual_position
  TcpEndpoint tcp;
  SerialEndpoint serial;
  std::uint8_t unit_id = 1;  // 1..247
  RegisterMap registers;
  DriveLimits limits;
  double reply_timeout_ms = 0;  // 0 = 80 % of the cycle period
  double connect_timeout_ms = 2000;
  // Written to the drive's watchdog register at arm: the drive quick-stops itself when no write
  // arrives for this long (the controller process dying must not leave a trolley running).
  double comm_loss_timeout_ms = 200;
  // Without a comm_timeout register (registers.comm_timeout null) the controller cannot set
  // that watchdog: the drive must stop itself on a fieldbus loss by a function of its own,
  // configured by hand. true says it is (the drives file's "fieldbus_loss_stop_in_drive");
  // false refuses such a drive.
  bool fieldbus_loss_stop_in_drive = false;
  SimDriveParams sim;  // transport "sim": the simulated trolley and its faults
  // Where the controller reads this trolley's crane's rope length [m] (the drives file's
  // "rope_length_sensor"): the hoist's position as its encoder gives it, with the offset and
  // the sign set at commissioning (rope = direction * raw * scale + offset_m). The simulator
  // serves its rope's length at register 22 (int32 um). None: the ropes are the case's.
  std::optional<PositionSensor> rope_sensor;
  std::optional<SwingSensor> sensor;        // none: the swing is not measured
  std::optional<HookLoadSensor> hook_load;  // none: the hook load is predicted, not measured

  std::uint8_t sensor_unit() const {
    return sensor && sensor->unit_id ? *sensor->unit_id : unit_id;
  }
  std::uint8_t hook_load_unit() const {
    return hook_load && hook_load->unit_id ? *hook_load->unit_id : unit_id;
  }
  std::uint8_t rope_sensor_unit() const {
    return rope_sensor && rope_sensor->unit_id ? *rope_sensor->unit_id : unit_id;
  }
  std::uint8_t position_unit() const {
    return position_sensor && position_sensor->unit_id ? *position_sensor->unit_id : unit_id;
  }
  const DriveProfile& drive_profile() const { return drivers::profile(profile); }
  bool speed_reference() const { return drive_profile().reference == Reference::Speed; }
  // The sensor as a register field (requires `sensor`).
  RegisterField sensor_field() const;
  // Speaks `id`: its register layout, the reference and actual speed words scaled to
  // speed.reference_speed_m_s (set that first) where the profile's words count percent of a
  // reference speed (others keep their map's scale).
  void use_profile(ProfileId id);
  // The reference and actual speed words scaled to speed.reference_speed_m_s, the rest of the
  // map kept (a reference speed edited on the studio's Drives tab); nothing for other profiles.
  void scale_speed_words();
};

// How a hoist drive's position becomes its crane's rope length [m], set at commissioning (the
// reading against a measured rope): rope = direction * position + offset_m. The drives file's
// "rope_length": { "direction": 1, "offset_m": 0 } on a hoist drive.
struct RopeMapping {
  double offset_m = 0;
  int direction = 1;  // +1 or -1
  double rope(double position_m) const { return direction * position_m + offset_m; }
  double position(double rope_m) const { return direction * (rope_m - offset_m); }
  bool operator==(const RopeMapping&) const = default;
};

// A crane's hoist as a drive of its own ("role": "hoist" in the drives file): the same
// transports, profiles, registers and limits as a trolley's drive, its limits read in metres of
// rope (travel_min_m..travel_max_m is the hook's range as rope length, the upper and lower
// limit), and the mapping from its position to the rope length. Its swing, hook load and rope
// length sensors are its crane's trolley's: a hoist drive has none.
struct HoistDrive {
  DriveConfig drive;
  RopeMapping rope;
};

// The one range of each number of the drives file: the reader, validate() and the studio's
// Drives tab all take them from here (the tab once accepted 50 m/s that the reader refused).
struct NumberRange {
  double lo;
  bool lo_inclusive;
  double hi;
  bool hi_inclusive;
  const char* unit;
  bool contains(double v) const;
  std::string text() const;  // bounds_text(): "0 < value <= 20 m/s"
};
namespace ranges {
inline constexpr NumberRange kCyclePeriodMs{5, true, 100, true, "ms"};
inline constexpr NumberRange kSpacingErrorLimitM{0, false, 5, true, "m"};
inline constexpr NumberRange kArmTimeoutMs{10, true, 60000, true, "ms"};
inline constexpr NumberRange kStopTimeoutMs{10, true, 120000, true, "ms"};
inline constexpr NumberRange kSettleTimeoutMs{0, true, 120000, true, "ms"};
inline constexpr NumberRange kStandstillSpeedMS{0, false, 1, true, "m/s"};
inline constexpr NumberRange kSwingLimitDeg{0, false, 45, true, "deg"};
inline constexpr NumberRange kReplyTimeoutMs{0, true, 1000, true, "ms"};  // 0 = auto
inline constexpr NumberRange kConnectTimeoutMs{10, true, 60000, true, "ms"};
inline constexpr NumberRange kCommLossTimeoutMs{10, true, 60000, true, "ms"};
inline constexpr NumberRange kTurnaroundMs{0, true, 100, true, "ms"};
inline constexpr NumberRange kTravelM{-1e4, true, 1e4, true, "m"};  // travel_min_m, travel_max_m
inline constexpr NumberRange kMaxSpeedMS{0, false, 20, true, "m/s"};
inline constexpr NumberRange kMaxAccelerationMS2{0, false, 50, true, "m/s^2"};
inline constexpr NumberRange kTrackingErrorLimitM{0, false, 5, true, "m"};
inline constexpr NumberRange kJogSpeedMS{0, false, 20, true, "m/s"};        // also <= max_speed_m_s
inline constexpr NumberRange kJogHeartbeatMs{10, true, 10000, true, "ms"};  // and >= 2 cycles
inline constexpr NumberRange kSimPositionM{-1e4, true, 1e4, true, "m"};
inline constexpr NumberRange kSimSpeedMS{0, false, 100, true, "m/s"};
inline constexpr NumberRange kSimAccelerationMS2{0, false, 100, true, "m/s^2"};
inline constexpr NumberRange kSimGainPerS{0, false, 1000, true, "1/s"};
inline constexpr NumberRange kFaultTimeS{-1, true, 1e6, true, "s"};  // < 0 = never
inline constexpr NumberRange kReplyDelayMs{0, true, 10000, true, "ms"};
inline constexpr NumberRange kHookLoadScaleN{0, false, 1e4, true, "N per count"};
inline constexpr NumberRange kReferenceSpeedMS{0, false, 50, true, "m/s"};
inline constexpr NumberRange kRampTimeS{0, true, 60, true, "s"};
inline constexpr NumberRange kSpeedLagMs{0, true, 1000, true, "ms"};
inline constexpr NumberRange kDeadTimeMs{0, true, 500, true, "ms"};
inline constexpr NumberRange kTrimGainPerS{0, true, 20, true, "1/s"};
inline constexpr NumberRange kTrimMaxMS{0, true, 1, true, "m/s"};
inline constexpr NumberRange kPositionOffsetM{-1e4, true, 1e4, true, "m"};
inline constexpr NumberRange kRopeToleranceM{0, false, 5, true, "m"};
inline constexpr NumberRange kTiltLimitDeg{0, false, 45, true, "deg"};
inline constexpr NumberRange kPositionScaleM{1e-9, true, 0.01, true, "m per count"};
// |scale| of a swing sensor: its int32 register must cover a rope angle of at least ±90 deg
// (2^31 counts x 1e-9 = 2.1 rad) and resolve the 0.1 deg this program works to (0.01 rad =
// 0.57 deg per count is already coarse). Typical: 1e-6 (urad), 1.745e-5 (0.001 deg),
// 1.745e-4 (0.01 deg). A scale 10^6 off (1 instead of 1e-6) is outside by far.
inline constexpr NumberRange kSensorScaleRad{1e-9, true, 0.01, true, "rad per count"};
// Modbus unit ids a request may address: 0 is the broadcast (no reply), 248..255 are reserved.
inline constexpr long long kMinUnitId = 1, kMaxUnitId = 247;
}  // namespace ranges
inline constexpr double kMaxSwingLimitDeg = ranges::kSwingLimitDeg.hi;

// The drives: two trolleys (`drives`, as ever) and, optionally, each crane's hoist (`hoists`).
// The hoists sit beside the trolleys rather than in one role-tagged list so that everything
// that means the trolleys (drives[0], drives[1]: the plan's x1/x2, tracking, spacing, jogs, the
// studio's two columns) keeps indexing `drives` unchanged; what concerns every drive (connect,
// arm, stop, supervision, the RTU budget, unit ids) walks drive(i) for i < drive_count(), where
// 0, 1 are the trolleys and 2, 3 the hoists of crane 1 and 2. In the file the four may come in
// any order (exactly two of each role; crane i's hoist is the i-th hoist): file_index keeps
// where each stood, for the JSON paths of messages (path(i)) and the writer's order.
struct DrivesConfig {
  std::string comment;                // free text for the reader of the file ("comment")
  std::array<DriveConfig, 2> drives;  // [0] = trolley 1 (x1), [1] = trolley 2 (x2)
  std::optional<std::array<HoistDrive, 2>> hoists;  // [0] = crane 1's (l1), [1] = crane 2's (l2)
  // drive(i)'s position in the file's "drives" array (trolley 1, trolley 2, hoist 1, hoist 2).
  std::array<int, 4> file_index{0, 1, 2, 3};
  double cycle_period_ms = 20;          // 5..100
  int missed_reply_cycles = 3;          // N consecutive cycles without a reply stop both
  double spacing_error_limit_m = 0.05;  // |(x2 - x1) - (x2_cmd - x1_cmd)|
  double arm_timeout_ms = 2000;         // both drives must reach operation enabled in time
  double stop_timeout_ms = 5000;        // quick stop must bring both to standstill in time
  double settle_timeout_ms = 3000;      // after the plan ends, time to come within tracking
  double standstill_speed_m_s = 0.001;  // below this a trolley counts as stopped
  // A measured swing (rope angle minus its static equilibrium) beyond this stops both
  // (swing_limit); none: the swing is recorded, not supervised. 0 < X <= 45.
  std::optional<double> swing_limit_deg;
  // With a swing sensor, no motion but a settle move starts while the load swings more than
  // this about its rest angle (the largest over the last 10 s of readings). 0 < X <= 45.
  double start_swing_limit_deg = 2.0;
  // A jog with no new jog command for this long (a lost input device, a released dead-man,
  // a hung GUI) comes to a shaped stop. 10..10000, and at least two cycles.
  double jog_heartbeat_ms = 500;
  // With rope length sensors: a plan starts only while each measured rope is within this of
  // the plan's crane (the shaper's period and the hook-load check are the case's), and a move
  // whose rope leaves it on the way comes to a shaped stop (rope_changed). 0 < X <= 5 m.
  double rope_length_tolerance_m = 0.1;
  // With rope length sensors on both trolleys: the payload's tilt at rest on the measured ropes
  // (theta3 of the loop closed at the trolleys' spacing) beyond this stops both (tilt_limit),
  // and refuses a start. None: not supervised. 0 < X <= 45.
  std::optional<double> tilt_limit_deg;

  double cycle_period_s() const { return cycle_period_ms * 1e-3; }
  double reply_timeout_s(int drive) const;

  // Every drive: 2 (the trolleys) or 4 (and the hoists). drive(i): 0, 1 the trolleys, 2, 3 the
  // hoists; is_hoist(i) for i >= 2.
  int drive_count() const { return hoists ? 4 : 2; }
  static bool is_hoist(int i) { return i >= 2; }
  const DriveConfig& drive(int i) const;
  DriveConfig& drive(int i);
  // "drives[N]" of drive(i) in the file (file_index).
  std::string path(int i) const;
};

// Parses and validates the drives file. Throws dualcrane::InputError whose field() is the JSON
// path ("drives[1].limits.max_speed_m_s") and whose message names the value and allowed range;
// unknown keys are errors; malformed JSON is reported with line and column.
//
// {
//   "cycle_period_ms": 20, "missed_reply_cycles": 3, "spacing_error_limit_m": 0.05,
//   "swing_limit_deg": 5, "start_swing_limit_deg": 2, "jog_heartbeat_ms": 500,
//   "drives": [
//     { "name": "trolley1", "transport": "tcp", "host": "127.0.0.1", "port": 1502, "unit_id": 1,
//       "limits": { "travel_min_m": -1, "travel_max_m": 20, "max_speed_m_s": 1,
//                   "max_acceleration_m_s2": 0.5, "tracking_error_limit_m": 0.05,
//                   "jog_speed_m_s": 0.5 },
//       "sensor": { "unit_id": 1, "register": 12, "scale": 1e-6 },
//       "hook_load": { "unit_id": 1, "address": 16, "width": 32, "signed": true, "scale": 0.1 },
//       "registers": { "target_position": { "address": 2, "width": 32, "signed": true,
//                                           "word_order": "high_first", "scale": 1e-6 } } },
//     { "name": "trolley2", "transport": "rtu", "device": "/dev/ttyUSB0", "baud": 115200,
//       "parity": "E", "data_bits": 8, "stop_bits": 1, "unit_id": 2, ... } ] }
DrivesConfig parse_drives_config(const std::string& json_text,
                                 const std::string& source_name = "drives");
DrivesConfig load_drives_config(const std::string& path);
// Pretty JSON that parses back to the same configuration.
std::string to_json_text(const DrivesConfig& c);
// Both drives on "sim", trolley 2 starting `spacing_m` ahead of trolley 1: the embedded default
// for the GUI and the CLI when there is no hardware.
DrivesConfig default_sim_config(double spacing_m = 6.0);
// Each crane's hoist as a simulated drive beside `c`'s trolleys (units 3 and 4, after the
// trolleys in the file), its rope on the identity mapping and starting at `ropes_m`; rope range
// 1..40 m, 0.5 m/s, 0.5 m/s^2.
void add_sim_hoists(DrivesConfig& c, std::array<double, 2> ropes_m = {10.0, 10.0});

// Problems that only show once both drives are seen together (e.g. two drives on one RTU bus
// whose exchanges do not fit in the cycle period). Empty when fine. Each issue's field is a JSON
// path ("drives[1].unit_id"); its value is NaN where the rule has no one value to show.
std::vector<ValidationIssue> cross_check(const DrivesConfig& c);

// The one check of a DrivesConfig, however it was made (file, studio, code): every number
// against its range (ranges::), then cross_check. Used by parse_drives_config, the studio's
// Drives tab and the controller's constructor. Empty = valid.
std::vector<ValidationIssue> validate(const DrivesConfig& c);
void require_valid(const DrivesConfig& c);  // throws InputError for the first issue

// Estimated bus time per cycle for the drives sharing the RTU device of drive(i) (one setpoint
// write, one feedback read and the swing sensor's and hook load's reads, where configured, per
// drive per cycle). Zero for other transports.
double rtu_bus_time_per_cycle_ms(const DrivesConfig& c, int i);

}  // namespace dualcrane::drivers
