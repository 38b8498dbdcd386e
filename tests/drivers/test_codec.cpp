// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>

#include "dualcrane/drivers/modbus.hpp"

namespace mb = dualcrane::drivers::modbus;
using mb::Bytes;
using mb::Function;

// Examples from the Modbus Application Protocol Specification V1.1b3, section 6.
TEST(Codec, Fc03SpecExample) {
  // "read registers 108 to 110": request 03 00 6B 00 03.
  EXPECT_EQ(mb::encode_read(Function::ReadHoldingRegisters, 107, 3),
            (Bytes{0x03, 0x00, 0x6B, 0x00, 0x03}));
  const mb::Request req{Function::ReadHoldingRegisters, 107, 3, {}};
  // Response 03 06 02 2B 00 00 00 64: registers 555, 0, 100.
  const auto resp = mb::decode_response(req, Bytes{0x03, 0x06, 0x02, 0x2B, 0x00, 0x00, 0x00, 0x64});
  ASSERT_FALSE(resp.exception);
  EXPECT_EQ(resp.registers, (std::vector<std::uint16_t>{555, 0, 100}));
  // And the server side produces exactly those bytes.
  const std::vector<std::uint16_t> values{555, 0, 100};
  EXPECT_EQ(mb::encode_response(req, values),
            (Bytes{0x03, 0x06, 0x02, 0x2B, 0x00, 0x00, 0x00, 0x64}));
}

TEST(Codec, Fc04SpecExample) {
  // "read input register 9": 04 00 08 00 01 -> 04 02 00 0A.
  EXPECT_EQ(mb::encode_read(Function::ReadInputRegisters, 8, 1),
            (Bytes{0x04, 0x00, 0x08, 0x00, 0x01}));
  const mb::Request req{Function::ReadInputRegisters, 8, 1, {}};
  EXPECT_EQ(mb::decode_response(req, Bytes{0x04, 0x02, 0x00, 0x0A}).registers,
            (std::vector<std::uint16_t>{10}));
}

TEST(Codec, Fc06SpecExample) {
  // "write register 2 to 00 03": 06 00 01 00 03, echoed.
  EXPECT_EQ(mb::encode_write_single(1, 3), (Bytes{0x06, 0x00, 0x01, 0x00, 0x03}));
  const mb::Request req{Function::WriteSingleRegister, 1, 1, {3}};
  const auto r = mb::decode_response(req, Bytes{0x06, 0x00, 0x01, 0x00, 0x03});
  EXPECT_EQ(r.address, 1);
  EXPECT_EQ(r.count_or_value, 3);
  EXPECT_THROW(mb::decode_response(req, Bytes{0x06, 0x00, 0x01, 0x00, 0x04}), mb::FrameError);
}

TEST(Codec, Fc16SpecExample) {
  // "write two registers starting at 2 to 00 0A and 01 02".
  const std::vector<std::uint16_t> v{0x000A, 0x0102};
  EXPECT_EQ(mb::encode_write_multiple(1, v),
            (Bytes{0x10, 0x00, 0x01, 0x00, 0x02, 0x04, 0x00, 0x0A, 0x01, 0x02}));
  const auto req =
      mb::decode_request(Bytes{0x10, 0x00, 0x01, 0x00, 0x02, 0x04, 0x00, 0x0A, 0x01, 0x02});
  EXPECT_EQ(req.function, Function::WriteMultipleRegisters);
  EXPECT_EQ(req.address, 1);
  EXPECT_EQ(req.values, v);
  EXPECT_EQ(mb::encode_response(req), (Bytes{0x10, 0x00, 0x01, 0x00, 0x02}));
}

