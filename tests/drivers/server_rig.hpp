// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// dualcrane-drivesim's server code running in the test process on its own io thread.

#include <boost/asio/executor_work_guard.hpp>
#include <boost/asio/io_context.hpp>
#include <thread>

#include "dualcrane/drivers/modbus_server.hpp"

namespace dualcrane::drivers::test {

class ServerRig {
 public:
  explicit ServerRig(std::array<SimDriveParams, 2> params) {
    for (std::size_t i = 0; i < 2; ++i) {
      models[i] = std::make_shared<DriveModel>(params[i]);
      units[static_cast<std::uint8_t>(i + 1)] = models[i];
    }
    ticker = std::make_unique<ModelTicker>(io, units, std::chrono::milliseconds(1));
  }
  void listen_tcp(TcpServerOptions options = {}) {
    tcp =
        std::make_unique<ModbusTcpServer>(io, "127.0.0.1", 0, units, ClockFn{}, std::move(options));
  }
  void listen_rtu(const std::string& device, const modbus::SerialFormat& f,
                  std::function<void(const std::string&)> log = {}) {
    rtu = std::make_unique<ModbusRtuServer>(io, device, f, units, ClockFn{}, std::move(log));
  }
  void run() {
    thread = std::thread([this] { io.run(); });
  }
  ~ServerRig() {
    if (tcp) tcp->close();
    if (rtu) rtu->close();
    if (ticker) ticker->stop();
    work.reset();
    if (thread.joinable()) thread.join();
  }

  boost::asio::io_context io;
  boost::asio::executor_work_guard<boost::asio::io_context::executor_type> work{io.get_executor()};
  std::array<std::shared_ptr<DriveModel>, 2> models;
  UnitMap units;
  std::unique_ptr<ModelTicker> ticker;
  std::unique_ptr<ModbusTcpServer> tcp;
  std::unique_ptr<ModbusRtuServer> rtu;
  std::thread thread;
};

inline std::array<SimDriveParams, 2> sim_params(double spacing = 6.0) {
  std::array<SimDriveParams, 2> p;
  for (auto& x : p) {
    x.max_speed_m_s = 4;
    x.max_acceleration_m_s2 = 4;
    x.quick_stop_deceleration_m_s2 = 3;
  }
  p[1].initial_position_m = spacing;
  return p;
}

}  // namespace dualcrane::drivers::test
