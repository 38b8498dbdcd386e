// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstdint>
#include <span>
#include <string>

// CiA 402 (IEC 61800-7) device control: the control words we send and the state we decode
// from the status word. Shared by the Modbus client, the simulated drive and the controller so
// that all three agree on one reading of the bits.
namespace dualcrane::drivers::cia402 {

// Control words (object 0x6040).
inline constexpr std::uint16_t kShutdown = 0x0006;
inline constexpr std::uint16_t kSwitchOn = 0x0007;
inline constexpr std::uint16_t kEnableOperation = 0x000F;
inline constexpr std::uint16_t kDisableVoltage = 0x0000;
inline constexpr std::uint16_t kQuickStop = 0x0002;
inline constexpr std::uint16_t kFaultReset = 0x0080;
// Disable operation is the same bit pattern as switch on.
inline constexpr std::uint16_t kDisableOperation = kSwitchOn;

// Status word bits (object 0x6041).
inline constexpr std::uint16_t kReadyToSwitchOn = 1u << 0;
inline constexpr std::uint16_t kSwitchedOn = 1u << 1;
inline constexpr std::uint16_t kOperationEnabled = 1u << 2;
inline constexpr std::uint16_t kFault = 1u << 3;
inline constexpr std::uint16_t kVoltageEnabled = 1u << 4;
inline constexpr std::uint16_t kQuickStopBit = 1u << 5;  // 0 = quick stop active
inline constexpr std::uint16_t kSwitchOnDisabled = 1u << 6;
inline constexpr std::uint16_t kWarning = 1u << 7;
inline constexpr std::uint16_t kTargetReached = 1u << 10;

enum class State {
  NotReadyToSwitchOn,
  SwitchOnDisabled,
  ReadyToSwitchOn,
  SwitchedOn,
  OperationEnabled,
  QuickStopActive,
  FaultReactionActive,
  Fault,
  Unknown,  // a bit pattern CiA 402 does not define
};

// A status word is in `state` when (word & mask) == value.
struct StatePattern {
  std::uint16_t mask, value;
  State state;
};
// The state patterns of the device-control state machine (CiA 402 table 30; ABB Drives and
// PROFIdrive status bits 0-6 mean the same): 0x4F for the states without a defined "switched
// on" bit, 0x6F for those where the quick-stop bit matters. Every drive profile reads these.
std::span<const StatePattern> state_patterns();
// The first pattern `status_word` matches; Unknown for none.
State decode(std::uint16_t status_word);

// Machine-readable identifier: "not_ready_to_switch_on", "switch_on_disabled",
// "ready_to_switch_on", "switched_on", "operation_enabled", "quick_stop_active",
// "fault_reaction_active", "fault", "unknown".
const char* to_string(State s);
// Words for an operator: "Operation enabled", "Fault", ...
const char* to_label(State s);
// e.g. "0x0627 Operation enabled"
std::string describe_status(std::uint16_t status_word);

// Name of a CiA 402 / DS 301 emergency error code, e.g. 0x2310 "Continuous over-current",
// 0x8130 "Heartbeat/life guard error (communication loss)"; "Manufacturer-specific fault"
// or "Unknown fault" for the rest, "No fault" for 0.
std::string fault_code_name(std::uint16_t code);
// The name alone, without the code: "Continuous over-current".
const char* fault_code_label(std::uint16_t code);

}  // namespace dualcrane::drivers::cia402
