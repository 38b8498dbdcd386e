// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstdint>
#include <deque>
#include <functional>
#include <mutex>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "dualcrane/drivers/cia402.hpp"
#include "dualcrane/drivers/drive_profile.hpp"
#include "dualcrane/drivers/register_map.hpp"

// The simulated trolley drive: a CiA 402 state machine, a trolley that follows position +
// velocity setpoints under its own speed and acceleration limits, the communication-loss
// watchdog, and injectable faults. One model serves both the in-process simulated drive and
// the Modbus server of dualcrane-drivesim, so both behave identically.
namespace dualcrane::drivers {

// Faults to inject, timed from the moment the drive first reaches operation enabled (so
// "at 3 s" means 3 s into the armed run, whenever the operator arms). Negative = never.
struct FaultInjection {
  double fault_at_s = -1;
  std::uint16_t fault_code = 0x2310;  // continuous over-current
  double drop_link_at_s = -1;         // link goes silent (no replies, TCP connections closed)
  double stall_at_s = -1;             // trolley blocked mechanically: stops moving, no fault
  double reply_delay_ms = 0;          // every reply delayed by this much
  double reply_delay_from_s = -1;     // delay only from this time on (< 0: always)
};

struct SimDriveParams {
  double initial_position_m = 0.0;
  double max_speed_m_s = 2.0;  // the drive's own limits (hardware, not the controller's)
  double max_acceleration_m_s2 = 2.0;
  double quick_stop_deceleration_m_s2 = 2.0;
  double position_gain_per_s = 30.0;  // position loop on top of the velocity feed-forward
  double comm_loss_timeout_s = 0.0;   // power-on value of register 11 (0 = watchdog off)
  // Where the profile's watchdog is the drive's own parameter (ABB 58.14/58.16): the action it
  // takes (a code of DriveProfile::comm_loss_actions; one that does not stop leaves the trolley
  // on its last reference) and, in comm_loss_timeout_s, the time it waits. Served read-only.
  std::uint16_t comm_loss_action = 1;
  // A speed-reference profile's converter: its reference speed (100 % of the reference word, the
  // speed its ramp time is measured to), its ramp (0 = the acceleration limit alone), the speed
  // loop's first-order lag and the dead time from reference to motion.
  double reference_speed_m_s = 1.0;
  double ramp_time_s = 0.0;
  double speed_lag_ms = 0.0;
  double dead_time_ms = 0.0;
  // The converter's motor slip, which grows with the load it pulls: slip_pct percent of the
  // speed at rated_load_n, in proportion to load_n (this trolley's crane's hook load, the
  // payload's weight on it). 0 = none.
  double slip_pct = 0.0;
  double load_n = 0.0, rated_load_n = 1.0;
  double slip_fraction() const { return slip_pct * 1e-2 * load_n / rated_load_n; }
  FaultInjection faults;
};

// Fault codes the model raises itself.
inline constexpr std::uint16_t kFaultCommunicationLoss = 0x8130;  // heartbeat / life guard

// Thread-safe: every member locks; time `t` is seconds on any monotonic clock the caller keeps
// consistent (steady_clock in the servers, a fake clock in tests).
class DriveModel {
 public:
  // `profile` decides how the control word is read and the status word written, and whether
  // the trolley follows position setpoints (a servo drive) or a speed reference (a converter:
  // its ramp, dead time and speed-loop lag from `p`).
  explicit DriveModel(SimDriveParams p = {}, RegisterMap map = RegisterMap::defaults(),
                      ProfileId profile = ProfileId::Cia402Csp);

  // Integrates the motion and runs the watchdog and fault timeline up to `t`.
  void advance(double t);

  // Register access for the Modbus server. Returns the Modbus exception code (0 = ok): 02 for
  // addresses outside the map, 03 for values the register cannot take, 04 when the swing
  // sensors cannot be read (the simulated crane failed). Writes count as communication for the
  // watchdog. With a swing source set, the swing sensor and hook load registers
  // (swing_sensor_registers()) are served too; a read touching them asks the source first, without
  // this drive's lock.
  std::uint8_t read_registers(double t, std::uint16_t address, std::uint16_t count,
                              std::vector<std::uint16_t>& out);
  std::uint8_t write_registers(double t, std::uint16_t address,
                               std::span<const std::uint16_t> values);

  // The crane behind the trolley (SimulatedCrane::bind sets both).
  // The motion tap is called after every integration substep with the trolley's time, position
  // and velocity, under this drive's lock (so it must never call back into a drive), and once
  // at once on being set when the drive has a time already.
  using MotionTap = std::function<void(double t, double x_m, double v_m_s)>;
  void set_motion_tap(MotionTap tap);
  struct SwingReading {
    bool ok = false;
    double rope_rad = 0;       // this trolley's rope from the vertical
    double tilt_rad = 0;       // the payload's tilt theta3
    double hook_load_n = 0;    // this trolley's crane's hook load (its rope's tension) [N]
    double rope_length_m = 0;  // this trolley's crane's rope length [m]
    std::string error;         // why not, when !ok
  };
  // Called without this drive's lock, so the source may advance both drives to `t` first.
  using SwingSource = std::function<SwingReading(double t)>;
  void set_swing_source(SwingSource source);
  bool has_swing_source();

