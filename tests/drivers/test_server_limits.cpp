// SPDX-License-Identifier: GPL-3.0-or-later
// The Modbus servers under abuse: descriptors used up, too many connections, idle and trickling
// clients, a serial device that goes away. Whatever happens, a well-behaved client is served
// afterwards (issue 9).
#include <arpa/inet.h>
#include <fcntl.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <termios.h>
#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <optional>
#include <regex>

#include "process.hpp"
#include "server_rig.hpp"
#include "test_support.hpp"

using namespace dualcrane::drivers;
namespace mb = dualcrane::drivers::modbus;
using namespace std::chrono_literals;

namespace {

// Generous bounds: these say "eventually", never how fast (a loaded machine is slow, not wrong).
constexpr int kEventuallyMs = 15000;

// A blocking TCP client socket, closed with the object.
class Conn {
 public:
  explicit Conn(std::uint16_t port) {
    fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(port);
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    if (::connect(fd_, reinterpret_cast<const sockaddr*>(&a), sizeof a) != 0) {
      ::close(fd_);
      fd_ = -1;
    }
  }
  ~Conn() { close(); }
  Conn(const Conn&) = delete;
  Conn& operator=(const Conn&) = delete;
  bool ok() const { return fd_ >= 0; }
  void close() {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
  }
  bool send(std::span<const std::uint8_t> bytes) {
    return ::send(fd_, bytes.data(), bytes.size(), MSG_NOSIGNAL) ==
           static_cast<ssize_t>(bytes.size());
  }
  // Bytes until `n` arrived, the peer closed or `timeout_ms` passed.
  mb::Bytes recv(std::size_t n, int timeout_ms) {
    mb::Bytes got;
    const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
    while (got.size() < n) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
                            end - std::chrono::steady_clock::now())
                            .count();
      pollfd p{fd_, POLLIN, 0};
      if (left <= 0 || ::poll(&p, 1, static_cast<int>(left)) <= 0) break;
      std::uint8_t buf[300];
      const auto r = ::recv(fd_, buf, std::min(sizeof buf, n - got.size()), 0);
      if (r <= 0) {
        closed_ = true;
        break;
      }
      got.insert(got.end(), buf, buf + r);
    }
    return got;
  }
  // True once the server has closed the connection (EOF or reset); false when it is still open
  // after `timeout_ms`. Any data the server sends meanwhile is a failure of the caller's
  // expectations and ends the wait as "open".
  bool closed_by_peer(int timeout_ms) {
    pollfd p{fd_, POLLIN, 0};
    if (::poll(&p, 1, timeout_ms) <= 0) return false;
    std::uint8_t b;
    return ::recv(fd_, &b, 1, MSG_DONTWAIT) <= 0;
  }
  bool closed() const { return closed_; }

 private:
  int fd_ = -1;
  bool closed_ = false;
};

// The status word of unit 1 (FC03, register 1) as a client asks for it; nullopt without a
// well-formed answer within `timeout_ms`.
std::optional<std::uint16_t> read_status(Conn& c, std::uint16_t transaction, int timeout_ms) {
  const auto pdu = mb::encode_read(mb::Function::ReadHoldingRegisters, 1, 1);
  if (!c.send(mb::tcp_frame(transaction, 1, pdu))) return std::nullopt;
  const auto reply = c.recv(mb::kMbapSize + 4, timeout_ms);
  if (reply.size() != mb::kMbapSize + 4) return std::nullopt;
  const auto h = mb::parse_mbap(reply);
  if (h.transaction != transaction || h.unit != 1) return std::nullopt;
  mb::Request req{mb::Function::ReadHoldingRegisters, 1, 1, {}};
  const auto r = mb::decode_response(req, std::span(reply).subspan(mb::kMbapSize));
  if (r.exception || r.registers.size() != 1) return std::nullopt;
  return r.registers[0];
}

