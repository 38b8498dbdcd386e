// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstdint>
#include <optional>
#include <vector>

namespace dualcrane::drivers::test {

// A tiny Modbus TCP client of its own (no project code), so the tests see the drives as the
// simulator has them: status word, fault code, position and speed.
class ModbusProbe {
 public:
  struct Drive {
    bool ok = false;
    std::uint16_t control = 0, status = 0, fault = 0;
    double target_m = 0, target_m_s = 0, x_m = 0, v_m_s = 0;
    bool operation_enabled() const { return (status & 0x6F) == 0x27; }
    bool quick_stop_active() const { return (status & 0x6F) == 0x07; }
    bool in_fault() const { return (status & 0x4F) == 0x08 || (status & 0x4F) == 0x0F; }
  };

  explicit ModbusProbe(int port) {
    fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(static_cast<std::uint16_t>(port));
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    if (::connect(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) {
      ::close(fd_);
      fd_ = -1;
    }
  }
  ~ModbusProbe() {
    if (fd_ >= 0) ::close(fd_);
  }
  ModbusProbe(const ModbusProbe&) = delete;
  ModbusProbe& operator=(const ModbusProbe&) = delete;
  bool ok() const { return fd_ >= 0; }

  // FC03, registers 0..11 of the default map.
  Drive read(std::uint8_t unit) {
    Drive d;
    std::vector<std::uint8_t> reply;
    if (!transact(unit, {0x03, 0x00, 0x00, 0x00, 0x0C}, reply)) return d;
    if (reply.size() != 2 + 24 || reply[0] != 0x03) return d;
    std::uint16_t r[12];
    for (int i = 0; i < 12; ++i) {
      r[i] = static_cast<std::uint16_t>(reply[static_cast<std::size_t>(2 + 2 * i)] << 8 |
                                        reply[static_cast<std::size_t>(3 + 2 * i)]);
    }
    const auto s32 = [&](int hi) {
      const auto u = static_cast<std::uint32_t>(r[hi]) << 16 | r[hi + 1];
      return static_cast<double>(static_cast<std::int32_t>(u)) * 1e-6;
    };
    d.ok = true;
    d.control = r[0];
    d.status = r[1];
    d.target_m = s32(2);
    d.target_m_s = s32(4);
    d.x_m = s32(6);
    d.v_m_s = s32(8);
    d.fault = r[10];
    return d;
  }

  // FC03 of one int32 at `address` (high word first) times `scale`; nullopt without a reply.
  std::optional<double> read_s32(std::uint8_t unit, std::uint16_t address, double scale = 1e-6) {
    std::vector<std::uint8_t> reply;
    if (!transact(unit,
                  {0x03, static_cast<std::uint8_t>(address >> 8),
                   static_cast<std::uint8_t>(address & 0xFF), 0x00, 0x02},
                  reply) ||
        reply.size() != 6 || reply[0] != 0x03) {
      return std::nullopt;
    }
    const auto u = static_cast<std::uint32_t>(reply[2]) << 24 |
                   static_cast<std::uint32_t>(reply[3]) << 16 |
                   static_cast<std::uint32_t>(reply[4]) << 8 | reply[5];
    return static_cast<double>(static_cast<std::int32_t>(u)) * scale;
  }

  // FC06: 0 when written, else the exception code (-1: no reply).
  int write_register(std::uint8_t unit, std::uint16_t address, std::uint16_t value) {
    std::vector<std::uint8_t> reply;
    if (!transact(unit,
                  {0x06, static_cast<std::uint8_t>(address >> 8),
                   static_cast<std::uint8_t>(address & 0xFF), static_cast<std::uint8_t>(value >> 8),
                   static_cast<std::uint8_t>(value & 0xFF)},
                  reply)) {
      return -1;
    }
    if (reply.size() == 2 && reply[0] == 0x86) return reply[1];
    return reply.size() == 5 && reply[0] == 0x06 ? 0 : -1;
  }

 private:
  bool transact(std::uint8_t unit, const std::vector<std::uint8_t>& pdu,
                std::vector<std::uint8_t>& reply) {
    if (fd_ < 0) return false;
    ++tid_;
    std::vector<std::uint8_t> f = {static_cast<std::uint8_t>(tid_ >> 8),
                                   static_cast<std::uint8_t>(tid_ & 0xFF),
                                   0,
                                   0,
                                   0,
                                   static_cast<std::uint8_t>(pdu.size() + 1),
                                   unit};
    f.insert(f.end(), pdu.begin(), pdu.end());
    if (::send(fd_, f.data(), f.size(), MSG_NOSIGNAL) != static_cast<ssize_t>(f.size())) {
      return false;
    }
    std::uint8_t h[7];
    if (!recv_all(h, sizeof h)) return false;
    const std::size_t len = static_cast<std::size_t>(h[4] << 8 | h[5]);
    if (len < 2 || (h[0] << 8 | h[1]) != tid_) return false;
    reply.resize(len - 1);
    return recv_all(reply.data(), reply.size());
  }
  bool recv_all(std::uint8_t* p, std::size_t n) {
    while (n > 0) {
      pollfd pf{fd_, POLLIN, 0};
      if (::poll(&pf, 1, 2000) <= 0) return false;
      const auto got = ::recv(fd_, p, n, 0);
      if (got <= 0) return false;
      p += got;
      n -= static_cast<std::size_t>(got);
    }
    return true;
  }

  int fd_ = -1;
  std::uint16_t tid_ = 0;
};

}  // namespace dualcrane::drivers::test
