// SPDX-License-Identifier: GPL-3.0-or-later
#include <cstdio>
#include <stdexcept>

#include "dualcrane/drivers/modbus.hpp"

namespace dualcrane::drivers::modbus {
namespace {

void put16(Bytes& b, std::uint16_t v) {
  b.push_back(static_cast<std::uint8_t>(v >> 8));
  b.push_back(static_cast<std::uint8_t>(v & 0xFF));
}
std::uint16_t get16(std::span<const std::uint8_t> b, std::size_t i) {
  return static_cast<std::uint16_t>((b[i] << 8) | b[i + 1]);
}
std::string hex2(unsigned v) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "0x%02X", v);
  return buf;
}
void require(bool ok, const std::string& what) {
  if (!ok) throw FrameError(what);
}
void require_block(const Request& r) {
  if (auto f = check_block(r.function, r.address, r.count)) throw RangeError(f->message, f->code);
}
bool is_supported(std::uint8_t fc) {
  return fc == 0x03 || fc == 0x04 || fc == 0x06 || fc == 0x10;
}

}  // namespace

const char* to_string(Function f) {
  switch (f) {
    case Function::ReadHoldingRegisters:
      return "read holding registers";
    case Function::ReadInputRegisters:
      return "read input registers";
    case Function::WriteSingleRegister:
      return "write single register";
    case Function::WriteMultipleRegisters:
      return "write multiple registers";
  }
  return "unknown function";
}

std::string exception_name(std::uint8_t code) {
  switch (code) {
    case 0x01:
      return "ILLEGAL FUNCTION";
    case 0x02:
      return "ILLEGAL DATA ADDRESS";
    case 0x03:
      return "ILLEGAL DATA VALUE";
    case 0x04:
      return "SERVER DEVICE FAILURE";
    case 0x05:
      return "ACKNOWLEDGE";
    case 0x06:
      return "SERVER DEVICE BUSY";
    case 0x08:
      return "MEMORY PARITY ERROR";
    case 0x0A:
      return "GATEWAY PATH UNAVAILABLE";
    case 0x0B:
      return "GATEWAY TARGET DEVICE FAILED TO RESPOND";
    default:
      return "UNKNOWN EXCEPTION " + hex2(code);
  }
}

std::optional<BlockFault> check_block(Function fc, std::uint16_t address, std::size_t count) {
  std::size_t max = 1;
  const char* what = "write";
  switch (fc) {
    case Function::ReadHoldingRegisters:
    case Function::ReadInputRegisters:
      max = kMaxReadRegisters;
      what = "read";
      break;
    case Function::WriteMultipleRegisters:
      max = kMaxWriteRegisters;
      break;
    case Function::WriteSingleRegister:
      break;
  }
  if (count < 1 || count > max) {
    return BlockFault{std::string(what) + " quantity " + std::to_string(count) + " outside 1.." +
                          std::to_string(max),
                      Exception::IllegalDataValue};
  }
  // Register addresses are 16 bits: the last register of the block must exist.
  if (address + count > 0x10000) {
    return BlockFault{std::string(what) + " of " + std::to_string(count) + " registers at " +
                          std::to_string(address) +
                          " runs past register 65535 (allowed: " + "address + quantity <= 65536)",
                      Exception::IllegalDataAddress};
  }
  return std::nullopt;
}

Bytes encode_read(Function fc, std::uint16_t address, std::uint16_t count) {
  if (fc != Function::ReadHoldingRegisters && fc != Function::ReadInputRegisters)
    throw std::invalid_argument("encode_read: function must be 03 or 04");
  if (auto f = check_block(fc, address, count)) throw std::invalid_argument(f->message);
  Bytes b{static_cast<std::uint8_t>(fc)};
  put16(b, address);
  put16(b, count);
  return b;
}

Bytes encode_write_single(std::uint16_t address, std::uint16_t value) {
  Bytes b{0x06};
  put16(b, address);
  put16(b, value);
  return b;
}

Bytes encode_write_multiple(std::uint16_t address, std::span<const std::uint16_t> values) {
  if (auto f = check_block(Function::WriteMultipleRegisters, address, values.size()))
    throw std::invalid_argument(f->message);
  Bytes b{0x10};
  put16(b, address);
  put16(b, static_cast<std::uint16_t>(values.size()));
  b.push_back(static_cast<std::uint8_t>(2 * values.size()));
  for (auto v : values) put16(b, v);
  return b;
}

Bytes encode_request(const Request& r) {
  switch (r.function) {
    case Function::ReadHoldingRegisters:
    case Function::ReadInputRegisters:
      return encode_read(r.function, r.address, r.count);
    case Function::WriteSingleRegister:
      if (r.values.size() != 1) throw std::invalid_argument("FC06 takes exactly one value");
      return encode_write_single(r.address, r.values[0]);
    case Function::WriteMultipleRegisters:
      return encode_write_multiple(r.address, r.values);
  }
  throw std::invalid_argument("unsupported function");
}