// A freshly powered CiA 402 drive reports "switch on disabled": status word mask 0x4F = 0x40.
bool switch_on_disabled(std::optional<std::uint16_t> status) {
  return status && (*status & 0x4F) == 0x40;
}

// The server on its own io thread with a clock the test moves: what the server decides from
// time then depends on the test's steps, not on how busy the machine is.
struct ManualClockRig {
  // The server's idle timeout and frame timeout, its other options the defaults.
  ManualClockRig(std::chrono::milliseconds idle, std::chrono::milliseconds frame)
      : ManualClockRig(options(idle, frame)) {}
  explicit ManualClockRig(TcpServerOptions o) : rig(test::sim_params()) {
    const ClockFn clock = [this] { return now.load(); };
    // The models tick on the same clock as the requests, or their time would run backwards.
    rig.ticker = std::make_unique<ModelTicker>(rig.io, rig.units, 1ms, clock);
    rig.tcp =
        std::make_unique<ModbusTcpServer>(rig.io, "127.0.0.1", 0, rig.units, clock, std::move(o));
    rig.run();
  }
  static TcpServerOptions options(std::chrono::milliseconds idle, std::chrono::milliseconds frame) {
    TcpServerOptions o;
    o.idle_timeout = idle;
    o.frame_timeout = frame;
    return o;
  }
  std::uint16_t port() const { return rig.tcp->port(); }
  std::atomic<double> now{100.0};
  test::ServerRig rig;
};

}  // namespace

// ---- descriptors used up --------------------------------------------------------------

// Idle connections beyond the simulator's descriptor limit make accept() fail with EMFILE; once
// they close, a new client is served (before the fix the accept loop had ended for good).
TEST(ServerLimits, DrivesimServesAgainAfterIdleConnectionsExhaustedItsDescriptors) {
#ifndef DUALCRANE_DRIVESIM
  GTEST_SKIP() << "dualcrane-drivesim is not built";
#else
  test::SpawnOptions opt;
  opt.open_files_limit = 32;
  // No cap and no idle timeout: only the descriptor limit stops accepting here.
  test::Child sim({DUALCRANE_DRIVESIM, "--listen", "127.0.0.1:0", "--max-connections", "1000",
                   "--idle-timeout-s", "0"},
                  opt);
  ASSERT_TRUE(sim.started());
  ASSERT_TRUE(sim.wait_for_err("unit ids 1 and 2", kEventuallyMs)) << sim.err();
  std::smatch m;
  const std::string err = sim.err();
  ASSERT_TRUE(std::regex_search(err, m, std::regex("Modbus TCP on 127\\.0\\.0\\.1:(\\d+)")));
  const auto port = static_cast<std::uint16_t>(std::stoi(m[1]));

  // Twice the limit: the kernel completes the handshakes into the listen backlog, so every
  // connect succeeds while the simulator runs out of descriptors accepting them.
  std::vector<std::unique_ptr<Conn> > idle;
  for (int i = 0; i < 64; ++i) {
    idle.push_back(std::make_unique<Conn>(port));
    ASSERT_TRUE(idle.back()->ok()) << "connection " << i;
  }
  ASSERT_TRUE(sim.wait_for_err("accepting a connection failed", kEventuallyMs)) << sim.err();
  {
    // Meanwhile nobody new gets an answer: the limit is really reached.
    Conn starved(port);
    ASSERT_TRUE(starved.ok());
    EXPECT_FALSE(read_status(starved, 7, 300).has_value());
  }
  idle.clear();

  Conn client(port);
  ASSERT_TRUE(client.ok());
  EXPECT_TRUE(switch_on_disabled(read_status(client, 1, kEventuallyMs))) << sim.err();
  EXPECT_TRUE(switch_on_disabled(read_status(client, 2, kEventuallyMs)));
  EXPECT_TRUE(sim.wait_for_err("accepting connections again", kEventuallyMs)) << sim.err();
  // Reported once per outage (failure, then recovery), not once per retry. Closing the idle
  // ones may bring a short second outage: the server accepts the backlog faster than it sees
  // its sessions end.
  const std::string log = sim.err();
  const auto count = [&](const std::string& what) {
    std::size_t n = 0;
    for (auto at = log.find(what); at != std::string::npos; at = log.find(what, at + 1)) ++n;
    return n;
  };
  EXPECT_GE(count("accepting a connection failed"), 1u) << log;
  EXPECT_EQ(count("accepting a connection failed"), count("accepting connections again")) << log;
  sim.signal(SIGTERM);
  EXPECT_EQ(sim.finish(kEventuallyMs).exit_code, 0);
#endif
}

