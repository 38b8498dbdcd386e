// SPDX-License-Identifier: GPL-3.0-or-later
// libmodbus as the independent peer over loopback TCP: our client against its server, and its
// client against our drive simulator's server.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <modbus.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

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

// libmodbus server on an OS-chosen loopback port, serving 12 holding registers to one client.
class LibmodbusTcpServer {
 public:
  LibmodbusTcpServer() {
    ctx_ = modbus_new_tcp("127.0.0.1", 0);
    map_ = modbus_mapping_new(0, 0, 12, 0);
    listen_fd_ = modbus_tcp_listen(ctx_, 1);
    sockaddr_in a{};
    socklen_t len = sizeof a;
    ::getsockname(listen_fd_, reinterpret_cast<sockaddr*>(&a), &len);
    port = ntohs(a.sin_port);
    thread_ = std::thread([this] {
      int fd = listen_fd_;
      if (modbus_tcp_accept(ctx_, &fd) < 0) return;
      modbus_set_indication_timeout(ctx_, 5, 0);
      std::uint8_t q[MODBUS_TCP_MAX_ADU_LENGTH];
      for (;;) {
        const int rc = modbus_receive(ctx_, q);
        if (rc > 0) {
          modbus_reply(ctx_, q, rc, map_);
        } else if (rc == -1) {
          break;  // client gone
        }
      }
    });
  }
  ~LibmodbusTcpServer() {
    if (thread_.joinable()) thread_.join();
    ::close(listen_fd_);
    modbus_close(ctx_);
    modbus_free(ctx_);
    modbus_mapping_free(map_);
  }
  std::uint16_t* regs() { return map_->tab_registers; }
  std::uint16_t port = 0;

 private:
  modbus_t* ctx_ = nullptr;
  modbus_mapping_t* map_ = nullptr;
  int listen_fd_ = -1;
  std::thread thread_;
};

DriveConfig tcp_drive(std::uint16_t port) {
  DriveConfig d;
  d.name = "trolley1";
  d.transport = Transport::Tcp;
  d.tcp = {"127.0.0.1", port};
  d.unit_id = 1;
  d.reply_timeout_ms = 500;
  return d;
}

}  // namespace

TEST(LibmodbusTcp, OurClientAgainstLibmodbusServer) {
  LibmodbusTcpServer server;
  ASSERT_GT(server.port, 0);
  test::IoThread io;
  auto link = make_tcp_link(io.ex(), {"127.0.0.1", server.port});
  auto drive = make_modbus_drive(io.ex(), tcp_drive(server.port), link);
  ASSERT_TRUE(io.call([&](DoneHandler h) { drive->async_connect(h); }).ok());

  // FC16 of target position + velocity in one request, int32 high word first, micrometres.
  const auto w = io.call([&](DoneHandler h) { drive->async_write_setpoint(1.5, -0.25, h); });
  ASSERT_TRUE(w.ok()) << w.message;
  EXPECT_EQ(server.regs()[2], 0x0016);
  EXPECT_EQ(server.regs()[3], 0xE360);
  EXPECT_EQ(server.regs()[4], 0xFFFC);
  EXPECT_EQ(server.regs()[5], 0x2F70);

  // FC06 of the control word.
  ASSERT_TRUE(io.call([&](DoneHandler h) { drive->async_write_control(0x000F, h); }).ok());
  EXPECT_EQ(server.regs()[0], 0x000F);
  ASSERT_TRUE(io.call([&](DoneHandler h) { drive->async_write_comm_timeout(0.25, h); }).ok());
  EXPECT_EQ(server.regs()[11], 250);

  // FC03 of status, positions and fault code, decoded.
  server.regs()[1] = 0x0627;
  server.regs()[6] = 0x00BC;
  server.regs()[7] = 0x614E;
  server.regs()[8] = 0xFFFF;
  server.regs()[9] = 0xFC18;  // -1000 um/s
  server.regs()[10] = 0x2310;
  const auto [r, fb] = io.read(*drive);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_EQ(fb.state, State::OperationEnabled);
  EXPECT_DOUBLE_EQ(fb.position_m, 12.345678);
  EXPECT_DOUBLE_EQ(fb.velocity_m_s, -0.001);
  EXPECT_EQ(fb.fault_code, 0x2310);

  // A map pointing past the server's registers: exception 02, by name.
  auto cfg = tcp_drive(server.port);
  cfg.registers.actual_position->address = 20;
  auto bad = make_modbus_drive(io.ex(), cfg, link);
  const auto [e, fb2] = io.read(*bad);
  EXPECT_EQ(e.code, DriveErrc::Exception);
  EXPECT_EQ(e.exception_code, 0x02);
  EXPECT_NE(e.message.find("ILLEGAL DATA ADDRESS"), std::string::npos) << e.message;
  EXPECT_EQ(link->stats().exceptions, 1u);
  io.close(link, bad, drive);
}

TEST(LibmodbusTcp, LibmodbusClientAgainstOurServer) {
  test::ServerRig srv(test::sim_params(6.0));
  srv.listen_tcp();
  srv.run();
  modbus_t* ctx = modbus_new_tcp("127.0.0.1", srv.tcp->port());
  ASSERT_NE(ctx, nullptr);
  ASSERT_EQ(modbus_connect(ctx), 0) << modbus_strerror(errno);
  modbus_set_slave(ctx, 1);
  std::uint16_t regs[12] = {};
  ASSERT_EQ(modbus_read_registers(ctx, 0, 12, regs), 12) << modbus_strerror(errno);
  EXPECT_EQ(cia402::decode(regs[1]), State::SwitchOnDisabled);

  ASSERT_EQ(modbus_write_register(ctx, 0, cia402::kShutdown), 1);
  ASSERT_EQ(modbus_read_registers(ctx, 1, 1, regs), 1);
  EXPECT_EQ(cia402::decode(regs[0]), State::ReadyToSwitchOn);
  // FC04 mirrors the holding registers.
  ASSERT_EQ(modbus_read_input_registers(ctx, 1, 1, regs), 1);
  EXPECT_EQ(cia402::decode(regs[0]), State::ReadyToSwitchOn);

  const std::uint16_t sp[4] = {0x0016, 0xE360, 0x0000, 0x0000};
  ASSERT_EQ(modbus_write_registers(ctx, 2, 4, sp), 4);
  EXPECT_DOUBLE_EQ(srv.models[0]->status(sim_clock_now()).target_position_m, 1.5);

  // Unit 2 is the other trolley, standing at 6 m = 6000000 um = 0x005B8D80.
  modbus_set_slave(ctx, 2);
  ASSERT_EQ(modbus_read_registers(ctx, 6, 2, regs), 2);
  EXPECT_EQ(regs[0], 0x005B);
  EXPECT_EQ(regs[1], 0x8D80);

  // Unmapped registers and read-only ones: exception 02.
  errno = 0;
  EXPECT_EQ(modbus_read_registers(ctx, 12, 1, regs), -1);
  EXPECT_EQ(errno, EMBXILADD);
  errno = 0;
  EXPECT_EQ(modbus_write_register(ctx, 1, 0x27), -1);
  EXPECT_EQ(errno, EMBXILADD);
  // A unit the simulator does not have: gateway target failed to respond.
  modbus_set_slave(ctx, 9);
  errno = 0;
  EXPECT_EQ(modbus_read_registers(ctx, 0, 1, regs), -1);
  EXPECT_EQ(errno, EMBXGTAR);
  modbus_close(ctx);
  modbus_free(ctx);
}
