// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <array>
#include <boost/asio/any_io_executor.hpp>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "dualcrane/drivers/drives_config.hpp"
#include "dualcrane/drivers/modbus.hpp"
#include "dualcrane/drivers/simulated_crane.hpp"
#include "dualcrane/drivers/trolley_drive.hpp"

// A Modbus client link over Boost.Asio: one TCP connection or one serial port, one request in
// flight at a time (RTU is a half-duplex bus; on TCP it keeps replies in order with no need for
// server-side pipelining), a deadline on every operation, and urgent requests jumping the queue.
namespace dualcrane::drivers {

struct LinkStats {
  std::uint64_t requests = 0, replies = 0, timeouts = 0, exceptions = 0, protocol_errors = 0,
                stale_replies = 0;
};

class ModbusLink {
 public:
  using ReplyHandler = std::function<void(const DriveResult&, const modbus::Response&)>;

  virtual ~ModbusLink() = default;
  virtual void async_open(std::chrono::milliseconds timeout, DoneHandler h) = 0;
  virtual void close() = 0;
  virtual bool is_open() const = 0;
  // Sends `req` to `unit`, completes with the decoded response, a Modbus exception, Timeout
  // after `timeout`, or LinkDown.
  virtual void async_request(std::uint8_t unit, const modbus::Request& req,
                             std::chrono::milliseconds timeout, ReplyHandler h,
                             Priority p = Priority::Normal) = 0;
  virtual LinkStats stats() const = 0;
  virtual std::string describe() const = 0;  // "tcp 127.0.0.1:1502", "rtu /dev/pts/3 115200 8E1"
};
using ModbusLinkPtr = std::shared_ptr<ModbusLink>;

ModbusLinkPtr make_tcp_link(boost::asio::any_io_executor ex, TcpEndpoint ep);
ModbusLinkPtr make_rtu_link(boost::asio::any_io_executor ex, SerialEndpoint ep);

// A trolley drive spoken to with FC03/FC06/FC16 through `link` using cfg.registers. Several
// drives may share one link (an RTU bus with unit ids 1 and 2).
TrolleyDrivePtr make_modbus_drive(boost::asio::any_io_executor ex, DriveConfig cfg,
                                  ModbusLinkPtr link);

// Builds the drive for cfg.transport: a SimulatedDrive, or a Modbus drive with its own TCP link
// (one connection per drive, so a slow drive cannot delay the other's setpoint), or on an RTU
// link shared with the other drive when both name the same device.
class DriveFactory {
 public:
  // `plant`: the crane behind simulated drives (default: the paper's crane, SimPlant{}).
  explicit DriveFactory(boost::asio::any_io_executor ex, std::optional<SimPlant> plant = {})
      : ex_(std::move(ex)), sim_plant_(std::move(plant)) {}
  // `index` 0 or 1 (trolley 1 or 2): two simulated drives of one factory get one simulated
  // crane behind them once both are made; -1 makes a drive on its own (no crane: its swing
  // registers answer exception 02).
  // With hoist drives (index 2 and 3, crane 1's and crane 2's), set first: the crane goes
  // behind all four once all are made, its ropes on the hoists' positions through `ropes`.
  TrolleyDrivePtr make(const DriveConfig& cfg, int index = -1);
  void set_hoist_ropes(const std::array<RopeMapping, 2>& ropes) { hoist_ropes_ = ropes; }

 private:
  boost::asio::any_io_executor ex_;
  std::optional<SimPlant> sim_plant_;
  std::optional<std::array<RopeMapping, 2>> hoist_ropes_;
  std::array<std::shared_ptr<DriveModel>, 4> sim_models_;
  std::vector<std::pair<std::string, ModbusLinkPtr>> rtu_links_;
};

}  // namespace dualcrane::drivers
