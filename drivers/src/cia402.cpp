// SPDX-License-Identifier: GPL-3.0-or-later
#include "dualcrane/drivers/cia402.hpp"

#include <cstdio>

namespace dualcrane::drivers::cia402 {

namespace {
constexpr StatePattern kPatterns[] = {
    {0x4F, 0x00, State::NotReadyToSwitchOn},  {0x4F, 0x40, State::SwitchOnDisabled},
    {0x4F, 0x0F, State::FaultReactionActive}, {0x4F, 0x08, State::Fault},
    {0x6F, 0x21, State::ReadyToSwitchOn},     {0x6F, 0x23, State::SwitchedOn},
    {0x6F, 0x27, State::OperationEnabled},    {0x6F, 0x07, State::QuickStopActive},
};
}  // namespace

std::span<const StatePattern> state_patterns() {
  return kPatterns;
}

State decode(std::uint16_t sw) {
  for (const auto& p : kPatterns) {
    if ((sw & p.mask) == p.value) return p.state;
  }
  return State::Unknown;
}

const char* to_string(State s) {
  switch (s) {
    case State::NotReadyToSwitchOn:
      return "not_ready_to_switch_on";
    case State::SwitchOnDisabled:
      return "switch_on_disabled";
    case State::ReadyToSwitchOn:
      return "ready_to_switch_on";
    case State::SwitchedOn:
      return "switched_on";
    case State::OperationEnabled:
      return "operation_enabled";
    case State::QuickStopActive:
      return "quick_stop_active";
    case State::FaultReactionActive:
      return "fault_reaction_active";
    case State::Fault:
      return "fault";
    case State::Unknown:
      break;
  }
  return "unknown";
}

const char* to_label(State s) {
  switch (s) {
    case State::NotReadyToSwitchOn:
      return "Not ready to switch on";
    case State::SwitchOnDisabled:
      return "Switch on disabled";
    case State::ReadyToSwitchOn:
      return "Ready to switch on";
    case State::SwitchedOn:
      return "Switched on";
    case State::OperationEnabled:
      return "Operation enabled";
    case State::QuickStopActive:
      return "Quick stop active";
    case State::FaultReactionActive:
      return "Fault reaction active";
    case State::Fault:
      return "Fault";
    case State::Unknown:
      break;
  }
  return "Unknown state";
}

std::string describe_status(std::uint16_t sw) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%04X ", static_cast<unsigned>(sw));
  return buf + std::string(to_label(decode(sw)));
}

const char* fault_code_label(std::uint16_t code) {
  struct Entry {
    std::uint16_t code;
    const char* name;
  };
  // DS 301 emergency codes as used by CiA 402 drives.
  static constexpr Entry table[] = {
      {0x0000, "No fault"},
      {0x1000, "Generic error"},
      {0x2310, "Continuous over-current"},
      {0x2320, "Short circuit / earth leakage"},
      {0x3110, "Mains over-voltage"},
      {0x3120, "Mains under-voltage"},
      {0x3210, "DC link over-voltage"},
      {0x3220, "DC link under-voltage"},
      {0x4210, "Excess temperature device"},
      {0x4310, "Excess temperature drive"},
      {0x5530, "Data storage (EEPROM) fault"},
      {0x7121, "Motor blocked"},
      {0x7305, "Incremental sensor 1 fault"},
      {0x8130, "Heartbeat/life guard error (communication loss)"},
      {0x8611, "Following error"},
      {0x8612, "Reference limit"},
      {0xFF00, "Manufacturer-specific fault"},
  };
  for (const auto& e : table) {
    if (e.code == code) return e.name;
  }
  return code >= 0xFF00 ? "Manufacturer-specific fault" : "Unknown fault";
}

std::string fault_code_name(std::uint16_t code) {
  const char* name = fault_code_label(code);
  if (code == 0) return name;
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%04X ", static_cast<unsigned>(code));
  return buf + std::string(name);
}

}  // namespace dualcrane::drivers::cia402