Request decode_request(std::span<const std::uint8_t> pdu) {
  require(!pdu.empty(), "empty PDU");
  require(is_supported(pdu[0]), "unsupported function code " + hex2(pdu[0]));
  Request r;
  r.function = static_cast<Function>(pdu[0]);
  switch (r.function) {
    case Function::ReadHoldingRegisters:
    case Function::ReadInputRegisters:
      require(pdu.size() == 5, "read request length " + std::to_string(pdu.size()) + " != 5");
      r.address = get16(pdu, 1);
      r.count = get16(pdu, 3);
      require_block(r);
      break;
    case Function::WriteSingleRegister:
      require(pdu.size() == 5, "write single length " + std::to_string(pdu.size()) + " != 5");
      r.address = get16(pdu, 1);
      r.count = 1;
      r.values = {get16(pdu, 3)};
      break;
    case Function::WriteMultipleRegisters: {
      require(pdu.size() >= 6, "write multiple too short");
      r.address = get16(pdu, 1);
      r.count = get16(pdu, 3);
      const std::size_t bytes = pdu[5];
      require_block(r);
      require(bytes == 2u * r.count, "byte count " + std::to_string(bytes) + " != 2 x quantity");
      require(pdu.size() == 6 + bytes, "write multiple length mismatch");
      for (std::size_t i = 0; i < r.count; ++i) r.values.push_back(get16(pdu, 6 + 2 * i));
      break;
    }
  }
  return r;
}

Bytes encode_response(const Request& r, std::span<const std::uint16_t> read_values) {
  Bytes b{static_cast<std::uint8_t>(r.function)};
  switch (r.function) {
    case Function::ReadHoldingRegisters:
    case Function::ReadInputRegisters:
      if (read_values.size() != r.count)
        throw std::invalid_argument("response value count does not match the request");
      b.push_back(static_cast<std::uint8_t>(2 * r.count));
      for (auto v : read_values) put16(b, v);
      break;
    case Function::WriteSingleRegister:
      put16(b, r.address);
      put16(b, r.values.empty() ? 0 : r.values[0]);
      break;
    case Function::WriteMultipleRegisters:
      put16(b, r.address);
      put16(b, r.count);
      break;
  }
  return b;
}

Bytes encode_exception(std::uint8_t function_code, Exception e) {
  return {static_cast<std::uint8_t>(function_code | 0x80), static_cast<std::uint8_t>(e)};
}

Response decode_response(const Request& r, std::span<const std::uint8_t> pdu) {
  require(!pdu.empty(), "empty response PDU");
  const auto fc = static_cast<std::uint8_t>(r.function);
  Response resp;
  resp.function = r.function;
  if (pdu[0] == (fc | 0x80)) {
    require(pdu.size() == 2, "exception response length " + std::to_string(pdu.size()) + " != 2");
    resp.exception = pdu[1];
    return resp;
  }
  require(pdu[0] == fc,
          "response function " + hex2(pdu[0]) + " does not match request " + hex2(fc));
  switch (r.function) {
    case Function::ReadHoldingRegisters:
    case Function::ReadInputRegisters: {
      require(pdu.size() >= 2, "read response too short");
      const std::size_t bytes = pdu[1];
      require(bytes == 2u * r.count, "read response byte count " + std::to_string(bytes) + " for " +
                                         std::to_string(r.count) + " registers");
      require(pdu.size() == 2 + bytes, "read response length mismatch");
      for (std::size_t i = 0; i < r.count; ++i) resp.registers.push_back(get16(pdu, 2 + 2 * i));
      break;
    }
    case Function::WriteSingleRegister:
    case Function::WriteMultipleRegisters:
      require(pdu.size() == 5, "write response length " + std::to_string(pdu.size()) + " != 5");
      resp.address = get16(pdu, 1);
      resp.count_or_value = get16(pdu, 3);
      require(resp.address == r.address, "write response echoes another address");
      if (r.function == Function::WriteSingleRegister) {
        require(!r.values.empty() && resp.count_or_value == r.values[0],
                "write single response echoes another value");
      } else {
        require(resp.count_or_value == r.count, "write multiple response echoes another count");
      }
      break;
  }
  return resp;
}

Bytes tcp_frame(std::uint16_t transaction, std::uint8_t unit, std::span<const std::uint8_t> pdu) {
  if (pdu.empty() || pdu.size() > kMaxPdu) throw std::invalid_argument("PDU size out of range");
  Bytes b;
  b.reserve(kMbapSize + pdu.size());
  put16(b, transaction);
  put16(b, 0);
  put16(b, static_cast<std::uint16_t>(pdu.size() + 1));
  b.push_back(unit);
  b.insert(b.end(), pdu.begin(), pdu.end());
  return b;
}

