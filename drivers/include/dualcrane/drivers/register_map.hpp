// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "dualcrane/params.hpp"

// Where each drive quantity lives in a drive's holding registers and how it is encoded. Drives
// from different vendors put the same CiA 402 objects at different addresses and in different
// word orders, so this is configuration, not code.
namespace dualcrane::drivers {

enum class WordOrder { HighFirst, LowFirst };

struct RegisterField {
  std::uint16_t address = 0;
  unsigned width = 16;  // 16 or 32 bits (32 = two consecutive registers)
  bool is_signed = false;
  WordOrder word_order = WordOrder::HighFirst;
  // Engineering value = raw * scale: 1e-6 for a position in um given in m.
  double scale = 1.0;

  std::uint16_t registers() const { return width == 32 ? 2 : 1; }
  // Raw value (sign-extended) from this field's registers.
  std::int64_t decode_raw(const std::uint16_t* regs) const;
  double decode(const std::uint16_t* regs) const {
    return static_cast<double>(decode_raw(regs)) * scale;
  }
  // Throws std::out_of_range naming `what` when value/scale does not fit in the width.
  std::vector<std::uint16_t> encode(double value, const std::string& what = "value") const;
  std::vector<std::uint16_t> encode_raw(std::int64_t raw, const std::string& what = "value") const;
};

// A run of consecutive registers read or written with one request.
struct RegisterBlock {
  std::uint16_t address;
  std::uint16_t count;
};

// Default map (holding registers, 32-bit values high word first):
//   0 control word, 1 status word, 2-3 target position int32 um, 4-5 target velocity int32 um/s,
//   6-7 actual position int32 um, 8-9 actual velocity int32 um/s, 10 fault code,
//   11 communication-loss timeout ms. A simulated drive with a crane behind it also serves the
//   swing sensors at 12-15 and the hook load at 16-17 (swing_sensor_registers below).
//
// A speed-reference drive (drive_profile.hpp) has no target or actual position, often no
// fault-code register and no watchdog register in its process data: those fields are nullopt
// there (its position then comes from a "position_sensor").
struct RegisterMap {
  RegisterField control_word{0, 16, false, WordOrder::HighFirst, 1.0};
  RegisterField status_word{1, 16, false, WordOrder::HighFirst, 1.0};
  std::optional<RegisterField> target_position =
      RegisterField{2, 32, true, WordOrder::HighFirst, 1e-6};  // m
  // The velocity feed-forward of a position drive, the speed reference of a speed drive.
  RegisterField target_velocity{4, 32, true, WordOrder::HighFirst, 1e-6};  // m/s
  std::optional<RegisterField> actual_position =
      RegisterField{6, 32, true, WordOrder::HighFirst, 1e-6};              // m
  RegisterField actual_velocity{8, 32, true, WordOrder::HighFirst, 1e-6};  // m/s
  std::optional<RegisterField> fault_code = RegisterField{10, 16, false, WordOrder::HighFirst, 1.0};
  // nullopt when the drive has no such register (then its own watchdog must be set up by hand).
  std::optional<RegisterField> comm_timeout =
      RegisterField{11, 16, false, WordOrder::HighFirst, 1e-3};  // s (register in ms)
  // A converter's acceleration ramp time [s] as the drive holds it (a drive parameter), read
  // once on connecting: a drive left at a slow ramp is caught although the drives file says
  // otherwise (check_live). None where the profile or the drive has no such register.
  std::optional<RegisterField> ramp_time;
  // A converter's own fieldbus-loss function, where it is a drive parameter rather than a
  // register the controller writes (ABB 58.14 and 58.16): the action the drive takes when the
  // master falls silent (a code its profile names, DriveProfile::comm_loss_actions) and the time
  // it waits [s]. Read once on connecting; the arm refuses a drive whose action does not stop it
  // or whose time exceeds the drives file's comm_loss_timeout_ms (docs/drives.md).
  std::optional<RegisterField> comm_loss_action;
  std::optional<RegisterField> comm_loss_time;
  // The drive's cyclic process data where it is one run of registers the drive answers as a
  // whole, its unused words included (ABB "classic" CW..ACT2 at 0..5, G120 STW1..NIST_A at
  // 40100..40111): a read may span it, so the feedback read takes in the control word and the
  // speed reference, and another master's writes come back as on a CiA 402 drive.
  std::optional<RegisterBlock> process_data;