TEST(Codec, ExceptionResponsesAreDecodedWithNames) {
  const mb::Request req{Function::ReadHoldingRegisters, 40, 1, {}};
  const auto r = mb::decode_response(req, Bytes{0x83, 0x02});
  ASSERT_TRUE(r.exception);
  EXPECT_EQ(*r.exception, 0x02);
  EXPECT_EQ(mb::exception_name(0x02), "ILLEGAL DATA ADDRESS");
  EXPECT_EQ(mb::exception_name(0x01), "ILLEGAL FUNCTION");
  EXPECT_EQ(mb::exception_name(0x03), "ILLEGAL DATA VALUE");
  EXPECT_EQ(mb::exception_name(0x04), "SERVER DEVICE FAILURE");
  EXPECT_EQ(mb::exception_name(0x0B), "GATEWAY TARGET DEVICE FAILED TO RESPOND");
  EXPECT_EQ(mb::exception_name(0x42), "UNKNOWN EXCEPTION 0x42");
  EXPECT_EQ(mb::encode_exception(0x10, mb::Exception::IllegalDataValue), (Bytes{0x90, 0x03}));
}

TEST(Codec, MismatchedResponsesAreRejected) {
  const mb::Request req{Function::ReadHoldingRegisters, 0, 2, {}};
  EXPECT_THROW(mb::decode_response(req, Bytes{0x04, 0x04, 0, 0, 0, 0}), mb::FrameError);
  EXPECT_THROW(mb::decode_response(req, Bytes{0x03, 0x02, 0, 0}), mb::FrameError);
  EXPECT_THROW(mb::decode_response(req, Bytes{0x03, 0x04, 0, 0, 0}), mb::FrameError);
  EXPECT_THROW(mb::decode_response(req, Bytes{}), mb::FrameError);
}

TEST(Codec, RequestLimitsFromTheSpec) {
  EXPECT_THROW(mb::encode_read(Function::ReadHoldingRegisters, 0, 0), std::invalid_argument);
  EXPECT_THROW(mb::encode_read(Function::ReadHoldingRegisters, 0, 126), std::invalid_argument);
  EXPECT_NO_THROW(mb::encode_read(Function::ReadHoldingRegisters, 0, 125));
  EXPECT_THROW(mb::encode_write_multiple(0, std::vector<std::uint16_t>(124, 0)),
               std::invalid_argument);
  EXPECT_THROW(mb::decode_request(Bytes{0x03, 0x00, 0x00, 0x00, 0x00}), mb::FrameError);
  EXPECT_THROW(mb::decode_request(Bytes{0x01, 0x00, 0x00, 0x00, 0x01}), mb::FrameError);
  // Byte count disagreeing with the quantity.
  EXPECT_THROW(mb::decode_request(Bytes{0x10, 0x00, 0x01, 0x00, 0x02, 0x02, 0x00, 0x0A}),
               mb::FrameError);
}

TEST(Codec, MbapFrame) {
  // Messaging on TCP/IP: transaction, protocol 0, length = unit + PDU, unit.
  const Bytes pdu{0x03, 0x00, 0x6B, 0x00, 0x03};
  EXPECT_EQ(mb::tcp_frame(0x0001, 0x11, pdu),
            (Bytes{0x00, 0x01, 0x00, 0x00, 0x00, 0x06, 0x11, 0x03, 0x00, 0x6B, 0x00, 0x03}));
  const auto h = mb::parse_mbap(Bytes{0x12, 0x34, 0x00, 0x00, 0x00, 0x06, 0x11});
  EXPECT_EQ(h.transaction, 0x1234);
  EXPECT_EQ(h.length, 6);
  EXPECT_EQ(h.unit, 0x11);
  EXPECT_THROW(mb::parse_mbap(Bytes{0, 1, 0, 1, 0, 6, 1}), mb::FrameError);     // protocol 1
  EXPECT_THROW(mb::parse_mbap(Bytes{0, 1, 0, 0, 0x01, 0, 1}), mb::FrameError);  // length 256
}