MbapHeader parse_mbap(std::span<const std::uint8_t> h) {
  require(h.size() >= kMbapSize, "MBAP header too short");
  MbapHeader m;
  m.transaction = get16(h, 0);
  m.protocol = get16(h, 2);
  m.length = get16(h, 4);
  m.unit = h[6];
  require(m.protocol == 0, "MBAP protocol id " + std::to_string(m.protocol) + " is not Modbus (0)");
  require(m.length >= 2 && m.length <= kMaxPdu + 1,
          "MBAP length " + std::to_string(m.length) + " outside 2..254");
  return m;
}

std::uint16_t crc16(std::span<const std::uint8_t> data) {
  std::uint16_t crc = 0xFFFF;
  for (auto byte : data) {
    crc = static_cast<std::uint16_t>(crc ^ byte);
    for (int i = 0; i < 8; ++i) {
      const bool lsb = crc & 1u;
      crc = static_cast<std::uint16_t>(crc >> 1);
      if (lsb) crc = static_cast<std::uint16_t>(crc ^ 0xA001);
    }
  }
  return crc;
}

Bytes rtu_frame(std::uint8_t unit, std::span<const std::uint8_t> pdu) {
  if (pdu.empty() || pdu.size() > kMaxPdu) throw std::invalid_argument("PDU size out of range");
  Bytes b;
  b.reserve(pdu.size() + 3);
  b.push_back(unit);
  b.insert(b.end(), pdu.begin(), pdu.end());
  const auto crc = crc16(b);
  // The one field Modbus sends low byte first.
  b.push_back(static_cast<std::uint8_t>(crc & 0xFF));
  b.push_back(static_cast<std::uint8_t>(crc >> 8));
  return b;
}

RtuAdu parse_rtu(std::span<const std::uint8_t> f) {
  require(f.size() >= 4, "RTU frame of " + std::to_string(f.size()) + " bytes is too short");
  require(f.size() <= kMaxPdu + 3, "RTU frame too long");
  const auto body = f.first(f.size() - 2);
  const std::uint16_t got = static_cast<std::uint16_t>(f[f.size() - 2] | (f[f.size() - 1] << 8));
  const std::uint16_t want = crc16(body);
  if (got != want) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "RTU CRC mismatch: frame 0x%04X, computed 0x%04X",
                  static_cast<unsigned>(got), static_cast<unsigned>(want));
    throw FrameError(buf);
  }
  return {f[0], Bytes(body.begin() + 1, body.end())};
}

std::optional<std::size_t> rtu_expected_length(std::span<const std::uint8_t> buf, bool is_request) {
  if (buf.size() < 2) return std::nullopt;
  const std::uint8_t fc = buf[1];
  if (!is_request && (fc & 0x80)) return 5;
  switch (fc) {
    case 0x03:
    case 0x04:
      if (is_request) return 8;
      if (buf.size() < 3) return std::nullopt;
      return 5 + static_cast<std::size_t>(buf[2]);
    case 0x06:
      return 8;
    case 0x10:
      if (!is_request) return 8;
      if (buf.size() < 7) return std::nullopt;
      return 9 + static_cast<std::size_t>(buf[6]);
    default:
      return std::nullopt;  // only the inter-frame silence can end it
  }
}

unsigned SerialFormat::bits_per_char() const {
  return 1 + data_bits + (parity == 'N' ? 0u : 1u) + stop_bits;
}

std::chrono::nanoseconds char_time(const SerialFormat& f) {
  return std::chrono::nanoseconds(1'000'000'000LL * f.bits_per_char() / f.baud);
}

std::chrono::nanoseconds rtu_frame_silence(const SerialFormat& f) {
  if (f.baud > 19200) return std::chrono::microseconds(1750);
  return char_time(f) * 7 / 2;
}

std::chrono::nanoseconds rtu_char_gap(const SerialFormat& f) {
  if (f.baud > 19200) return std::chrono::microseconds(750);
  return char_time(f) * 3 / 2;
}

std::chrono::nanoseconds rtu_exchange_time(const SerialFormat& f, std::size_t request_bytes,
                                           std::size_t response_bytes,
                                           std::chrono::nanoseconds turnaround) {
  const auto chars = static_cast<long long>(request_bytes + response_bytes);
  return char_time(f) * chars + 2 * rtu_frame_silence(f) + turnaround;
}

std::size_t rtu_read_request_bytes() {
  return 8;
}
std::size_t rtu_read_response_bytes(std::uint16_t count) {
  return 5 + 2u * count;
}
std::size_t rtu_write_multiple_request_bytes(std::uint16_t count) {
  return 9 + 2u * count;
}
std::size_t rtu_write_multiple_response_bytes() {
  return 8;
}

std::string hex(std::span<const std::uint8_t> bytes) {
  std::string s;
  char buf[4];
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%02X", static_cast<unsigned>(bytes[i]));
    if (i) s += ' ';
    s += buf;
  }
  return s;
}

}  // namespace dualcrane::drivers::modbus