  static RegisterMap defaults() { return {}; }

  // The word order of the map's 32-bit values (that of actual_position where it has one): the
  // sensors the drive serves beside them use it too.
  WordOrder word_order() const {
    return actual_position ? actual_position->word_order : actual_velocity.word_order;
  }
  // (name, field) for every mapped field; names as in the JSON drives file.
  std::vector<std::pair<std::string, RegisterField>> fields() const;
  // One past the highest mapped register.
  std::uint16_t end_address() const;
  // Whether some mapped field covers `address` (a read may bridge a gap of such registers).
  bool maps(unsigned address) const;
  // Whether every register in [from, end) is mapped (a read spanning them earns no exception).
  bool maps_all(unsigned from, unsigned end) const;
  // Blocks the controller reads every cycle: status word, fault code, actual position and
  // velocity and the communication-loss timeout, with gaps bridged only where every register in
  // between is mapped, and the control word where a block takes it in so (default map: one
  // read of registers 0..11).
  std::vector<RegisterBlock> feedback_blocks() const;
  // Widens one of `blocks` to take in the control word (feedback_blocks).
  void join_control_word(std::vector<RegisterBlock>& blocks) const;
  // Empty when consistent; else one issue per field that overlaps another (the later of the
  // two), has a bad width or a zero/non-finite scale, its field the JSON path under `prefix`.
  std::vector<ValidationIssue> problems(const std::string& prefix = "registers") const;
};

// The sensors a simulated drive serves while a simulated crane stands behind it
// (SimulatedCrane; exception 02 otherwise), in `m`'s 32-bit word order (that of
// actual_position):
//   12-13 this trolley's rope angle from the vertical, int32 urad (unit 1: theta1, unit 2:
//   theta2), 14-15 the payload tilt theta3, int32 urad, 16-17 this crane's hook load (its
//   rope's tension, unit 1: T1, unit 2: T2), int32 in 0.1 N; 22-23 this crane's rope length,
//   int32 um (kRopeLengthRegister).
// A drives file reads them (or a real inclinometer, load cell or hoist encoder anywhere else)
// through a drive's "sensor", "hook_load" and "rope_length_sensor".
struct SwingSensorRegisters {
  RegisterField rope_angle;
  RegisterField payload_tilt;
  RegisterField hook_load;
  RegisterField rope_length;
};
SwingSensorRegisters swing_sensor_registers(const RegisterMap& m);
inline constexpr std::uint16_t kSwingAngleRegister = 12;
inline constexpr std::uint16_t kPayloadTiltRegister = 14;
inline constexpr double kSwingSensorScale = 1e-6;  // rad per count
inline constexpr std::uint16_t kHookLoadRegister = 16;
// N per count: 0.1 N resolves a 5 kN hook load to 20 ppm, and int32 reaches 214 MN.
inline constexpr double kHookLoadScale = 0.1;
// A simulated drive also serves its trolley's position as an external encoder would (a
// converter has none of its own in the process data): int32 um at 18-19 (a drives file reads it
// through a "position_sensor").
inline constexpr std::uint16_t kPositionEncoderRegister = 18;
inline constexpr double kPositionEncoderScale = 1e-6;  // m per count
// And its crane's rope length as a hoist encoder would give it, int32 um at 22-23 (20 is the
// CiA 402 velocity map's ramp; a drives file reads it through a "rope_length_sensor").
inline constexpr std::uint16_t kRopeLengthRegister = 22;

// Smallest set of contiguous register blocks (each <= `max_block` registers) covering `fields`,
// so the client reads status, positions and fault code with as few requests as the map allows.
std::vector<RegisterBlock> cover_blocks(const std::vector<RegisterField>& fields,
                                        std::uint16_t max_block = 125);

}  // namespace dualcrane::drivers
