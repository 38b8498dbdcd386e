// SPDX-License-Identifier: GPL-3.0-or-later
// libFuzzer harness for the Modbus codec (drivers/src/modbus_codec.cpp), TCP and RTU.
//
// Input: one selector byte (even: Modbus TCP, odd: Modbus RTU), then the bytes of one exchange
// as they arrive on the wire: a request frame, then the response frame to it. The request is
// decoded as a server does, the response as a client does against that request. Properties:
//   - nothing crashes or reads out of bounds (ASan), no undefined behaviour (UBSan);
//   - the decoders throw only FrameError;
//   - what decodes encodes back to the same bytes (PDU, MBAP frame, RTU frame with its CRC), and
//     a request the server decodes is one the client's encoder accepts (one range rule);
//   - the RTU framer's predicted length agrees with the frame the decoder accepted, and with
//     the frame-size figures the bus-time budget uses.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <stdexcept>

#include "dualcrane/drivers/modbus.hpp"
#include "fuzz_check.hpp"

namespace mb = dualcrane::drivers::modbus;
using Span = std::span<const std::uint8_t>;

namespace {

bool same(Span a, Span b) {
  return std::equal(a.begin(), a.end(), b.begin(), b.end());
}

// The server's view of a request PDU.
std::optional<mb::Request> request_round_trip(Span pdu) {
  mb::Request r;
  try {
    r = mb::decode_request(pdu);
  } catch (const mb::FrameError&) {
    return std::nullopt;
  }
  mb::Bytes again;
  try {
    again = mb::encode_request(r);
  } catch (const std::invalid_argument&) {
    FUZZ_CHECK(false, "decode_request accepted a request that encode_request refuses");
  }
  FUZZ_CHECK(same(again, pdu), "encode_request(decode_request(pdu)) != pdu");
  const bool write = r.function == mb::Function::WriteSingleRegister ||
                     r.function == mb::Function::WriteMultipleRegisters;
  FUZZ_CHECK(!write || r.values.size() == r.count, "write request values != count");
  return r;
}

// The client's view of the response PDU to `r`.
void response_round_trip(const mb::Request& r, Span pdu) {
  mb::Response resp;
  try {
    resp = mb::decode_response(r, pdu);
  } catch (const mb::FrameError&) {
    return;
  }
  FUZZ_CHECK(resp.function == r.function, "response function differs from the request's");
  mb::Bytes again;
  if (resp.exception) {
    FUZZ_CHECK(!mb::exception_name(*resp.exception).empty(), "exception without a name");
    again = mb::encode_exception(static_cast<std::uint8_t>(r.function),
                                 static_cast<mb::Exception>(*resp.exception));
  } else if (r.function == mb::Function::ReadHoldingRegisters ||
             r.function == mb::Function::ReadInputRegisters) {
    FUZZ_CHECK(resp.registers.size() == r.count, "read response register count != request");
    again = mb::encode_response(r, resp.registers);
  } else {
    FUZZ_CHECK(resp.address == r.address, "write response echoes another address");
    again = mb::encode_response(r);
  }
  FUZZ_CHECK(same(again, pdu), "encode(decode_response(pdu)) != pdu");
}

// One MBAP frame from the front of `wire`; nullopt when it does not parse or is incomplete.
std::optional<Span> tcp_pdu(Span& wire) {
  mb::MbapHeader h;
  try {
    h = mb::parse_mbap(wire);
  } catch (const mb::FrameError&) {
    return std::nullopt;
  }
  FUZZ_CHECK(h.protocol == 0 && h.length >= 2 && h.length <= mb::kMaxPdu + 1,
             "parse_mbap accepted a header outside its rule");
  const std::size_t frame_size = mb::kMbapSize - 1 + h.length;
  if (wire.size() < frame_size) return std::nullopt;  // the link would wait for the rest
  const Span frame = wire.first(frame_size);
  const Span pdu = frame.subspan(mb::kMbapSize);
  FUZZ_CHECK(same(mb::tcp_frame(h.transaction, h.unit, pdu), frame),
             "tcp_frame(parse_mbap(frame)) != frame");
  wire = wire.subspan(frame_size);
  return pdu;
}

void fuzz_tcp(Span wire) {
  const auto req_pdu = tcp_pdu(wire);
  if (!req_pdu) return;
  const auto req = request_round_trip(*req_pdu);
  if (!req) return;
  const auto resp_pdu = tcp_pdu(wire);
  if (resp_pdu) response_round_trip(*req, *resp_pdu);
}

// One RTU frame from the front of `wire`, cut where the framer says it ends (or, when it cannot
// tell, where the inter-frame silence would: the end of the input).
std::optional<mb::RtuAdu> rtu_adu(Span& wire, bool is_request, std::size_t& frame_size) {
  const auto expected = mb::rtu_expected_length(wire, is_request);
  frame_size = expected ? *expected : wire.size();
  if (frame_size > wire.size()) return std::nullopt;
  const Span frame = wire.first(frame_size);
  wire = wire.subspan(frame_size);
  mb::RtuAdu adu;
  try {
    adu = mb::parse_rtu(frame);
  } catch (const mb::FrameError&) {
    return std::nullopt;
  }
  FUZZ_CHECK(!adu.pdu.empty() && adu.pdu.size() + 3 == frame.size(),
             "parse_rtu returned a PDU of the wrong size");
  FUZZ_CHECK(same(mb::rtu_frame(adu.unit, adu.pdu), frame), "rtu_frame(parse_rtu(frame)) != frame");
  FUZZ_CHECK(mb::crc16(frame) == 0, "a frame with its CRC appended must check to zero");
  return adu;
}

void fuzz_rtu(Span wire) {
  std::size_t req_size = 0;
  const auto req_adu = rtu_adu(wire, true, req_size);
  if (!req_adu) return;
  const auto req = request_round_trip(req_adu->pdu);
  if (!req) return;
  const auto expected = mb::rtu_expected_length(mb::rtu_frame(req_adu->unit, req_adu->pdu), true);
  FUZZ_CHECK(expected && *expected == req_size, "framer and decoder disagree on a request");
  if (req->function == mb::Function::WriteMultipleRegisters) {
    FUZZ_CHECK(mb::rtu_write_multiple_request_bytes(req->count) == req_size,
               "rtu_write_multiple_request_bytes wrong");
  } else if (req->function != mb::Function::WriteSingleRegister) {
    FUZZ_CHECK(mb::rtu_read_request_bytes() == req_size, "rtu_read_request_bytes wrong");
  }

  std::size_t resp_size = 0;
  const auto resp_adu = rtu_adu(wire, false, resp_size);
  if (!resp_adu) return;
  response_round_trip(*req, resp_adu->pdu);
  try {
    const auto resp = mb::decode_response(*req, resp_adu->pdu);
    if (resp.exception) return;
    if (req->function == mb::Function::WriteMultipleRegisters) {
      FUZZ_CHECK(mb::rtu_write_multiple_response_bytes() == resp_size,
                 "rtu_write_multiple_response_bytes wrong");
    } else if (req->function != mb::Function::WriteSingleRegister) {
      FUZZ_CHECK(mb::rtu_read_response_bytes(req->count) == resp_size,
                 "rtu_read_response_bytes wrong");
    }
  } catch (const mb::FrameError&) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const Span wire(data + 1, size - 1);
  // hex() is what every log line of a bad frame goes through.
  const auto text = mb::hex(wire);
  FUZZ_CHECK(text.size() == (wire.empty() ? 0 : 3 * wire.size() - 1), "hex() length");
  if (data[0] % 2 == 0) {
    fuzz_tcp(wire);
  } else {
    fuzz_rtu(wire);
  }
  return 0;
}
