// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <boost/asio/any_io_executor.hpp>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "dualcrane/drivers/cia402.hpp"
#include "dualcrane/drivers/drives_config.hpp"

// One trolley drive as the controller sees it, whatever carries the bytes (Modbus TCP, Modbus
// RTU, or the in-process simulator). Asynchronous on an Asio executor: every call must be made
// on that executor's thread, and every handler runs there later, never inside the call.
namespace dualcrane::drivers {

enum class DriveErrc {
  Ok,
  Timeout,       // no reply before the deadline
  LinkDown,      // connection closed / refused / serial device gone; reconnect() needed
  Exception,     // the drive answered with a Modbus exception
  Protocol,      // a reply that does not parse or does not match the request
  NotConnected,  // called before connect succeeded, or after close
  Cancelled,     // close() while the request was pending
  Refused,       // the drive did not reach the requested CiA 402 state
};
const char* to_string(DriveErrc e);  // "ok", "timeout", "link_down", ...

struct DriveResult {
  DriveErrc code = DriveErrc::Ok;
  std::string message;              // human words, e.g. "exception 02 ILLEGAL DATA ADDRESS"
  std::uint8_t exception_code = 0;  // for DriveErrc::Exception
  bool ok() const { return code == DriveErrc::Ok; }
};

struct DriveFeedback {
  std::uint16_t status_word = 0;
  cia402::State state = cia402::State::Unknown;
  std::uint16_t fault_code = 0;
  double position_m = 0;
  double velocity_m_s = 0;
  // The target position the drive holds, read back when the register map puts it in the
  // feedback read (the default map does): a target we did not write means another master.
  std::optional<double> target_position_m;
  // Likewise the velocity feed-forward or speed reference it holds [m/s], where the feedback read
  // spans it (the default map's 4-5; a converter's process data, RegisterMap::process_data).
  std::optional<double> reference_m_s;
  // The communication-loss watchdog the drive holds [s], read back likewise (default map:
  // register 11, read with the feedback): one that changes while we run was changed by
  // someone else, and would leave the trolleys without a watchdog should this process die.
  std::optional<double> comm_timeout_s;
  // The control word the drive holds, read back likewise (default map: register 0, with the
  // feedback): while the drives follow us it is the word this controller wrote last.
  std::optional<std::uint16_t> control_word;
  // The rope's angle from the vertical [rad], when the drive has a swing sensor configured.
  std::optional<double> swing_rad;
  // This crane's hook load [N], when the drive has a hook_load register configured.
  std::optional<double> hook_load_n;
  // This crane's rope length [m], when the drive has a rope_length_sensor configured.
  std::optional<double> rope_length_m;
  // The converter's ramp time [s] as read on connecting, where the map has a ramp_time register.
  std::optional<double> ramp_time_s;
  // The converter's own fieldbus-loss function as read on connecting, where the map has its
  // parameters (registers.comm_loss_action / comm_loss_time): the action code and the time [s].
  std::optional<std::uint16_t> comm_loss_action;
  std::optional<double> comm_loss_time_s;
};

using DoneHandler = std::function<void(const DriveResult&)>;
using FeedbackHandler = std::function<void(const DriveResult&, const DriveFeedback&)>;

// Urgent requests (quick stop) go ahead of everything queued on a shared link.
enum class Priority { Normal, Urgent };

class TrolleyDrive {
 public:
  explicit TrolleyDrive(boost::asio::any_io_executor ex) : ex_(std::move(ex)) {}
  virtual ~TrolleyDrive() = default;
  TrolleyDrive(const TrolleyDrive&) = delete;
  TrolleyDrive& operator=(const TrolleyDrive&) = delete;

  virtual const DriveConfig& config() const = 0;
  const std::string& name() const { return config().name; }
  boost::asio::any_io_executor executor() const { return ex_; }

  // Opens the link (within config().connect_timeout_ms). Calling it again after a link loss is
  // the explicit reconnect; nothing reconnects on its own.
  virtual void async_connect(DoneHandler h) = 0;
  // Closes the link; pending handlers complete with Cancelled.
  virtual void close() = 0;
  virtual bool is_connected() const = 0;

  // Writes the control word: the drive profile's word for a DriveCommand (ControllerCore
  // encodes it, drive_profile.hpp).
  virtual void async_write_control(std::uint16_t control_word, DoneHandler h,
                                   Priority p = Priority::Normal) = 0;
  // Target position [m] and velocity feed-forward [m/s] in one request where the map allows.
  virtual void async_write_setpoint(double position_m, double velocity_m_s, DoneHandler h) = 0;
  // The drive's communication-loss watchdog [s]; completes Ok at once when the map has none.
  virtual void async_write_comm_timeout(double timeout_s, DoneHandler h) = 0;
  // Status word (decoded), fault code, actual position and velocity; then, when the drive has a
  // swing sensor, its angle, and with a hook_load register, the hook load (a failed sensor or
  // hook load read fails the whole feedback read).
  virtual void async_read_feedback(FeedbackHandler h) = 0;

 private:
  boost::asio::any_io_executor ex_;
};

using TrolleyDrivePtr = std::shared_ptr<TrolleyDrive>;

}  // namespace dualcrane::drivers