// The simulator's own flags: the cap and the idle timeout as an operator sets them.
TEST(ServerLimits, DrivesimFlagsCapConnectionsAndCloseIdleOnes) {
#ifndef DUALCRANE_DRIVESIM
  GTEST_SKIP() << "dualcrane-drivesim is not built";
#else
  const auto help = test::run_process({DUALCRANE_DRIVESIM, "--help"}, kEventuallyMs);
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.out.find("--idle-timeout-s"), std::string::npos) << help.out;
  EXPECT_NE(help.out.find("--max-connections"), std::string::npos) << help.out;
  EXPECT_EQ(
      test::run_process({DUALCRANE_DRIVESIM, "--max-connections", "0"}, kEventuallyMs).exit_code,
      2);
  EXPECT_EQ(
      test::run_process({DUALCRANE_DRIVESIM, "--idle-timeout-s", "-1"}, kEventuallyMs).exit_code,
      2);

  test::Child sim({DUALCRANE_DRIVESIM, "--listen", "127.0.0.1:0", "--max-connections", "1",
                   "--idle-timeout-s", "3"});
  ASSERT_TRUE(sim.wait_for_err("unit ids 1 and 2", kEventuallyMs)) << sim.err();
  std::smatch m;
  const std::string err = sim.err();
  ASSERT_TRUE(std::regex_search(err, m, std::regex("Modbus TCP on 127\\.0\\.0\\.1:(\\d+)")));
  const auto port = static_cast<std::uint16_t>(std::stoi(m[1]));

  const auto t0 = std::chrono::steady_clock::now();
  Conn first(port);
  ASSERT_TRUE(switch_on_disabled(read_status(first, 1, kEventuallyMs)));
  Conn second(port);
  ASSERT_TRUE(second.ok());
  EXPECT_TRUE(second.closed_by_peer(kEventuallyMs));
  EXPECT_TRUE(sim.wait_for_err("refusing connections", kEventuallyMs)) << sim.err();
  // `first` now says nothing: closed by the idle timeout, never before 3 s after it connected (a
  // slow machine can only make that later; 3 s, not less, so that a stall of the test between
  // `first`'s reply and `second`'s connect does not free the place before `second` asks).
  EXPECT_TRUE(first.closed_by_peer(kEventuallyMs));
  EXPECT_GE(std::chrono::steady_clock::now() - t0, 3s);
  EXPECT_TRUE(sim.wait_for_err("no request for", kEventuallyMs)) << sim.err();
  Conn third(port);
  EXPECT_TRUE(switch_on_disabled(read_status(third, 1, kEventuallyMs))) << sim.err();
  sim.signal(SIGTERM);
  EXPECT_EQ(sim.finish(kEventuallyMs).exit_code, 0);
#endif
}

// ---- connection cap -------------------------------------------------------------------

