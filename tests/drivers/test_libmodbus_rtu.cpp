// SPDX-License-Identifier: GPL-3.0-or-later
// libmodbus as the independent peer over Modbus RTU through a socat pty pair.
#include <gtest/gtest.h>
#include <modbus.h>

#include <atomic>
#include <cerrno>

#include "dualcrane/drivers/modbus_client.hpp"
#include "dualcrane/drivers/simulated_drive.hpp"
#include "io_thread.hpp"
#include "server_rig.hpp"
#include "test_support.hpp"

using namespace dualcrane::drivers;
using cia402::State;

namespace {

class LibmodbusRtuServer {
 public:
  LibmodbusRtuServer(const std::string& device, int unit) {
    ctx_ = modbus_new_rtu(device.c_str(), 115200, 'E', 8, 1);
    map_ = modbus_mapping_new(0, 0, 12, 0);
    modbus_set_slave(ctx_, unit);
    ok = modbus_connect(ctx_) == 0;
    thread_ = std::thread([this] {
      modbus_set_indication_timeout(ctx_, 0, 100000);
      std::uint8_t q[MODBUS_RTU_MAX_ADU_LENGTH];
      while (!stop_) {
        const int rc = modbus_receive(ctx_, q);
        if (rc > 0) modbus_reply(ctx_, q, rc, map_);
      }
    });
  }
  ~LibmodbusRtuServer() {
    stop_ = true;
    thread_.join();
    modbus_close(ctx_);
    modbus_free(ctx_);
    modbus_mapping_free(map_);
  }
  std::uint16_t* regs() { return map_->tab_registers; }
  bool ok = false;

