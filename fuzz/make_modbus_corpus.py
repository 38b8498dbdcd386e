#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Writes the Modbus seed corpus (fuzz/corpus/modbus/): valid request/response exchanges, framed
for TCP (selector byte 0) and RTU (selector byte 1), as fuzz_modbus.cpp reads them. The PDUs are
the specification's examples (Modbus Application Protocol V1.1b3, 6.3, 6.4, 6.6, 6.12, 7)."""
import pathlib
import struct

EXCHANGES = {
    # name: (request PDU, response PDU)
    "fc03": ("03 006B 0003", "03 06 022B 0000 0064"),
    "fc04": ("04 0008 0001", "04 02 000A"),
    "fc06": ("06 0001 0003", "06 0001 0003"),
    "fc16": ("10 0001 0002 04 000A 0102", "10 0001 0002"),
    "fc03_exception": ("03 006B 0003", "83 02"),
    "fc16_exception": ("10 0001 0002 04 000A 0102", "90 04"),
    "fc03_max": ("03 0000 007D", "03 FA " + "1234 " * 125),
    "fc16_max": ("10 0000 007B F6 " + "ABCD " * 123, "10 0000 007B"),
}

# Inputs the fuzzer found failing, kept as seeds so every run tries them first (each is also a
# test in the normal suites). Requests only: the server's decoder accepted reads and writes
# past register 65535 that the client's encoder refuses.
REGRESSIONS = {
    "fc03_past_65535": "03 FFFF 007D",
    "fc16_past_65535": "10 FFFF 007B F6 " + "ABCD " * 123,
}


def pdu(text):
    return bytes.fromhex(text.replace(" ", ""))


def crc16(data):
    crc = 0xFFFF
    for b in data:
        crc ^= b
        for _ in range(8):
            crc = (crc >> 1) ^ 0xA001 if crc & 1 else crc >> 1
    return crc


def tcp(transaction, unit, p):
    return struct.pack(">HHHB", transaction, 0, len(p) + 1, unit) + p


def rtu(unit, p):
    body = bytes([unit]) + p
    return body + struct.pack("<H", crc16(body))


def main():
    out = pathlib.Path(__file__).resolve().parent / "corpus" / "modbus"
    out.mkdir(parents=True, exist_ok=True)
    for i, (name, (req, resp)) in enumerate(EXCHANGES.items()):
        q, r = pdu(req), pdu(resp)
        (out / f"tcp_{name}").write_bytes(b"\x00" + tcp(i + 1, 1, q) + tcp(i + 1, 1, r))
        (out / f"rtu_{name}").write_bytes(b"\x01" + rtu(2, q) + rtu(2, r))
    for name, req in REGRESSIONS.items():
        (out / f"regress_tcp_{name}").write_bytes(b"\x00" + tcp(1, 1, pdu(req)))
        (out / f"regress_rtu_{name}").write_bytes(b"\x01" + rtu(2, pdu(req)))


if __name__ == "__main__":
    main()
