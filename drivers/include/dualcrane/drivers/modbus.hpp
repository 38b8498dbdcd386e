// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <chrono>
#include <cstdint>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

// Modbus application protocol codec: pure functions over byte buffers, no I/O, so every frame
// we put on a wire can be checked against the specification (Modbus Application Protocol
// V1.1b3, Modbus over Serial Line V1.02, Modbus Messaging on TCP/IP V1.0b) and fuzzed alone.
namespace dualcrane::drivers::modbus {

using Bytes = std::vector<std::uint8_t>;

enum class Function : std::uint8_t {
  ReadHoldingRegisters = 0x03,
  ReadInputRegisters = 0x04,
  WriteSingleRegister = 0x06,
  WriteMultipleRegisters = 0x10,
};
const char* to_string(Function f);  // "read holding registers", ...

enum class Exception : std::uint8_t {
  IllegalFunction = 0x01,
  IllegalDataAddress = 0x02,
  IllegalDataValue = 0x03,
  ServerDeviceFailure = 0x04,
  Acknowledge = 0x05,
  ServerDeviceBusy = 0x06,
  MemoryParityError = 0x08,
  GatewayPathUnavailable = 0x0A,
  GatewayTargetFailedToRespond = 0x0B,
};
// "ILLEGAL DATA ADDRESS" style names from the specification; "UNKNOWN EXCEPTION 0xNN" else.
std::string exception_name(std::uint8_t code);

// Protocol limits (spec 6.3 and 6.12).
inline constexpr std::uint16_t kMaxReadRegisters = 125;
inline constexpr std::uint16_t kMaxWriteRegisters = 123;
inline constexpr std::size_t kMaxPdu = 253;

// A request PDU (function code + data), decoded.
struct Request {
  Function function = Function::ReadHoldingRegisters;
  std::uint16_t address = 0;
  std::uint16_t count = 0;            // registers to read / written (1 for FC06)
  std::vector<std::uint16_t> values;  // FC06 (one value) and FC16
};

// A response PDU, decoded. When `exception` is set, the rest is meaningless.
struct Response {
  Function function = Function::ReadHoldingRegisters;
  std::optional<std::uint8_t> exception;
  std::vector<std::uint16_t> registers;  // FC03/FC04 data
  std::uint16_t address = 0;             // FC06/FC16 echo
  std::uint16_t count_or_value = 0;      // FC16 quantity, FC06 value
};

// Thrown for a frame that does not parse (wrong length, CRC, function, byte count).
class FrameError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A request that parses but asks for a register block outside the protocol's range; `code` is
// the exception a server answers with (spec 6.3 flowcharts: 03 for the quantity, 02 for the
// address).
class RangeError : public FrameError {
 public:
  RangeError(const std::string& what, Exception answer) : FrameError(what), code(answer) {}
  Exception code;
};

// The one register-block rule, for the encoder and the decoder alike: `count` registers from
// `address` for `fc` (FC03/FC04: 1..125, FC16: 1..123, FC06: 1) and the block inside
// 0..65535 (address + count <= 0x10000). Empty when the block is allowed; else the reason in
// words and the exception a server answers with.
struct BlockFault {
  std::string message;
  Exception code = Exception::IllegalDataValue;
};
std::optional<BlockFault> check_block(Function fc, std::uint16_t address, std::size_t count);

// ---- PDU ---------------------------------------------------------------------------------
// Throw std::invalid_argument for a block check_block() refuses.
Bytes encode_read(Function fc, std::uint16_t address, std::uint16_t count);  // FC03 / FC04
Bytes encode_write_single(std::uint16_t address, std::uint16_t value);       // FC06
Bytes encode_write_multiple(std::uint16_t address, std::span<const std::uint16_t> values);  // FC16
Bytes encode_request(const Request& r);

// Server side.
// Throws FrameError; RangeError for a block check_block() refuses.
Request decode_request(std::span<const std::uint8_t> pdu);
// `read_values` for FC03/FC04; echoes for FC06/FC16.
Bytes encode_response(const Request& r, std::span<const std::uint16_t> read_values = {});
Bytes encode_exception(std::uint8_t function_code, Exception e);

// Client side: checks the response belongs to `r` (function, count, echo).
Response decode_response(const Request& r, std::span<const std::uint8_t> pdu);  // throws FrameError

// ---- Modbus TCP (MBAP header: transaction, protocol 0, length, unit) --------------------
inline constexpr std::size_t kMbapSize = 7;
struct MbapHeader {
  std::uint16_t transaction = 0;
  std::uint16_t protocol = 0;
  std::uint16_t length = 0;  // unit id + PDU bytes
  std::uint8_t unit = 0;
};
Bytes tcp_frame(std::uint16_t transaction, std::uint8_t unit, std::span<const std::uint8_t> pdu);
// Parses the first 7 bytes; throws FrameError for protocol != 0 or a length outside 2..254.
MbapHeader parse_mbap(std::span<const std::uint8_t> header);

// ---- Modbus RTU (address, PDU, CRC-16 low byte first) -----------------------------------
// CRC-16/MODBUS: polynomial 0xA001 reflected, initial 0xFFFF.
std::uint16_t crc16(std::span<const std::uint8_t> data);
Bytes rtu_frame(std::uint8_t unit, std::span<const std::uint8_t> pdu);
struct RtuAdu {
  std::uint8_t unit = 0;
  Bytes pdu;
};
RtuAdu parse_rtu(std::span<const std::uint8_t> frame);  // throws FrameError (CRC, length)
// Bytes of a complete RTU frame starting at `buf[0]` when enough of it has arrived to know;
// nullopt while more bytes are needed to tell. `is_request` selects the direction.
std::optional<std::size_t> rtu_expected_length(std::span<const std::uint8_t> buf, bool is_request);

struct SerialFormat {
  unsigned baud = 19200;
  unsigned data_bits = 8;
  char parity = 'E';  // 'N', 'E', 'O'
  unsigned stop_bits = 1;
  // Bits on the wire per character: start + data + parity + stop (11 for 8E1 and 8N2).
  unsigned bits_per_char() const;
};
std::chrono::nanoseconds char_time(const SerialFormat& f);
// 3.5 character times, fixed at 1.75 ms above 19200 baud (spec 2.5.1.1).
std::chrono::nanoseconds rtu_frame_silence(const SerialFormat& f);
// 1.5 character times, fixed at 0.75 ms above 19200 baud.
std::chrono::nanoseconds rtu_char_gap(const SerialFormat& f);

// Wire time of one request/response exchange: both frames' characters, the silence after each,
// and the server's turnaround.
std::chrono::nanoseconds rtu_exchange_time(const SerialFormat& f, std::size_t request_bytes,
                                           std::size_t response_bytes,
                                           std::chrono::nanoseconds turnaround);
// RTU frame sizes (address + PDU + CRC) for the requests and responses we use.
std::size_t rtu_read_request_bytes();                               // 8
std::size_t rtu_read_response_bytes(std::uint16_t count);           // 5 + 2 n
std::size_t rtu_write_multiple_request_bytes(std::uint16_t count);  // 9 + 2 n
std::size_t rtu_write_multiple_response_bytes();                    // 8

std::string hex(std::span<const std::uint8_t> bytes);  // "01 03 00 6B" for logs and tests

}  // namespace dualcrane::drivers::modbus