TEST(ServerLimits, ConnectionBeyondTheCapIsClosedAndTheOthersAreServed) {
  test::ServerRig rig(test::sim_params());
  TcpServerOptions o;
  o.max_connections = 3;
  rig.listen_tcp(o);
  rig.run();
  const auto port = rig.tcp->port();

  Conn worker(port);
  ASSERT_TRUE(switch_on_disabled(read_status(worker, 1, kEventuallyMs)));
  Conn idle1(port), idle2(port);
  ASSERT_TRUE(idle1.ok() && idle2.ok());
  // Both idle ones are served too: they hold their places in the cap.
  ASSERT_TRUE(switch_on_disabled(read_status(idle1, 1, kEventuallyMs)));
  ASSERT_TRUE(switch_on_disabled(read_status(idle2, 1, kEventuallyMs)));

  Conn extra(port);
  ASSERT_TRUE(extra.ok());  // the kernel accepts; the server closes it at once
  EXPECT_TRUE(extra.closed_by_peer(kEventuallyMs));
  EXPECT_EQ(rig.tcp->stats().refused, 1u);
  for (std::uint16_t t = 2; t < 12; ++t) {
    EXPECT_TRUE(switch_on_disabled(read_status(worker, t, kEventuallyMs))) << "request " << t;
  }

  // A place freed is a place to take: once the server has seen idle1 go, a newcomer is served.
  idle1.close();
  ASSERT_TRUE(test::wait_until(
      [&] {
        Conn next(port);
        return switch_on_disabled(read_status(next, 1, 500));
      },
      std::chrono::milliseconds(kEventuallyMs)));
  EXPECT_EQ(rig.tcp->stats().timed_out, 0u);
}

// ---- idle and frame timeouts (server clock stepped by the test) -----------------------

TEST(ServerLimits, IdleConnectionIsClosedAfterTheIdleTimeoutAndNotBefore) {
  ManualClockRig r(300ms, 100ms);
  const auto port = r.port();
  Conn idle(port);
  ASSERT_TRUE(idle.ok());
  // Real time passes, the server's clock does not: the server must not close it (a server that
  // took its time from anywhere but its clock would, 300 ms in).
  EXPECT_FALSE(idle.closed_by_peer(900));
  r.now = 100.29;
  EXPECT_FALSE(idle.closed_by_peer(700));
  EXPECT_EQ(r.rig.tcp->stats().timed_out, 0u);
  r.now = 100.31;
  EXPECT_TRUE(idle.closed_by_peer(kEventuallyMs));
  EXPECT_EQ(r.rig.tcp->stats().timed_out, 1u);

  // The server keeps accepting and serving after closing one.
  Conn next(port);
  EXPECT_TRUE(switch_on_disabled(read_status(next, 1, kEventuallyMs)));
}

TEST(ServerLimits, HalfSentFrameIsClosedAfterTheFrameTimeout) {
  ManualClockRig r(10s, 200ms);
  const auto port = r.port();
  for (const std::size_t sent : {std::size_t{3}, mb::kMbapSize + 2}) {  // in the header, the body
    SCOPED_TRACE("bytes sent " + std::to_string(sent));
    const double t0 = r.now;
    Conn slow(port);
    ASSERT_TRUE(slow.ok());
    const auto frame =
        mb::tcp_frame(1, 1, mb::encode_read(mb::Function::ReadHoldingRegisters, 1, 1));
    ASSERT_TRUE(slow.send(std::span(frame).first(sent)));
    // Before the frame timeout: open, however long it takes in real time.
    r.now = t0 + 0.15;
    EXPECT_FALSE(slow.closed_by_peer(700));
    // After it, long before the idle timeout: closed.
    r.now = t0 + 0.5;
    EXPECT_TRUE(slow.closed_by_peer(kEventuallyMs));
    r.now = t0 + 1.0;
  }
  EXPECT_EQ(r.rig.tcp->stats().timed_out, 2u);
}

