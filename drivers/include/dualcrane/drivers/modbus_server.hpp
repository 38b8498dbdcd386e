// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <boost/asio/io_context.hpp>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>

#include "dualcrane/drivers/drive_model.hpp"
#include "dualcrane/drivers/modbus.hpp"

// Modbus servers (TCP and RTU) that expose DriveModels as unit ids: the body of
// dualcrane-drivesim, also used in-process by the tests and the benchmark.
namespace dualcrane::drivers {

using UnitMap = std::map<std::uint8_t, std::shared_ptr<DriveModel>>;
// Time base handed to the models (seconds); steady clock by default.
using ClockFn = std::function<double()>;

struct ServerStats {
  std::uint64_t connections = 0, requests = 0, exceptions = 0, dropped = 0;
  std::uint64_t busy = 0;  // writes refused with exception 06 (single master)
};

struct TcpServerOptions {
  // Each unit accepts writes (FC06, FC16) from one connection only: the first connection that
  // writes to it owns it until that connection closes. Writes from any other connection get
  // exception 06 SERVER DEVICE BUSY; reads are answered for every connection.
  bool single_master = false;
  // Ownership changes and refused writes in words (called on the io thread); none when empty.
  std::function<void(const std::string&)> log;
};

class ModbusTcpServer {
 public:
  // Binds at once (throws boost::system::system_error when it cannot); port 0 picks a free one.
  ModbusTcpServer(boost::asio::io_context& io, const std::string& host, std::uint16_t port,
                  UnitMap units, ClockFn clock = {}, TcpServerOptions options = {});
  ~ModbusTcpServer();
  std::uint16_t port() const;  // the bound port
  void close();                // stop accepting and drop every connection
  ServerStats stats() const;

  struct Impl;

 private:
  std::shared_ptr<Impl> impl_;
};

class ModbusRtuServer {
 public:
  // Opens the serial device (throws when it cannot).
  ModbusRtuServer(boost::asio::io_context& io, const std::string& device,
                  const modbus::SerialFormat& format, UnitMap units, ClockFn clock = {});
  ~ModbusRtuServer();
  void close();
  ServerStats stats() const;

  struct Impl;

 private:
  std::shared_ptr<Impl> impl_;
};

// Models ticking in the background so that motion, watchdogs and injected faults progress
// between requests (every `period`, on `io`).
class ModelTicker {
 public:
  ModelTicker(boost::asio::io_context& io, UnitMap units, std::chrono::microseconds period,
              ClockFn clock = {});
  ~ModelTicker();
  void stop();

  struct Impl;

 private:
  std::shared_ptr<Impl> impl_;
};

}  // namespace dualcrane::drivers