 private:
  modbus_t* ctx_ = nullptr;
  modbus_mapping_t* map_ = nullptr;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

// Our simulator's server for both drives at the pty end `device`, 115200 baud, running.
// The simulated drives (units 1 and 2) served over RTU, 115200 8E1, on one end of a socat pty
// pair (pty.a), for a master on the other (pty.b); serving only once the pair is up.
struct ServedBus {
  ServedBus() {
    if (!pty.ok()) return;
    modbus::SerialFormat f;
    f.baud = 115200;
    srv.listen_rtu(pty.a, f);
    srv.run();
  }
  test::PtyPair pty;
  test::ServerRig srv{test::sim_params(6.0)};
};

SerialEndpoint endpoint(const std::string& device) {
  SerialEndpoint e;
  e.device = device;
  e.format.baud = 115200;
  e.format.parity = 'E';
  return e;
}

DriveConfig rtu_drive(const std::string& device, std::uint8_t unit) {
  DriveConfig d;
  d.name = "trolley" + std::to_string(unit);
  d.transport = Transport::Rtu;
  d.serial = endpoint(device);
  d.unit_id = unit;
  d.reply_timeout_ms = 300;
  return d;
}

}  // namespace

TEST(LibmodbusRtu, OurClientAgainstLibmodbusServer) {
  if (!test::have_program("socat")) GTEST_SKIP() << "socat is not installed";
  test::PtyPair pty;
  ASSERT_TRUE(pty.ok()) << pty.error;
  LibmodbusRtuServer server(pty.a, 1);
  ASSERT_TRUE(server.ok);
  test::IoThread io;
  auto link = make_rtu_link(io.ex(), endpoint(pty.b));
  auto drive = make_modbus_drive(io.ex(), rtu_drive(pty.b, 1), link);
  ASSERT_TRUE(io.call([&](DoneHandler h) { drive->async_connect(h); }).ok());

  const auto w = io.call([&](DoneHandler h) { drive->async_write_setpoint(-2.0, 0.5, h); });
  ASSERT_TRUE(w.ok()) << w.message;
  // -2000000 um = 0xFFE17B80, 500000 um/s = 0x0007A120.
  EXPECT_EQ(server.regs()[2], 0xFFE1);
  EXPECT_EQ(server.regs()[3], 0x7B80);
  EXPECT_EQ(server.regs()[4], 0x0007);
  EXPECT_EQ(server.regs()[5], 0xA120);
  ASSERT_TRUE(io.call([&](DoneHandler h) { drive->async_write_control(0x0080, h); }).ok());
  EXPECT_EQ(server.regs()[0], 0x0080);

  server.regs()[1] = 0x0008;  // fault
  server.regs()[10] = 0x8611;
  const auto [r, fb] = io.read(*drive);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_EQ(fb.state, State::Fault);
  EXPECT_EQ(fb.fault_code, 0x8611);

  auto cfg = rtu_drive(pty.b, 1);
  cfg.registers.fault_code->address = 30;
  auto bad = make_modbus_drive(io.ex(), cfg, link);
  const auto [e, fb2] = io.read(*bad);
  EXPECT_EQ(e.code, DriveErrc::Exception);
  EXPECT_NE(e.message.find("ILLEGAL DATA ADDRESS"), std::string::npos) << e.message;

  EXPECT_EQ(link->stats().protocol_errors, 0u);
  io.close(link, bad, drive);
}

TEST(LibmodbusRtu, LibmodbusClientAgainstOurServer) {
  if (!test::have_program("socat")) GTEST_SKIP() << "socat is not installed";
  ServedBus bus;
  ASSERT_TRUE(bus.pty.ok()) << bus.pty.error;
  const auto& srv = bus.srv;

  modbus_t* ctx = modbus_new_rtu(bus.pty.b.c_str(), 115200, 'E', 8, 1);
  ASSERT_NE(ctx, nullptr);
  ASSERT_EQ(modbus_connect(ctx), 0) << modbus_strerror(errno);
  modbus_set_slave(ctx, 2);
  std::uint16_t regs[12] = {};
  ASSERT_EQ(modbus_read_registers(ctx, 0, 12, regs), 12) << modbus_strerror(errno);
  EXPECT_EQ(cia402::decode(regs[1]), State::SwitchOnDisabled);
  EXPECT_EQ(regs[6], 0x005B);
  EXPECT_EQ(regs[7], 0x8D80);
  ASSERT_EQ(modbus_write_register(ctx, 0, cia402::kShutdown), 1);
  EXPECT_EQ(srv.models[1]->status(sim_clock_now()).state, State::ReadyToSwitchOn);
  EXPECT_EQ(srv.models[0]->status(sim_clock_now()).state, State::SwitchOnDisabled);
  const std::uint16_t sp[4] = {0x0000, 0x03E8, 0x0000, 0x0000};
  ASSERT_EQ(modbus_write_registers(ctx, 2, 4, sp), 4);
  EXPECT_DOUBLE_EQ(srv.models[1]->status(sim_clock_now()).target_position_m, 0.001);
  errno = 0;
  EXPECT_EQ(modbus_read_registers(ctx, 40, 2, regs), -1);
  EXPECT_EQ(errno, EMBXILADD);
  modbus_close(ctx);
  modbus_free(ctx);
}

TEST(RtuLink, AbsentUnitTimesOutAndTheBusRecovers) {
  if (!test::have_program("socat")) GTEST_SKIP() << "socat is not installed";
  ServedBus bus;
  ASSERT_TRUE(bus.pty.ok()) << bus.pty.error;
  const std::string& device = bus.pty.b;
  test::IoThread io;
  auto link = make_rtu_link(io.ex(), endpoint(device));
  auto one = make_modbus_drive(io.ex(), rtu_drive(device, 1), link);
  auto five = make_modbus_drive(io.ex(), rtu_drive(device, 5), link);
  ASSERT_TRUE(io.call([&](DoneHandler h) { one->async_connect(h); }).ok());
  // Unit 5 is not on this bus: silence, then a timeout.
  const auto [t, fb] = io.read(*five);
  EXPECT_EQ(t.code, DriveErrc::Timeout) << t.message;
  // The shared bus carries on for the drives that are there.
  const auto [r, fb1] = io.read(*one);
  EXPECT_TRUE(r.ok()) << r.message;
  EXPECT_EQ(fb1.state, State::SwitchOnDisabled);
  EXPECT_EQ(link->stats().timeouts, 1u);
  io.close(link, five, one);
}