TEST(ServerLimits, ActiveClientIsNeverClosed) {
  ManualClockRig r(300ms, 100ms);
  Conn client(r.port());
  ASSERT_TRUE(client.ok());
  // 20 s of server time, a request every 0.25 s (inside the idle timeout), every other one sent
  // in two parts 0.08 s apart (inside the frame timeout).
  for (std::uint16_t t = 1; t <= 80; ++t) {
    r.now = r.now + 0.25;
    if (t % 2 == 0) {
      const auto frame =
          mb::tcp_frame(t, 1, mb::encode_read(mb::Function::ReadHoldingRegisters, 1, 1));
      ASSERT_TRUE(client.send(std::span(frame).first(5)));
      ASSERT_FALSE(client.closed_by_peer(20));
      r.now = r.now + 0.08;
      // What the reply check below needs: the rest of the frame.
      const auto rest = std::span(frame).subspan(5);
      ASSERT_TRUE(client.send(rest));
      const auto reply = client.recv(mb::kMbapSize + 4, kEventuallyMs);
      ASSERT_EQ(reply.size(), mb::kMbapSize + 4) << "request " << t;
      EXPECT_EQ(mb::parse_mbap(reply).transaction, t);
    } else {
      ASSERT_TRUE(switch_on_disabled(read_status(client, t, kEventuallyMs))) << "request " << t;
    }
  }
  EXPECT_EQ(r.rig.tcp->stats().timed_out, 0u);
  EXPECT_EQ(r.rig.tcp->stats().requests, 80u);
}

// ---- RTU: the device goes away and comes back -----------------------------------------

namespace {

// socat's pty pair with fixed names (links), so that a second socat can bring "the same
// device" back after the first one went away.
class LinkedPtys {
 public:
  LinkedPtys(const std::string& server_link, const std::string& client_link)
      : server_(server_link), client_(client_link) {}
  bool start() {
    ::unlink(server_.c_str());
    ::unlink(client_.c_str());
    child_ = std::make_unique<test::Child>(
        std::vector<std::string>{test::program_path("socat"), "pty,raw,echo=0,link=" + server_,
                                 "pty,raw,echo=0,link=" + client_});
    return child_->started() && test::wait_until(
                                    [&] {
                                      return ::access(server_.c_str(), F_OK) == 0 &&
                                             ::access(client_.c_str(), F_OK) == 0;
                                    },
                                    std::chrono::milliseconds(kEventuallyMs));
  }
  void stop() {
    if (!child_) return;
    child_->signal(SIGTERM);
    child_->finish(kEventuallyMs);
    child_.reset();
  }
  ~LinkedPtys() { stop(); }

 private:
  std::string server_, client_;
  std::unique_ptr<test::Child> child_;
};

// The master's end, held open while its socat runs (socat ends the pair when a side that was
// opened closes): raw, and reads of unit 1's status word (FC03) over RTU.
class RtuMaster {
 public:
  explicit RtuMaster(const std::string& device) {
    fd_ = ::open(device.c_str(), O_RDWR | O_NOCTTY | O_CLOEXEC);
    if (fd_ < 0) return;
    termios t{};
    ::tcgetattr(fd_, &t);
    ::cfmakeraw(&t);
    ::tcsetattr(fd_, TCSANOW, &t);
  }
  ~RtuMaster() {
    if (fd_ >= 0) ::close(fd_);
  }
  RtuMaster(const RtuMaster&) = delete;
  RtuMaster& operator=(const RtuMaster&) = delete;
  bool ok() const { return fd_ >= 0; }

  std::optional<std::uint16_t> read_status(int timeout_ms) {
    ::tcflush(fd_, TCIFLUSH);  // a late answer to an earlier try is not this one's
    const auto frame = mb::rtu_frame(1, mb::encode_read(mb::Function::ReadHoldingRegisters, 1, 1));
    if (::write(fd_, frame.data(), frame.size()) != static_cast<ssize_t>(frame.size())) {
      return std::nullopt;
    }
    mb::Bytes got;
    const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
    while (got.size() < 7 && std::chrono::steady_clock::now() < end) {
      pollfd p{fd_, POLLIN, 0};
      if (::poll(&p, 1, 50) <= 0) continue;
      std::uint8_t buf[64];
      const auto n = ::read(fd_, buf, sizeof buf);
      if (n <= 0) break;
      got.insert(got.end(), buf, buf + n);
    }
    if (got.size() != 7) return std::nullopt;
    try {
      const auto adu = mb::parse_rtu(got);
      mb::Request req{mb::Function::ReadHoldingRegisters, 1, 1, {}};
      const auto r = mb::decode_response(req, adu.pdu);
      if (adu.unit == 1 && !r.exception && r.registers.size() == 1) return r.registers[0];
    } catch (const mb::FrameError&) {
    }
    return std::nullopt;
  }