TEST(Codec, Crc16OfKnownFrames) {
  // Frames as sent by common masters, CRC low byte first on the wire.
  EXPECT_EQ(mb::rtu_frame(0x01, Bytes{0x03, 0x00, 0x00, 0x00, 0x0A}),
            (Bytes{0x01, 0x03, 0x00, 0x00, 0x00, 0x0A, 0xC5, 0xCD}));
  EXPECT_EQ(mb::rtu_frame(0x01, Bytes{0x03, 0x00, 0x00, 0x00, 0x01}),
            (Bytes{0x01, 0x03, 0x00, 0x00, 0x00, 0x01, 0x84, 0x0A}));
  // Serial line spec appendix B: CRC of "02 07" is 0x1241, sent 41 12.
  EXPECT_EQ(mb::crc16(Bytes{0x02, 0x07}), 0x1241);
  // CRC over a frame including its CRC is 0 (the classic receiver check).
  const auto f = mb::rtu_frame(0x11, Bytes{0x03, 0x00, 0x6B, 0x00, 0x03});
  EXPECT_EQ(mb::crc16(f), 0);
}

TEST(Codec, RtuParse) {
  const auto f = mb::rtu_frame(0x02, Bytes{0x06, 0x00, 0x00, 0x00, 0x0F});
  const auto adu = mb::parse_rtu(f);
  EXPECT_EQ(adu.unit, 2);
  EXPECT_EQ(adu.pdu, (Bytes{0x06, 0x00, 0x00, 0x00, 0x0F}));
  auto bad = f;
  bad[3] ^= 0x01;
  EXPECT_THROW(mb::parse_rtu(bad), mb::FrameError);
  EXPECT_THROW(mb::parse_rtu(Bytes{0x01, 0x03, 0x00}), mb::FrameError);
}

TEST(Codec, RtuExpectedLength) {
  EXPECT_FALSE(mb::rtu_expected_length(Bytes{0x01}, true));
  EXPECT_EQ(mb::rtu_expected_length(Bytes{0x01, 0x03}, true), 8u);
  EXPECT_EQ(mb::rtu_expected_length(Bytes{0x01, 0x06}, true), 8u);
  EXPECT_FALSE(mb::rtu_expected_length(Bytes{0x01, 0x10, 0, 2, 0, 2}, true));
  EXPECT_EQ(mb::rtu_expected_length(Bytes{0x01, 0x10, 0, 2, 0, 2, 4}, true), 13u);
  EXPECT_EQ(mb::rtu_expected_length(Bytes{0x01, 0x03, 20}, false), 25u);
  EXPECT_EQ(mb::rtu_expected_length(Bytes{0x01, 0x83}, false), 5u);
  EXPECT_EQ(mb::rtu_expected_length(Bytes{0x01, 0x10}, false), 8u);
  EXPECT_FALSE(mb::rtu_expected_length(Bytes{0x01, 0x2B}, true));  // only silence can tell
}

TEST(Codec, RtuTiming) {
  mb::SerialFormat f;
  f.baud = 9600;
  f.parity = 'E';
  EXPECT_EQ(f.bits_per_char(), 11u);
  // 3.5 characters of 11 bits at 9600 baud = 4.0104 ms.
  EXPECT_NEAR(static_cast<double>(mb::rtu_frame_silence(f).count()), 4.0104e6, 1e3);
  EXPECT_NEAR(static_cast<double>(mb::rtu_char_gap(f).count()), 1.71875e6, 1e3);
  f.baud = 115200;
  EXPECT_NEAR(static_cast<double>(mb::char_time(f).count()), 95486, 1);
  // Above 19200 baud the spec fixes the silences.
  EXPECT_EQ(mb::rtu_frame_silence(f), std::chrono::microseconds(1750));
  EXPECT_EQ(mb::rtu_char_gap(f), std::chrono::microseconds(750));
  f.parity = 'N';
  f.stop_bits = 2;
  EXPECT_EQ(f.bits_per_char(), 11u);
  f.stop_bits = 1;
  EXPECT_EQ(f.bits_per_char(), 10u);
}

