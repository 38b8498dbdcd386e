// SPDX-License-Identifier: GPL-3.0-or-later
#include "dualcrane/drivers/register_map.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "dualcrane/messages.hpp"

namespace dualcrane::drivers {
namespace {
constexpr unsigned kMaxReadBlock = 125;
}  // namespace

std::int64_t RegisterField::decode_raw(const std::uint16_t* regs) const {
  if (width == 32) {
    const std::uint32_t hi = word_order == WordOrder::HighFirst ? regs[0] : regs[1];
    const std::uint32_t lo = word_order == WordOrder::HighFirst ? regs[1] : regs[0];
    const std::uint32_t u = (hi << 16) | lo;
    return is_signed ? static_cast<std::int64_t>(static_cast<std::int32_t>(u))
                     : static_cast<std::int64_t>(u);
  }
  return is_signed ? static_cast<std::int64_t>(static_cast<std::int16_t>(regs[0]))
                   : static_cast<std::int64_t>(regs[0]);
}

std::vector<std::uint16_t> RegisterField::encode_raw(std::int64_t raw,
                                                     const std::string& what) const {
  const std::int64_t lo = is_signed ? -(std::int64_t{1} << (width - 1)) : 0;
  const std::int64_t hi =
      is_signed ? (std::int64_t{1} << (width - 1)) - 1 : (std::int64_t{1} << width) - 1;
  if (raw < lo || raw > hi) {
    throw std::out_of_range(what + ": raw value " + std::to_string(raw) + " outside " +
                            std::to_string(lo) + ".." + std::to_string(hi) + " of a " +
                            (is_signed ? "signed " : "unsigned ") + std::to_string(width) +
                            "-bit register");
  }
  const auto u = static_cast<std::uint32_t>(raw);
  if (width == 16) return {static_cast<std::uint16_t>(u & 0xFFFF)};
  const auto h = static_cast<std::uint16_t>(u >> 16);
  const auto l = static_cast<std::uint16_t>(u & 0xFFFF);
  return word_order == WordOrder::HighFirst ? std::vector<std::uint16_t>{h, l}
                                            : std::vector<std::uint16_t>{l, h};
}

std::vector<std::uint16_t> RegisterField::encode(double value, const std::string& what) const {
  const double raw = value / scale;
  if (!std::isfinite(raw) || std::fabs(raw) > 9.0e15) {
    throw std::out_of_range(what + ": value " + std::to_string(value) + " is not representable");
  }
  return encode_raw(std::llround(raw), what);
}

std::vector<std::pair<std::string, RegisterField>> RegisterMap::fields() const {
  std::vector<std::pair<std::string, RegisterField>> f;
  const auto add = [&](const char* name, const std::optional<RegisterField>& field) {
    if (field) f.emplace_back(name, *field);
  };
  add("control_word", control_word);
  add("status_word", status_word);
  add("target_position", target_position);
  add("target_velocity", target_velocity);
  add("actual_position", actual_position);
  add("actual_velocity", actual_velocity);
  add("fault_code", fault_code);
  add("comm_timeout", comm_timeout);
  add("ramp_time", ramp_time);
  add("comm_loss_action", comm_loss_action);
  add("comm_loss_time", comm_loss_time);
  return f;
}

std::uint16_t RegisterMap::end_address() const {
  unsigned end = 0;
  for (const auto& [name, f] : fields()) end = std::max(end, unsigned{f.address} + f.registers());
  return static_cast<std::uint16_t>(std::min(end, 0xFFFFu));
}

// Each issue names the register field's own path ("drives[0].registers.target_velocity.address"),
// so the Drives tab marks that field and a file error points at that key.
std::vector<ValidationIssue> RegisterMap::problems(const std::string& prefix) const {
  std::vector<ValidationIssue> out;
  const auto all = fields();
  for (const auto& [name, f] : all) {
    const std::string path = prefix + "." + name;
    if (f.width != 16 && f.width != 32) {
      out.push_back({path + ".width", double(f.width),
                     out_of_range_text(path + ".width", f.width, "", "16 or 32"), "", "16 or 32"});
    }
    if (!std::isfinite(f.scale) || f.scale == 0.0) {
      out.push_back({path + ".scale", f.scale,
                     out_of_range_text(path + ".scale", f.scale, "", "finite and non-zero"), "",
                     "finite and non-zero"});
    }
    if (unsigned{f.address} + f.registers() > 0x10000u) {
      out.push_back({path + ".address", double(f.address),
                     path + ".address: " + std::to_string(f.address) + " runs past register 65535",
                     "", "<= 65536 - registers"});
    }
  }
  if (process_data) {
    const std::string path = prefix + ".process_data.count";
    const unsigned n = process_data->count;
    if (n < 1 || n > kMaxReadBlock || unsigned{process_data->address} + n > 0x10000u) {
      out.push_back({path, double(n),
                     out_of_range_text(path, n, "", "1..125, ending at or before register 65535"),
                     "", "1..125"});
    }
  }
  // Control and status words are single CiA 402 objects; a 32-bit one is a mistake in the file.
  for (const auto& [name, f] :
       {std::pair{"control_word", control_word}, {"status_word", status_word}}) {
    if (f.width == 16) continue;
    const std::string path = prefix + "." + name + ".width";
    out.push_back({path, double(f.width), path + " must be 16 (one CiA 402 object)", "", "16"});
  }
  for (std::size_t i = 0; i < all.size(); ++i) {
    for (std::size_t j = i + 1; j < all.size(); ++j) {
      const auto& a = all[i].second;
      const auto& b = all[j].second;
      const unsigned a0 = a.address, a1 = a0 + a.registers();
      const unsigned b0 = b.address, b1 = b0 + b.registers();
      if (a0 >= b1 || b0 >= a1) continue;
      const std::string path = prefix + "." + all[j].first + ".address";
      out.push_back({path, double(b0),
                     prefix + "." + all[i].first + " (register " + std::to_string(a0) +
                         ") overlaps " + prefix + "." + all[j].first + " (register " +
                         std::to_string(b0) + ")"});
    }
  }
  return out;
}

std::vector<RegisterBlock> cover_blocks(const std::vector<RegisterField>& fields,
                                        std::uint16_t max_block) {
  std::vector<std::pair<unsigned, unsigned>> spans;
  for (const auto& f : fields) spans.emplace_back(f.address, f.address + f.registers());
  std::sort(spans.begin(), spans.end());
  std::vector<RegisterBlock> out;
  unsigned start = 0, end = 0;
  bool open = false;
  for (const auto& [a, b] : spans) {
    // Only touching spans merge: a gap may be unmapped, and reading it would earn exception 02.
    if (open && a <= end && std::max(end, b) - start <= max_block) {
      end = std::max(end, b);
      continue;
    }
    if (open)
      out.push_back({static_cast<std::uint16_t>(start), static_cast<std::uint16_t>(end - start)});
    start = a;
    end = b;
    open = true;
  }
  if (open)
    out.push_back({static_cast<std::uint16_t>(start), static_cast<std::uint16_t>(end - start)});
  return out;
}

SwingSensorRegisters swing_sensor_registers(const RegisterMap& m) {
  const WordOrder w = m.word_order();
  return {RegisterField{kSwingAngleRegister, 32, true, w, kSwingSensorScale},
          RegisterField{kPayloadTiltRegister, 32, true, w, kSwingSensorScale},
          RegisterField{kHookLoadRegister, 32, true, w, kHookLoadScale},
          RegisterField{kRopeLengthRegister, 32, true, w, kPositionEncoderScale}};
}

bool RegisterMap::maps(unsigned address) const {
  if (process_data && address >= process_data->address &&
      address < unsigned{process_data->address} + process_data->count)
    return true;
  for (const auto& [name, f] : fields()) {
    if (address >= f.address && address < unsigned{f.address} + f.registers()) return true;
  }
  return false;
}

bool RegisterMap::maps_all(unsigned from, unsigned end) const {
  for (unsigned a = from; a < end; ++a)
    if (!maps(a)) return false;
  return true;
}

std::vector<RegisterBlock> RegisterMap::feedback_blocks() const {
  // The watchdog register too, so that its value is supervised every cycle (with the default
  // map one more register in the same read).
  std::vector<RegisterField> read{status_word, actual_velocity};
  for (const auto* f : {&fault_code, &actual_position, &comm_timeout})
    if (*f) read.push_back(**f);
  auto blocks = cover_blocks(read);
  std::vector<RegisterBlock> out;
  for (const auto& b : blocks) {
    if (!out.empty()) {
      auto& last = out.back();
      const unsigned gap_from = unsigned{last.address} + last.count;
      if (unsigned{b.address} + b.count - last.address <= kMaxReadBlock &&
          maps_all(gap_from, b.address)) {
        last.count = static_cast<std::uint16_t>(unsigned{b.address} + b.count - last.address);
        continue;
      }
    }
    out.push_back(b);
  }
  join_control_word(out);
  return out;
}

// The control word is read back where a block can take it in (only mapped registers between,
// default map: 0..11), never in a read of its own: a second request each cycle would cost a
// slow serial bus more than the check is worth there.
void RegisterMap::join_control_word(std::vector<RegisterBlock>& blocks) const {
  const unsigned c_from = control_word.address, c_end = c_from + control_word.registers();
  for (auto& b : blocks) {
    const unsigned from = std::min<unsigned>(b.address, c_from);
    const unsigned end = std::max(unsigned{b.address} + b.count, c_end);
    if (end - from > kMaxReadBlock || !maps_all(from, end)) continue;
    b.address = static_cast<std::uint16_t>(from);
    b.count = static_cast<std::uint16_t>(end - from);
    return;
  }
}

}  // namespace dualcrane::drivers
