// SPDX-License-Identifier: GPL-3.0-or-later
#include "dualcrane/drivers/drives_fields.hpp"

#include <algorithm>

// The rows of the drives file's number tables (drives_fields.hpp says what each column means).
// A new number of the file is one row here, in the order the reader takes them.
namespace dualcrane::drivers::fields {
namespace {

// The file's top level (the pair's settings). The tab's rows for the pair follow this order.
constexpr NumberField<DrivesConfig> kTopRows[] = {
    {.key = "spacing_error_limit_m",
     .value = &field_ref<&DrivesConfig::spacing_error_limit_m>,
     .range = &ranges::kSpacingErrorLimitM,
     .tab = DriveTabPlace::Pair,
     .label = "Spacing error limit",
     .step = 0.01,
     .commissioning = true},
    {.key = "cycle_period_ms",
     .value = &field_ref<&DrivesConfig::cycle_period_ms>,
     .range = &ranges::kCyclePeriodMs,
     .tab = DriveTabPlace::Pair,
     .label = "Cycle period",
     .decimals = 0,
     .step = 1},
    {.key = "arm_timeout_ms",
     .value = &field_ref<&DrivesConfig::arm_timeout_ms>,
     .range = &ranges::kArmTimeoutMs},
    {.key = "stop_timeout_ms",
     .value = &field_ref<&DrivesConfig::stop_timeout_ms>,
     .range = &ranges::kStopTimeoutMs},
    {.key = "settle_timeout_ms",
     .value = &field_ref<&DrivesConfig::settle_timeout_ms>,
     .range = &ranges::kSettleTimeoutMs},
    {.key = "standstill_speed_m_s",
     .value = &field_ref<&DrivesConfig::standstill_speed_m_s>,
     .range = &ranges::kStandstillSpeedMS},
    {.key = "swing_limit_deg",
     .optional = &field_ref<&DrivesConfig::swing_limit_deg>,
     .range = &ranges::kSwingLimitDeg,
     .tab = DriveTabPlace::Pair,
     .label = "Swing trip limit",
     .decimals = 2,
     .step = 0.5,
     .commissioning = true},
    {.key = "start_swing_limit_deg",
     .value = &field_ref<&DrivesConfig::start_swing_limit_deg>,
     .range = &ranges::kSwingLimitDeg,
     .tab = DriveTabPlace::Pair,
     .label = "Start swing limit",
     .decimals = 2,
     .step = 0.5,
     .commissioning = true},
    {.key = "jog_heartbeat_ms",
     .value = &field_ref<&DrivesConfig::jog_heartbeat_ms>,
     .range = &ranges::kJogHeartbeatMs},
    {.key = "rope_length_tolerance_m",
     .value = &field_ref<&DrivesConfig::rope_length_tolerance_m>,
     .range = &ranges::kRopeToleranceM,
     .commissioning = true},
    {.key = "tilt_limit_deg",
     .optional = &field_ref<&DrivesConfig::tilt_limit_deg>,
     .range = &ranges::kTiltLimitDeg,
     .tab = DriveTabPlace::Pair,
     .label = "Tilt limit",
     .decimals = 2,
     .step = 0.5,
     .commissioning = true},
};

// drives[i]: the numbers of every transport (turnaround_ms, RTU only, is the transport's).
constexpr NumberField<DriveConfig> kDriveRows[] = {
    {.key = "reply_timeout_ms",
     .value = &field_ref<&DriveConfig::reply_timeout_ms>,
     .range = &ranges::kReplyTimeoutMs},
    {.key = "connect_timeout_ms",
     .value = &field_ref<&DriveConfig::connect_timeout_ms>,
     .range = &ranges::kConnectTimeoutMs},
    {.key = "comm_loss_timeout_ms",
     .value = &field_ref<&DriveConfig::comm_loss_timeout_ms>,
     .range = &ranges::kCommLossTimeoutMs},
};

// drives[i].limits. The tab's per-trolley rows follow this order (their widgets are named
// "limit<row>_<trolley>").
constexpr NumberField<DriveLimits> kLimitsRows[] = {
    {.key = "travel_min_m",
     .value = &field_ref<&DriveLimits::travel_min_m>,
     .range = &ranges::kTravelM,
     .tab = DriveTabPlace::PerTrolley,
     .label = "Travel min [m]",
     .step = 0.5,
     .commissioning = true},
    {.key = "travel_max_m",
     .value = &field_ref<&DriveLimits::travel_max_m>,
     .range = &ranges::kTravelM,
     .tab = DriveTabPlace::PerTrolley,
     .label = "Travel max [m]",
     .step = 0.5,
     .commissioning = true},
    {.key = "max_speed_m_s",
     .value = &field_ref<&DriveLimits::max_speed_m_s>,
     .range = &ranges::kMaxSpeedMS,
     .tab = DriveTabPlace::PerTrolley,
     .label = "Max speed [m/s]",
     .step = 0.05,
     .commissioning = true},
    {.key = "max_acceleration_m_s2",
     .value = &field_ref<&DriveLimits::max_acceleration_m_s2>,
     .range = &ranges::kMaxAccelerationMS2,
     .tab = DriveTabPlace::PerTrolley,
     .label = "Max accel. [m/s²]",
     .step = 0.05,
     .commissioning = true},
    {.key = "tracking_error_limit_m",
     .value = &field_ref<&DriveLimits::tracking_error_limit_m>,
     .range = &ranges::kTrackingErrorLimitM,
     .tab = DriveTabPlace::PerTrolley,
     .label = "Tracking limit [m]",
     .step = 0.05,
     .commissioning = true},
    {.key = "jog_speed_m_s",
     .optional = &field_ref<&DriveLimits::jog_speed_m_s>,
     .range = &ranges::kJogSpeedMS,
     .tab = DriveTabPlace::PerTrolley,
     .label = "Jog speed [m/s]",
     .step = 0.05,
     .commissioning = true},
};

// drives[i].sim (transport "sim" only).
constexpr NumberField<SimDriveParams> kSimRows[] = {
    {.key = "initial_position_m",
     .value = &field_ref<&SimDriveParams::initial_position_m>,
     .range = &ranges::kSimPositionM},
    {.key = "max_speed_m_s",
     .value = &field_ref<&SimDriveParams::max_speed_m_s>,
     .range = &ranges::kSimSpeedMS},
    {.key = "max_acceleration_m_s2",
     .value = &field_ref<&SimDriveParams::max_acceleration_m_s2>,
     .range = &ranges::kSimAccelerationMS2},
    {.key = "quick_stop_deceleration_m_s2",
     .value = &field_ref<&SimDriveParams::quick_stop_deceleration_m_s2>,
     .range = &ranges::kSimAccelerationMS2},
    {.key = "position_gain_per_s",
     .value = &field_ref<&SimDriveParams::position_gain_per_s>,
     .range = &ranges::kSimGainPerS},
    {.key = "reference_speed_m_s",
     .value = &field_ref<&SimDriveParams::reference_speed_m_s>,
     .range = &ranges::kReferenceSpeedMS},
    {.key = "ramp_time_s",
     .value = &field_ref<&SimDriveParams::ramp_time_s>,
     .range = &ranges::kRampTimeS},
    {.key = "speed_lag_ms",
     .value = &field_ref<&SimDriveParams::speed_lag_ms>,
     .range = &ranges::kSpeedLagMs},
    {.key = "dead_time_ms",
     .value = &field_ref<&SimDriveParams::dead_time_ms>,
     .range = &ranges::kDeadTimeMs},
};

// drives[i].speed (speed-reference profiles). The tab shows them per trolley for those profiles.
constexpr NumberField<SpeedDrive> kSpeedRows[] = {
    {.key = "reference_speed_m_s",
     .value = &field_ref<&SpeedDrive::reference_speed_m_s>,
     .range = &ranges::kReferenceSpeedMS,
     .tab = DriveTabPlace::PerTrolley,
     .label = "Reference speed (100 %)",
     .step = 0.05},
    {.key = "ramp_time_s",
     .value = &field_ref<&SpeedDrive::ramp_time_s>,
     .range = &ranges::kRampTimeS,
     .tab = DriveTabPlace::PerTrolley,
     .label = "Ramp time",
     .step = 0.1},
    {.key = "speed_lag_ms",
     .value = &field_ref<&SpeedDrive::speed_lag_ms>,
     .range = &ranges::kSpeedLagMs,
     .tab = DriveTabPlace::PerTrolley,
     .label = "Speed lag",
     .step = 5},
    {.key = "dead_time_ms",
     .value = &field_ref<&SpeedDrive::dead_time_ms>,
     .range = &ranges::kDeadTimeMs,
     .tab = DriveTabPlace::PerTrolley,
     .label = "Dead time",
     .step = 5},
    {.key = "trim_gain_per_s",
     .value = &field_ref<&SpeedDrive::trim_gain_per_s>,
     .range = &ranges::kTrimGainPerS,
     .tab = DriveTabPlace::PerTrolley,
     .label = "Trim gain",
     .step = 0.1},
    {.key = "trim_max_m_s",
     .value = &field_ref<&SpeedDrive::trim_max_m_s>,
     .range = &ranges::kTrimMaxMS,
     .tab = DriveTabPlace::PerTrolley,
     .label = "Trim limit",
     .step = 0.01},
};

// drives[i].position_sensor's numbers beside its register layout.
constexpr NumberField<PositionSensor> kPositionSensorRows[] = {
    {.key = "offset_m",
     .value = &field_ref<&PositionSensor::offset_m>,
     .range = &ranges::kPositionOffsetM,
     .tab = DriveTabPlace::PerTrolley,
     .label = "Position offset",
     .step = 0.01},
};

// drives[i].rope_length (a hoist drive's): rope = direction * position + offset_m. The tab
// shows it in each hoist's column.
constexpr NumberField<RopeMapping> kRopeMappingRows[] = {
    {.key = "offset_m",
     .value = &field_ref<&RopeMapping::offset_m>,
     .range = &ranges::kPositionOffsetM,
     .tab = DriveTabPlace::PerTrolley,
     .label = "Rope offset [m]",
     .step = 0.01,
     .commissioning = true},
};

// drives[i].sim.faults (fault_code, an integer, is read beside them).
constexpr NumberField<FaultInjection> kFaultsRows[] = {
    {.key = "fault_at_s",
     .value = &field_ref<&FaultInjection::fault_at_s>,
     .range = &ranges::kFaultTimeS},
    {.key = "drop_link_at_s",
     .value = &field_ref<&FaultInjection::drop_link_at_s>,
     .range = &ranges::kFaultTimeS},
    {.key = "stall_at_s",
     .value = &field_ref<&FaultInjection::stall_at_s>,
     .range = &ranges::kFaultTimeS},
    {.key = "reply_delay_ms",
     .value = &field_ref<&FaultInjection::reply_delay_ms>,
     .range = &ranges::kReplyDelayMs},
    {.key = "reply_delay_from_s",
     .value = &field_ref<&FaultInjection::reply_delay_from_s>,
     .range = &ranges::kFaultTimeS},
};

}  // namespace

const std::span<const NumberField<DrivesConfig>> kTop{kTopRows};
const std::span<const NumberField<DriveConfig>> kDrive{kDriveRows};
const std::span<const NumberField<DriveLimits>> kLimits{kLimitsRows};
const std::span<const NumberField<SimDriveParams>> kSim{kSimRows};
const std::span<const NumberField<FaultInjection>> kFaults{kFaultsRows};
const std::span<const NumberField<SpeedDrive>> kSpeed{kSpeedRows};
const std::span<const NumberField<PositionSensor>> kPositionSensor{kPositionSensorRows};
const std::span<const NumberField<RopeMapping>> kRopeMapping{kRopeMappingRows};

}  // namespace dualcrane::drivers::fields