TEST(Codec, RtuExchangeBudget) {
  mb::SerialFormat f;
  f.baud = 115200;
  // 10-register read: 8-byte request, 25-byte response.
  EXPECT_EQ(mb::rtu_read_request_bytes(), 8u);
  EXPECT_EQ(mb::rtu_read_response_bytes(10), 25u);
  EXPECT_EQ(mb::rtu_write_multiple_request_bytes(4), 17u);
  EXPECT_EQ(mb::rtu_write_multiple_response_bytes(), 8u);
  const auto t = mb::rtu_exchange_time(f, 8, 25, std::chrono::milliseconds(1));
  // 33 chars x 95.486 us + 2 x 1.75 ms + 1 ms.
  EXPECT_NEAR(static_cast<double>(t.count()) * 1e-6, 33 * 0.095486 + 3.5 + 1.0, 0.001);
}

TEST(Codec, Hex) {
  EXPECT_EQ(mb::hex(Bytes{0x01, 0xAB, 0x00}), "01 AB 00");
}

// One rule for both directions (address + quantity <= 0x10000; 1..125 registers read, 1..123
// written): what the decoder accepts is exactly what the encoder produces.
TEST(Codec, RegisterBlockRuleIsTheSameForEncoderAndDecoder) {
  const auto read_pdu = [](std::uint16_t address, std::uint16_t count) {
    return Bytes{0x03, static_cast<std::uint8_t>(address >> 8),
                 static_cast<std::uint8_t>(address & 0xFF), static_cast<std::uint8_t>(count >> 8),
                 static_cast<std::uint8_t>(count & 0xFF)};
  };
  // FC03 at 0xFFFF for 125 registers ends at 0x1007B: refused both ways.
  EXPECT_THROW(mb::encode_read(Function::ReadHoldingRegisters, 0xFFFF, 125), std::invalid_argument);
  try {
    mb::decode_request(read_pdu(0xFFFF, 125));
    ADD_FAILURE() << "decoded a read past register 65535";
  } catch (const mb::RangeError& e) {
    EXPECT_EQ(e.code, mb::Exception::IllegalDataAddress);
  }
  // The last block that fits: 125 registers ending at 0xFFFF, and 1 register at 0xFFFF.
  for (const auto& [address, count] :
       {std::pair<std::uint16_t, std::uint16_t>{0xFF83, 125}, {0xFFFF, 1}}) {
    const auto pdu = mb::encode_read(Function::ReadHoldingRegisters, address, count);
    EXPECT_EQ(pdu, read_pdu(address, count));
    const auto r = mb::decode_request(pdu);
    EXPECT_EQ(r.address, address);
    EXPECT_EQ(r.count, count);
  }
  // One more register and both refuse.
  EXPECT_THROW(mb::encode_read(Function::ReadInputRegisters, 0xFF84, 125), std::invalid_argument);
  EXPECT_THROW(mb::decode_request(read_pdu(0xFF84, 125)), mb::RangeError);
  // A quantity outside 1..125 is a value fault, not an address one.
  try {
    mb::decode_request(read_pdu(0, 126));
    ADD_FAILURE() << "decoded a read of 126 registers";
  } catch (const mb::RangeError& e) {
    EXPECT_EQ(e.code, mb::Exception::IllegalDataValue);
  }

  // FC16: 123 registers ending at 0xFFFF fit, at 0xFF86 they do not.
  const std::vector<std::uint16_t> values(123, 0x1234);
  const auto ok = mb::encode_write_multiple(0xFF85, values);
  EXPECT_EQ(mb::decode_request(ok).values, values);
  EXPECT_THROW(mb::encode_write_multiple(0xFF86, values), std::invalid_argument);
  Bytes past = ok;
  past[2] = 0x86;  // the same frame, one register further up
  EXPECT_THROW(mb::decode_request(past), mb::RangeError);
  EXPECT_FALSE(mb::check_block(Function::WriteMultipleRegisters, 0xFF85, 123).has_value());
  EXPECT_TRUE(mb::check_block(Function::WriteMultipleRegisters, 0, 124).has_value());
}