 private:
  int fd_ = -1;
};

}  // namespace

TEST(ServerLimits, RtuServerAnswersAgainAfterItsDeviceWentAwayAndCameBack) {
  if (!test::have_program("socat")) GTEST_SKIP() << "socat is not installed";
  const auto dir =
      std::filesystem::temp_directory_path() / ("dualcrane-rtu-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string server_dev = (dir / "drive").string(), client_dev = (dir / "master").string();
  std::mutex mu;
  std::vector<std::string> log;
  const auto said = [&](const std::string& what) {
    std::lock_guard lk(mu);
    std::size_t n = 0;
    for (const auto& l : log) n += l.find(what) != std::string::npos;
    return n;
  };
  {
    LinkedPtys ptys(server_dev, client_dev);
    ASSERT_TRUE(ptys.start());
    test::ServerRig rig(test::sim_params());
    mb::SerialFormat f;
    f.baud = 115200;
    rig.listen_rtu(server_dev, f, [&](const std::string& text) {
      std::lock_guard lk(mu);
      log.push_back(text);
    });
    rig.run();
    {
      RtuMaster master(client_dev);
      ASSERT_TRUE(master.ok());
      ASSERT_TRUE(switch_on_disabled(master.read_status(kEventuallyMs)));
    }

    // The device goes away: the server's reads fail, and so do its reopens while it is gone.
    ptys.stop();
    ASSERT_TRUE(test::wait_until([&] { return rig.rtu->stats().read_errors >= 3; },
                                 std::chrono::milliseconds(kEventuallyMs)));
    // It comes back under the same name.
    ASSERT_TRUE(ptys.start());
    RtuMaster master(client_dev);
    ASSERT_TRUE(master.ok());
    EXPECT_TRUE(test::wait_until([&] { return switch_on_disabled(master.read_status(1000)); },
                                 std::chrono::milliseconds(kEventuallyMs)));
    EXPECT_EQ(said("reopening it"), 1u) << "an outage is reported once";
    EXPECT_EQ(said("reads again after"), 1u);
  }
  std::filesystem::remove_all(dir);
}

// ---- the codec's one range rule, as the server answers it -----------------------------

TEST(ServerLimits, ServerAnswersABlockPastTheLastRegisterWithIllegalDataAddress) {
  test::ServerRig rig(test::sim_params());
  rig.listen_tcp();
  rig.run();
  Conn c(rig.tcp->port());
  ASSERT_TRUE(c.ok());
  // FC03 at 0xFFFF for 125 registers, as a hostile client sends it (our encoder refuses to).
  const mb::Bytes pdu{0x03, 0xFF, 0xFF, 0x00, 0x7D};
  ASSERT_TRUE(c.send(mb::tcp_frame(9, 1, pdu)));
  const auto reply = c.recv(mb::kMbapSize + 2, kEventuallyMs);
  ASSERT_EQ(reply.size(), mb::kMbapSize + 2);
  EXPECT_EQ(reply[7], 0x83);
  EXPECT_EQ(reply[8], static_cast<std::uint8_t>(mb::Exception::IllegalDataAddress));
  // 126 registers is a quantity the protocol has no room for: illegal data value.
  ASSERT_TRUE(c.send(mb::tcp_frame(10, 1, mb::Bytes{0x03, 0x00, 0x00, 0x00, 0x7E})));
  const auto reply2 = c.recv(mb::kMbapSize + 2, kEventuallyMs);
  ASSERT_EQ(reply2.size(), mb::kMbapSize + 2);
  EXPECT_EQ(reply2[8], static_cast<std::uint8_t>(mb::Exception::IllegalDataValue));
}