namespace dualcrane::drivers {
namespace {

template <class Owner>
void add_locked_changes(std::span<const NumberField<Owner>> rows, const Owner& before,
                        const Owner& after, const std::string& prefix,
                        std::vector<SettingChange>& out) {
  for (const NumberField<Owner>& f : rows) {
    if (!f.commissioning) continue;
    const std::optional<double> a = f.get(before), b = f.get(after);
    if (a != b) out.push_back({prefix + f.key, f.range->unit, a, b, {}});
  }
}

}  // namespace

std::vector<SettingChange> locked_setting_changes(const DrivesConfig& before,
                                                  const DrivesConfig& after) {
  std::vector<SettingChange> out;
  add_locked_changes(fields::kTop, before, after, "", out);
  // Hoist drives added or removed: the number of drives the controller moves changes.
  if (before.hoists.has_value() != after.hoists.has_value())
    out.push_back({"hoists", "", before.hoists ? 2.0 : 0.0, after.hoists ? 2.0 : 0.0, {}});
  const int n = std::min(before.drive_count(), after.drive_count());
  for (int i = 0; i < n; ++i) {
    const std::string p = after.path(i) + ".";
    add_locked_changes(fields::kLimits, before.drive(i).limits, after.drive(i).limits,
                       p + "limits.", out);
    if (DrivesConfig::is_hoist(i)) {
      const auto k = static_cast<std::size_t>(i - 2);
      const RopeMapping &a = (*before.hoists)[k].rope, &b = (*after.hoists)[k].rope;
      add_locked_changes(fields::kRopeMapping, a, b, p + "rope_length.", out);
      // The sign is the mapping's too (an integer, beside the table): reversed, the hoist
      // would pay out where the controller means to haul in.
      if (a.direction != b.direction)
        out.push_back({p + "rope_length.direction", "", a.direction, b.direction, {}});
    }
  }
  return out;
}

}  // namespace dualcrane::drivers
