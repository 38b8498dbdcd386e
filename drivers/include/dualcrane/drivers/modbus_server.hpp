// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <boost/asio/io_context.hpp>
#include <chrono>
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
  std::uint64_t busy = 0;           // writes refused with exception 06 (single master)
  std::uint64_t refused = 0;        // TCP connections closed at once: max_connections were open
  std::uint64_t timed_out = 0;      // TCP connections closed by the idle or the frame timeout
  std::uint64_t accept_errors = 0;  // failed accepts (EMFILE...), each retried after a backoff
  std::uint64_t read_errors = 0;    // RTU: failed serial reads and reopens, each retried
};

struct TcpServerOptions {
  // Each unit accepts writes (FC06, FC16) from one connection only: the first connection that
  // writes to it owns it until that connection closes. Writes from any other connection get
  // exception 06 SERVER DEVICE BUSY; reads are answered for every connection.
  bool single_master = false;
  // Connections open at once; one more is accepted and closed at once (stats().refused), so
  // idle clients cannot use up the process's file descriptors. 0: no cap.
  std::size_t max_connections = 32;
  // A connection that sends no complete request for this long is closed (measured from the
  // connection or the last reply; a peer that does not read its reply counts as idle too).
  // 0: never.
  std::chrono::milliseconds idle_timeout{60'000};
  // A frame begun (MBAP header or body partly received) and not finished within this is closed:
  // a client trickling bytes cannot hold a connection for the whole idle timeout. 0: never.
  std::chrono::milliseconds frame_timeout{2'000};
  // Ownership changes, refused writes and refused or timed-out connections in words (called on
  // the io thread); none when empty.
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
  // Opens the serial device (throws when it cannot). A read error later (the device unplugged,
  // the pty's other side gone) does not end serving: it is reported once through `log`, then
  // the device is reopened after a backoff (100 ms doubling to 1 s) until it reads again.
  ModbusRtuServer(boost::asio::io_context& io, const std::string& device,
                  const modbus::SerialFormat& format, UnitMap units, ClockFn clock = {},
                  std::function<void(const std::string&)> log = {});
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