  // Typed access for the in-process simulated drive.
  void write_control(double t, std::uint16_t control_word);
  void write_setpoint(double t, double position_m, double velocity_m_s);
  void write_comm_timeout(double t, double timeout_s);

  struct Status {
    std::uint16_t status_word = 0;
    cia402::State state = cia402::State::SwitchOnDisabled;
    std::uint16_t fault_code = 0;
    double position_m = 0, velocity_m_s = 0;
    double target_position_m = 0, target_velocity_m_s = 0;
    double comm_timeout_s = 0;       // the communication-loss watchdog as written (0 = off)
    std::uint16_t control_word = 0;  // as written last
  };
  Status status(double t);

  // Fault timeline as seen by the transports (reply suppression, delay).
  bool link_dropped(double t);
  double reply_delay_s(double t);

  // Runtime injection (tests, GUI "inject fault" menu, MockLink style).
  void inject_fault(double t, std::uint16_t code);
  // The drive's own quick stop (its panel's stop key, a safety input): an enabled drive goes to
  // quick stop active while its control word register keeps what the master wrote.
  void local_quick_stop(double t);
  void set_stalled(bool stalled);
  // Taken over at the drive's own panel: the remote bit clears and the master's control words
  // are ignored until it is handed back.
  void set_local_control(bool local);
  void set_link_dropped(bool dropped);
  void set_reply_delay_ms(double ms);

  // Counters for tests and benchmarks.
  struct Counters {
    std::uint64_t setpoint_writes = 0;  // writes touching the target position/velocity
    std::uint64_t control_writes = 0;
    std::uint64_t reads = 0;
    std::optional<double> last_quick_stop_t;  // when the latest quick stop command arrived
    // The first quick stop since the drive last entered operation enabled: when this run's
    // stop reached the drive.
    std::optional<double> first_quick_stop_t;
    std::optional<double> last_setpoint_t;
  };
  Counters counters();
  // Keeps the arrival time of every setpoint write (benchmarks pair them across drives).
  void record_setpoint_times(bool on);
  std::vector<double> setpoint_times();
  const RegisterMap& map() const { return map_; }
  // What a master's feedback read of this map covers (RegisterMap::feedback_blocks), once.
  const std::vector<RegisterBlock>& feedback_blocks() const { return feedback_blocks_; }
  const DriveProfile& profile() const { return profile_; }
  const SimDriveParams& params() const { return p_; }

 private:
  // The fields a master may write, and the value each holds now.
  enum class WriteTarget { ControlWord, TargetPosition, TargetVelocity, CommTimeout };
  struct Writable {
    const RegisterField* f;
    WriteTarget what;
  };
  std::vector<Writable> writable_locked() const;
  double written_value_locked(WriteTarget what) const;
  // The trolley's position as an external encoder at kPositionEncoderRegister, served where the
  // map leaves those registers free.
  bool encoder_served() const {
    return !map_.maps(kPositionEncoderRegister) && !map_.maps(kPositionEncoderRegister + 1u);
  }
  RegisterField encoder_field() const {
    return {kPositionEncoderRegister, 32, true, map_.word_order(), kPositionEncoderScale};
  }
  void advance_locked(double t);
  double position_loop_accel(double now, double dt) const;
  double converter_accel(double now, double dt);
  void apply_command(double t, DriveCommand c);
  void control_locked(double t, std::uint16_t cw);
  void fault_locked(double t, std::uint16_t code);
  void touch_locked(double t);
  double since_enable(double t) const;
  bool comm_loss_stops() const;

  std::mutex mu_;
  SimDriveParams p_;
  RegisterMap map_;
  std::vector<RegisterBlock> feedback_blocks_;
  const DriveProfile& profile_;
  cia402::State state_ = cia402::State::SwitchOnDisabled;
  std::uint16_t last_control_ = 0;
  std::uint16_t fault_code_ = 0;
  double t_ = 0;
  bool t_valid_ = false;
  double x_ = 0, v_ = 0;
  double target_x_ = 0, target_v_ = 0, target_t_ = 0;
  double comm_timeout_s_ = 0;
  double last_write_t_ = 0;
  std::optional<double> enabled_at_;
  bool stalled_ = false, stall_fired_ = false, fault_fired_ = false;
  bool link_dropped_ = false;
  bool local_control_ = false;
  // The converter: the speed references written (time, value) for the dead time, and the ramp
  // generator's output.
  std::deque<std::pair<double, double>> references_;
  double ramp_v_ = 0;
  double loop_v_ = 0;  // the speed loop's output, before the slip
  double reply_delay_ms_ = 0;
  Counters counters_;
  MotionTap tap_;
  SwingSource swing_;
  bool record_times_ = false;
  std::vector<double> setpoint_times_;
};

}  // namespace dualcrane::drivers
