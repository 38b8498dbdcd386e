// SPDX-License-Identifier: GPL-3.0-or-later
#include "dualcrane/drivers/drives_config.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "dualcrane/config.hpp"
#include "dualcrane/drivers/drives_fields.hpp"
#include "dualcrane/files.hpp"
#include "dualcrane/json_document.hpp"
#include "dualcrane/params.hpp"
#include "input_messages.hpp"

namespace dualcrane::drivers {
namespace {

using detail::fail_text;
using detail::number_text;
using detail::require_in;
using nlohmann::json;

// Walks one JSON object: typed getters that name the full path on error, and a final check
// that every key was understood (a misspelt limit must not silently fall back to a default).
class Obj {
 public:
  Obj(const json& j, std::string path) : j_(j), path_(std::move(path)) {
    if (!j_.is_object()) {
      throw InputError(
          path_.empty() ? "drives" : path_,
          (path_.empty() ? std::string("the drives file") : path_) + " must be a JSON object");
    }
  }
  std::string at(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  bool has(const std::string& key) {
    known_.insert(key);
    return j_.contains(key) && !j_.at(key).is_null();
  }
  const json& raw(const std::string& key) {
    known_.insert(key);
    return j_.at(key);
  }
  void number(const std::string& key, double& out, const NumberRange& r) {
    if (!has(key)) return;
    const json& v = j_.at(key);
    if (!v.is_number()) throw InputError(at(key), at(key) + " must be a number");
    out = v.get<double>();
    require_in(at(key), out, r.lo, r.lo_inclusive, r.hi, r.hi_inclusive, r.unit);
  }
  // An optional setting: set only when the file gives it, checked against the same range.
  void number(const std::string& key, std::optional<double>& out, const NumberRange& r) {
    if (!has(key)) return;
    double v = 0;
    number(key, v, r);
    out = v;
  }
  // Every number of one of the tables (drives_fields.hpp), in its order.
  template <class Owner>
  void numbers(std::span<const NumberField<Owner>> table, Owner& owner) {
    for (const NumberField<Owner>& f : table) {
      if (!has(f.key)) continue;  // an optional one stays unset, a default stays
      double v = 0;
      number(f.key, v, *f.range);
      f.set(owner, v);
    }
  }
  template <class Int>
  void integer(const std::string& key, Int& out, long long lo, long long hi) {
    if (!has(key)) return;
    const json& v = j_.at(key);
    double d = 0;
    if (v.is_number()) {
      d = v.get<double>();
    } else if (v.is_string()) {
      // Register addresses and fault codes are often written in hex by drive manuals.
      const auto s = v.get<std::string>();
      try {
        std::size_t used = 0;
        d = static_cast<double>(std::stoll(s, &used, 0));
        if (used != s.size()) throw std::invalid_argument(s);
      } catch (const std::exception&) {
        fail_text(at(key), s, "an integer " + std::to_string(lo) + ".." + std::to_string(hi));
      }
    } else {
      throw InputError(at(key), at(key) + " must be an integer");
    }
    if (d != std::floor(d) || d < static_cast<double>(lo) || d > static_cast<double>(hi)) {
      detail::fail_range(at(key), d,
                         "an integer " + std::to_string(lo) + ".." + std::to_string(hi));
    }
    out = static_cast<Int>(d);
  }
  void boolean(const std::string& key, bool& out) {
    if (!has(key)) return;
    if (!j_.at(key).is_boolean()) throw InputError(at(key), at(key) + " must be true or false");
    out = j_.at(key).get<bool>();
  }
  void string(const std::string& key, std::string& out) {
    if (!has(key)) return;
    if (!j_.at(key).is_string()) throw InputError(at(key), at(key) + " must be a string");
    out = j_.at(key).get<std::string>();
  }
  void finish() const {
    std::vector<std::string> unknown;
    for (auto it = j_.begin(); it != j_.end(); ++it) {
      if (!known_.count(it.key())) unknown.push_back(at(it.key()));
    }
    if (unknown.empty()) return;
    std::vector<std::string> shown;
    for (const auto& u : unknown) shown.push_back(clipped(u));
    throw InputError(unknown.front(), "unknown key" + std::string(unknown.size() > 1 ? "s" : "") +
                                          " in the drives file: " + bounded_list(shown));
  }

 private:
  const json& j_;
  std::string path_;
  std::set<std::string> known_;
};

const char* word_order_name(WordOrder w) {
  return w == WordOrder::HighFirst ? "high_first" : "low_first";
}

void read_word_order(Obj& o, WordOrder& out) {
  if (!o.has("word_order")) return;
  std::string w;
  o.string("word_order", w);
  if (w == "high_first")
    out = WordOrder::HighFirst;
  else if (w == "low_first")
    out = WordOrder::LowFirst;
  else
    fail_text(o.at("word_order"), w, "\"high_first\" or \"low_first\"");
}

// Address, width, signedness and word order of a register field (scale is the caller's).
void read_field_layout(Obj& o, RegisterField& f) {
  o.integer("address", f.address, 0, 65535);
  o.integer("width", f.width, 16, 32);
  if (f.width != 16 && f.width != 32) {
    detail::fail_range(o.at("width"), f.width, "16 or 32");
  }
  o.boolean("signed", f.is_signed);
  read_word_order(o, f.word_order);
}

void read_field(Obj& parent, const std::string& key, RegisterField& f) {
  Obj o(parent.raw(key), parent.at(key));
  read_field_layout(o, f);
  if (o.has("scale")) {
    const json& v = o.raw("scale");
    if (!v.is_number()) throw InputError(o.at("scale"), o.at("scale") + " must be a number");
    f.scale = v.get<double>();
    if (!std::isfinite(f.scale) || f.scale == 0.0) {
      detail::fail_range(o.at("scale"), f.scale, "finite and non-zero");
    }
  }
  o.finish();
}

// The register fields a drive may lack, by their drives-file key.
const std::pair<const char*, std::optional<RegisterField> RegisterMap::*> kOptionalRegisters[] = {
    {"target_position", &RegisterMap::target_position},
    {"actual_position", &RegisterMap::actual_position},
    {"fault_code", &RegisterMap::fault_code},
    {"comm_timeout", &RegisterMap::comm_timeout},
    {"ramp_time", &RegisterMap::ramp_time},
    {"comm_loss_action", &RegisterMap::comm_loss_action},
    {"comm_loss_time", &RegisterMap::comm_loss_time},
};

// "process_data": { "address": A, "count": N } (a run the drive answers as a whole) or null.
void read_process_data(Obj& d, Obj& r, RegisterMap& m) {
  if (!r.has("process_data")) {
    if (d.raw("registers").contains("process_data")) m.process_data.reset();
    return;
  }
  Obj o(r.raw("process_data"), r.at("process_data"));
  RegisterBlock b = m.process_data.value_or(RegisterBlock{0, 1});
  o.integer("address", b.address, 0, 65535);
  o.integer("count", b.count, 1, 125);
  o.finish();
  m.process_data = b;
}

void read_registers(Obj& d, RegisterMap& m) {
  if (!d.has("registers")) return;
  Obj r(d.raw("registers"), d.at("registers"));
  const std::pair<const char*, RegisterField*> fields[] = {
      {"control_word", &m.control_word},
      {"status_word", &m.status_word},
      {"target_velocity", &m.target_velocity},
      {"actual_velocity", &m.actual_velocity},
  };
  for (const auto& [key, f] : fields) {
    if (r.has(key)) read_field(r, key, *f);
  }
  // The fields a drive may lack: null removes one (a converter has no target position, a drive
  // without a watchdog register none of that); given, it starts from the default map's, or for
  // a converter's parameters from the profile that has them.
  RegisterMap defaults;
  defaults.ramp_time = profile(ProfileId::Cia402Pv).default_map().ramp_time;
  const RegisterMap abb = profile(ProfileId::AbbDrives).default_map();
  defaults.comm_loss_action = abb.comm_loss_action;
  defaults.comm_loss_time = abb.comm_loss_time;
  for (const auto& [key, member] : kOptionalRegisters) {
    auto& f = m.*member;
    if (r.has(key)) {
      if (!f) f = defaults.*member;
      read_field(r, key, *f);
    } else if (d.raw("registers").contains(key)) {
      f.reset();
    }
  }
  read_process_data(d, r, m);
  r.finish();
  const auto problems = m.problems(d.at("registers"));
  if (!problems.empty()) {
    const ValidationIssue& i = problems.front();
    throw InputError(i.field, i.message, i.value, i.unit, i.allowed);
  }
}

// "profile" first: its register layout is the default the file's "registers" amend, and its
// reference word's scale follows speed.reference_speed_m_s.
void read_profile(Obj& d, DriveConfig& c) {
  std::string key = profile(c.profile).key;
  d.string("profile", key);
  const DriveProfile* p = find_profile(key);
  if (!p) fail_text(d.at("profile"), key, profile_keys());
  if (d.has("speed")) {
    Obj o(d.raw("speed"), d.at("speed"));
    o.numbers<SpeedDrive>(fields::kSpeed, c.speed);
    o.finish();
  }
  c.use_profile(p->id);
}

void read_faults(Obj& s, FaultInjection& f) {
  if (!s.has("faults")) return;
  Obj o(s.raw("faults"), s.at("faults"));
  o.numbers<FaultInjection>(fields::kFaults, f);
  o.integer("fault_code", f.fault_code, 0, 0xFFFF);
  o.finish();
}

void read_sim(Obj& d, SimDriveParams& p) {
  if (!d.has("sim")) return;
  Obj s(d.raw("sim"), d.at("sim"));
  s.numbers<SimDriveParams>(fields::kSim, p);
  read_faults(s, p.faults);
  s.finish();
}

void read_limits(Obj& d, DriveLimits& l) {
  if (!d.has("limits")) return;
  Obj o(d.raw("limits"), d.at("limits"));
  o.numbers<DriveLimits>(fields::kLimits, l);
  o.finish();  // travel_min_m < travel_max_m is one of validate()'s rules across fields
}

// A sensor's own unit id, when it answers at another unit than its drive.
std::optional<std::uint8_t> read_unit_id(Obj& o) {
  if (!o.has("unit_id")) return std::nullopt;
  std::uint8_t unit = 0;
  o.integer("unit_id", unit, 0, 255);
  return unit;
}

// A sensor's register has no default: it depends on the device (the simulator's is named).
void require_register(Obj& o, const std::string& key, const std::string& what,
                      std::uint16_t simulators) {
  if (o.has(key)) return;
  throw InputError(o.at(key), o.at(key) + " is required: the holding register of the " + what +
                                  " (the simulator's is " + std::to_string(simulators) + ")");
}

void read_sensor(Obj& d, DriveConfig& c) {
  if (!d.has("sensor")) return;
  Obj o(d.raw("sensor"), d.at("sensor"));
  SwingSensor s;
  s.unit_id = read_unit_id(o);
  require_register(o, "register", "angle", kSwingAngleRegister);
  o.integer("register", s.register_address, 0, 65534);
  if (o.has("scale")) {
    const json& v = o.raw("scale");
    if (!v.is_number()) throw InputError(o.at("scale"), o.at("scale") + " must be a number");
    s.scale = v.get<double>();
    if (!std::isfinite(s.scale) || s.scale == 0.0) {
      detail::fail_range(o.at("scale"), s.scale, "finite and non-zero", "rad per count");
    }  // its magnitude is validate()'s: a config built in code gets the same check
  }
  o.finish();
  c.sensor = s;
}

// A register a sensor serves (a load cell, an encoder): its unit, its address (required: it
// depends on the device; `simulators` is the simulator's), its layout in the drive map's word
// order by default, and its scale in `scale`'s range.
std::optional<std::uint8_t> read_sensor_register(Obj& o, const DriveConfig& c, RegisterField& f,
                                                 const std::string& what, std::uint16_t simulators,
                                                 const NumberRange& scale) {
  f.word_order = c.registers.word_order();
  const auto unit = read_unit_id(o);
  require_register(o, "address", what, simulators);
  read_field_layout(o, f);
  o.number("scale", f.scale, scale);
  return unit;
}

void read_hook_load(Obj& d, DriveConfig& c) {
  if (!d.has("hook_load")) return;
  Obj o(d.raw("hook_load"), d.at("hook_load"));
  HookLoadSensor h;
  h.unit_id =
      read_sensor_register(o, c, h.field, "hook load", kHookLoadRegister, ranges::kHookLoadScaleN);
  o.finish();
  c.hook_load = h;
}

// An encoder's position in metres (a trolley's, or a hoist's as its rope length): the register,
// the offset and the sign.
std::optional<PositionSensor> read_position_like(Obj& d, const DriveConfig& c, const char* key,
                                                 const std::string& what,
                                                 std::uint16_t simulators) {
  if (!d.has(key)) return std::nullopt;
  Obj o(d.raw(key), d.at(key));
  PositionSensor s;
  s.unit_id = read_sensor_register(o, c, s.field, what, simulators, ranges::kPositionScaleM);
  o.numbers<PositionSensor>(fields::kPositionSensor, s);
  o.integer("direction", s.direction, -1, 1);
  if (s.direction == 0) fail_text(o.at("direction"), "0", "1 or -1");
  o.finish();
  return s;
}

void read_position_sensor(Obj& d, DriveConfig& c) {
  c.position_sensor =
      read_position_like(d, c, "position_sensor", "position", kPositionEncoderRegister);
  c.rope_sensor =
      read_position_like(d, c, "rope_length_sensor", "rope length", kRopeLengthRegister);
}

// A hoist drive's "rope_length": { "direction": ±1, "offset_m": X }.
void read_rope_mapping(Obj& d, RopeMapping& m) {
  if (!d.has("rope_length")) return;
  Obj o(d.raw("rope_length"), d.at("rope_length"));
  o.numbers<RopeMapping>(fields::kRopeMapping, m);
  o.integer("direction", m.direction, -1, 1);
  if (m.direction == 0) fail_text(o.at("direction"), "0", "1 or -1");
  o.finish();
}

// Drive `i` of the file (its position in "drives"), the `k`-th of its role; `rope` is read for
// a hoist only ("rope_length" elsewhere is an unknown key).
DriveConfig read_drive(const json& j, int i, bool hoist, int k, RopeMapping* rope) {
  DriveConfig c;
  c.name = (hoist ? "hoist" : "trolley") + std::to_string(k + 1);
  c.unit_id = static_cast<std::uint8_t>(i + 1);
  Obj d(j, "drives[" + std::to_string(i) + "]");
  if (d.has("role")) (void)d.raw("role");  // read by drive_role
  d.string("name", c.name);
  d.string("comment", c.comment);
  if (c.name.empty() || c.name.size() > 64) fail_text(d.at("name"), c.name, "1..64 characters");
  std::string transport = "sim";
  d.string("transport", transport);
  if (transport == "tcp")
    c.transport = Transport::Tcp;
  else if (transport == "rtu")
    c.transport = Transport::Rtu;
  else if (transport == "sim")
    c.transport = Transport::Sim;
  else
    fail_text(d.at("transport"), transport, "\"tcp\", \"rtu\" or \"sim\"");

  // Transport keys are only accepted where they mean something, so a "port" on an RTU drive
  // (a likely copy-paste mistake) is reported rather than ignored.
  if (c.transport == Transport::Tcp) {
    d.string("host", c.tcp.host);
    if (c.tcp.host.empty()) fail_text(d.at("host"), c.tcp.host, "a host name or IP address");
    c.tcp.port = 502;
    d.integer("port", c.tcp.port, 1, 65535);
    d.integer("unit_id", c.unit_id, 0, 255);
  } else if (c.transport == Transport::Rtu) {
    d.string("device", c.serial.device);
    if (c.serial.device.empty()) {
      throw InputError(d.at("device"), d.at("device") + " is required for transport \"rtu\"");
    }
    d.integer("baud", c.serial.format.baud, 300, 4000000);
    std::string parity = "E";
    d.string("parity", parity);
    if (parity == "N" || parity == "none")
      c.serial.format.parity = 'N';
    else if (parity == "E" || parity == "even")
      c.serial.format.parity = 'E';
    else if (parity == "O" || parity == "odd")
      c.serial.format.parity = 'O';
    else
      fail_text(d.at("parity"), parity, "\"N\", \"E\" or \"O\"");
    d.integer("data_bits", c.serial.format.data_bits, 7, 8);
    d.integer("stop_bits", c.serial.format.stop_bits, 1, 2);
    d.number("turnaround_ms", c.serial.turnaround_ms, ranges::kTurnaroundMs);
    d.integer("unit_id", c.unit_id, 1, 247);
  } else {
    d.integer("unit_id", c.unit_id, 0, 255);
  }
  d.numbers<DriveConfig>(fields::kDrive, c);
  d.boolean("fieldbus_loss_stop_in_drive", c.fieldbus_loss_stop_in_drive);
  read_limits(d, c.limits);
  read_profile(d, c);
  read_registers(d, c.registers);
  read_position_sensor(d, c);
  read_sim(d, c.sim);
  read_sensor(d, c);
  read_hook_load(d, c);
  if (hoist) read_rope_mapping(d, *rope);
  d.finish();
  return c;
}

// "role": "trolley" (the default) or "hoist".
bool drive_role(const json& j, int i) {
  const std::string at = "drives[" + std::to_string(i) + "].role";
  if (!j.is_object() || !j.contains("role") || j.at("role").is_null()) return false;
  const json& v = j.at("role");
  if (!v.is_string()) throw InputError(at, at + " must be a string");
  const std::string r = v.get<std::string>();
  if (r == "hoist") return true;
  if (r != "trolley") fail_text(at, r, "\"trolley\" or \"hoist\"");
  return false;
}

// A table's numbers into `o`; an optional one only when set.
template <class Owner>
void write_numbers(json& o, std::span<const NumberField<Owner>> table, const Owner& owner) {
  for (const NumberField<Owner>& f : table) {
    if (const auto v = f.get(owner)) o[f.key] = *v;
  }
}

json field_json(const RegisterField& f) {
  return {{"address", f.address},
          {"width", f.width},
          {"signed", f.is_signed},
          {"word_order", word_order_name(f.word_order)},
          {"scale", f.scale}};
}

struct BusUse {
  std::uint16_t write_regs = 0;
  std::vector<RegisterBlock> read_blocks;
};

BusUse bus_use(const DriveConfig& d) {
  BusUse u;
  const auto& m = d.registers;
  std::vector<RegisterField> written{m.target_velocity};
  if (m.target_position) written.push_back(*m.target_position);
  for (const auto& b : cover_blocks(written)) u.write_regs += b.count;
  u.read_blocks = m.feedback_blocks();
  if (d.position_sensor)
    u.read_blocks.push_back(
        {d.position_sensor->field.address, d.position_sensor->field.registers()});
  if (d.sensor) u.read_blocks.push_back({d.sensor->register_address, 2});
  if (d.hook_load)
    u.read_blocks.push_back({d.hook_load->field.address, d.hook_load->field.registers()});
  if (d.rope_sensor)
    u.read_blocks.push_back({d.rope_sensor->field.address, d.rope_sensor->field.registers()});
  return u;
}

// An issue of a rule across fields, which has no one value and range to show (the message says
// what the fields hold and why they do not go together).
ValidationIssue issue(std::string field, std::string message) {
  return {std::move(field), std::nan(""), std::move(message)};
}

// The hook load's register against everything else read from its unit: a load cell that shares
// a register with the position or the angle would report one of them as a load.
std::vector<ValidationIssue> hook_load_problems(const DriveConfig& d, const std::string& p) {
  std::vector<ValidationIssue> out;
  const RegisterField& h = d.hook_load->field;
  const std::string me = p + ".hook_load";
  if (h.width != 16 && h.width != 32) {
    out.push_back(issue(me + ".width", out_of_range_text(me + ".width", h.width, "", "16 or 32")));
    return out;
  }
  const unsigned h0 = h.address, h1 = h0 + h.registers();
  if (h1 > 0x10000u) {
    out.push_back(issue(me + ".address",
                        out_of_range_text(me + ".address", h.address, "",
                                          "an address whose " + std::to_string(h.registers()) +
                                              " registers end at 65535")));
    return out;
  }
  const auto overlap = [&](const std::string& other, unsigned a0, unsigned a1) {
    if (!(h0 < a1 && a0 < h1)) return;
    out.push_back(issue(me + ".address", me + " (register " + std::to_string(h0) + ") overlaps " +
                                             other + " (register " + std::to_string(a0) +
                                             "): a hook load needs registers of its own"));
  };
  if (d.hook_load_unit() == d.unit_id) {
    for (const auto& [name, f] : d.registers.fields())
      overlap(p + ".registers." + name, f.address, unsigned{f.address} + f.registers());
  }
  if (d.sensor && d.sensor_unit() == d.hook_load_unit()) {
    const RegisterField s = d.sensor_field();
    overlap(p + ".sensor", s.address, unsigned{s.address} + s.registers());
  }
  // A simulated drive serves only its own crane's load: another unit is nowhere to be read.
  if (d.transport == Transport::Sim && d.hook_load->unit_id && *d.hook_load->unit_id != d.unit_id) {
    out.push_back(issue(me + ".unit_id",
                        out_of_range_text(me + ".unit_id", *d.hook_load->unit_id, "",
                                          "the drive's own unit_id " + std::to_string(d.unit_id) +
                                              " for transport \"sim\"")));
  }
  return out;
}

// The swing sensor's two registers against the drive's own map on the same unit: an angle read
// from the position or status registers would be a plausible-looking wrong swing.
std::vector<ValidationIssue> sensor_problems(const DriveConfig& d, const std::string& p) {
  std::vector<ValidationIssue> out;
  if (!d.sensor || d.sensor_unit() != d.unit_id) return out;
  const RegisterField s = d.sensor_field();
  const unsigned s0 = s.address, s1 = s0 + s.registers();
  for (const auto& [name, f] : d.registers.fields()) {
    const unsigned a0 = f.address, a1 = a0 + f.registers();
    if (!(s0 < a1 && a0 < s1)) continue;
    out.push_back(issue(p + ".sensor.register",
                        p + ".sensor.register = " + std::to_string(s0) + " (registers " +
                            std::to_string(s0) + "-" + std::to_string(s1 - 1) + ") overlaps " + p +
                            ".registers." + name + " (register " + std::to_string(a0) +
                            ") on the same unit " + std::to_string(d.unit_id) +
                            ": a swing sensor needs registers of its own (or its own unit_id)"));
    break;
  }
  return out;
}

// Every unit id of a drive: its own, its sensor's, its hook load's.
void check_unit_ids(const DriveConfig& d, const std::string& p, std::vector<ValidationIssue>& out) {
  const auto check = [&](const std::string& field, int unit) {
    if (unit >= ranges::kMinUnitId && unit <= ranges::kMaxUnitId) return;
    out.push_back(
        issue(field, out_of_range_text(field, unit, "",
                                       "an integer " + std::to_string(ranges::kMinUnitId) + ".." +
                                           std::to_string(ranges::kMaxUnitId) +
                                           "; 0 is the Modbus broadcast, which no drive "
                                           "answers, and 248..255 are reserved")));
  };
  check(p + ".unit_id", d.unit_id);
  if (d.sensor && d.sensor->unit_id) check(p + ".sensor.unit_id", *d.sensor->unit_id);
  if (d.hook_load && d.hook_load->unit_id) check(p + ".hook_load.unit_id", *d.hook_load->unit_id);
}

// No comm_timeout register: nothing the controller writes stops the trolley when the controller
// or its link dies, so the drive must do so by itself, and either the controller reads back that
// it does (its fieldbus-loss parameters, checked at arm) or the file says that it does.
void check_watchdog(const DriveConfig& d, const std::string& p, std::vector<ValidationIssue>& out) {
  if (d.registers.comm_timeout || d.fieldbus_loss_stop_in_drive) return;
  if (d.registers.comm_loss_action && d.registers.comm_loss_time) return;
  out.push_back(
      issue(p + ".registers.comm_timeout",
            p +
                ".registers.comm_timeout is null: the controller cannot write this drive's "
                "communication-loss watchdog, so nothing would stop the trolley if this program or "
                "its link failed mid-move. Configure the drive's own fieldbus-loss function (its "
                "fault reaction to a Modbus timeout) and then set \"fieldbus_loss_stop_in_drive\": "
                "true in " +
                p + ", or map the watchdog register (comm_timeout)"));
}

}  // namespace

RegisterField DriveConfig::sensor_field() const {
  const SwingSensor s = sensor.value_or(SwingSensor{});
  return RegisterField{s.register_address, 32, true, registers.word_order(), s.scale};
}

void DriveConfig::use_profile(ProfileId id) {
  profile = id;
  registers = drive_profile().default_map();
  // A simulated drive whose watchdog is its own parameter comes commissioned: it trips after
  // comm_loss_timeout_ms, as the arm requires (ControllerCore::comm_loss_not_set).
  if (registers.comm_loss_time && sim.comm_loss_timeout_s <= 0)
    sim.comm_loss_timeout_s = comm_loss_timeout_ms * 1e-3;
  scale_speed_words();
}

void DriveConfig::scale_speed_words() {
  const double counts = drive_profile().full_scale_counts;
  if (counts <= 0) return;
  registers.target_velocity.scale = speed.reference_speed_m_s / counts;
  registers.actual_velocity.scale = speed.reference_speed_m_s / counts;
}

double SpeedDrive::ramp_acceleration() const {
  return ramp_time_s > 0 ? reference_speed_m_s / ramp_time_s
                         : std::numeric_limits<double>::infinity();
}

const char* to_string(Transport t) {
  switch (t) {
    case Transport::Tcp:
      return "tcp";
    case Transport::Rtu:
      return "rtu";
    case Transport::Sim:
      return "sim";
  }
  return "?";
}

double DrivesConfig::reply_timeout_s(int drive_index) const {
  const double ms = drive(drive_index).reply_timeout_ms;
  return (ms > 0 ? ms : 0.8 * cycle_period_ms) * 1e-3;
}

const DriveConfig& DrivesConfig::drive(int i) const {
  return is_hoist(i) ? hoists.value()[static_cast<std::size_t>(i - 2)].drive
                     : drives[static_cast<std::size_t>(i)];
}

DriveConfig& DrivesConfig::drive(int i) {
  return is_hoist(i) ? hoists.value()[static_cast<std::size_t>(i - 2)].drive
                     : drives[static_cast<std::size_t>(i)];
}

std::string DrivesConfig::path(int i) const {
  return "drives[" + std::to_string(file_index[static_cast<std::size_t>(i)]) + "]";
}

DrivesConfig parse_drives_config(const std::string& text, const std::string& source_name) {
  // The config's reader: the same byte checks, limits and messages, and a number beyond double
  // range named by its field (fuzz_drives_config found nlohmann's bare out_of_range.406
  // escaping; it then named only "drives").
  const json j =
      parse_json_document(text, source_name, {"drives", "a drives file", IndexStyle::Bracketed});
  DrivesConfig c;
  Obj top(j, "");
  top.string("comment", c.comment);
  top.numbers<DrivesConfig>(fields::kTop, c);
  top.integer("missed_reply_cycles", c.missed_reply_cycles, 1, 100);
  if (!top.has("drives")) throw InputError("drives", source_name + ": \"drives\" is required");
  const json& arr = top.raw("drives");
  if (!arr.is_array() || (arr.size() != 2 && arr.size() != 4)) {
    throw InputError("drives",
                     "drives must be an array of exactly 2 drives (trolley 1, trolley 2) or 4 "
                     "(and each crane's hoist, \"role\": \"hoist\")");
  }
  std::vector<int> trolleys, hoists;
  for (int i = 0; i < static_cast<int>(arr.size()); ++i)
    (drive_role(arr[static_cast<std::size_t>(i)], i) ? hoists : trolleys).push_back(i);
  const std::size_t hoists_allowed = arr.size() == 4 ? 2 : 0;
  if (hoists.size() != hoists_allowed) {
    const int odd = hoists.size() > hoists_allowed ? hoists[hoists_allowed] : trolleys[2];
    throw InputError("drives[" + std::to_string(odd) + "].role",
                     "drives must hold exactly 2 trolleys and, with 4 drives, exactly 2 hoists "
                     "(\"role\": \"hoist\"); this file has " +
                         std::to_string(trolleys.size()) + " trolley(s) and " +
                         std::to_string(hoists.size()) + " hoist(s)");
  }
  if (!hoists.empty()) c.hoists.emplace();
  for (int k = 0; k < 2; ++k) {
    const auto ks = static_cast<std::size_t>(k);
    c.file_index[ks] = trolleys[ks];
    c.drives[ks] =
        read_drive(arr[static_cast<std::size_t>(trolleys[ks])], trolleys[ks], false, k, nullptr);
    if (!c.hoists) continue;
    HoistDrive& h = (*c.hoists)[ks];
    c.file_index[ks + 2] = hoists[ks];
    h.drive = read_drive(arr[static_cast<std::size_t>(hoists[ks])], hoists[ks], true, k, &h.rope);
  }
  top.finish();
  require_valid(c);
  return c;
}

DrivesConfig load_drives_config(const std::string& path) {
  // Regular files of at most 4 MiB only: a FIFO must not block, /dev/zero must not eat memory.
  return parse_drives_config(read_regular_file(path, kMaxConfigBytes, "drives", "drives file"),
                             path);
}

std::string to_json_text(const DrivesConfig& c) {
  json top;
  if (!c.comment.empty()) top["comment"] = c.comment;
  write_numbers<DrivesConfig>(top, fields::kTop, c);
  top["missed_reply_cycles"] = c.missed_reply_cycles;
  std::vector<json> slots(static_cast<std::size_t>(c.drive_count()));
  for (int i = 0; i < c.drive_count(); ++i) {
    const DriveConfig& d = c.drive(i);
    json o;
    if (DrivesConfig::is_hoist(i)) o["role"] = "hoist";
    o["name"] = d.name;
    if (!d.comment.empty()) o["comment"] = d.comment;
    o["transport"] = to_string(d.transport);
    if (d.transport == Transport::Tcp) {
      o["host"] = d.tcp.host;
      o["port"] = d.tcp.port;
    } else if (d.transport == Transport::Rtu) {
      o["device"] = d.serial.device;
      o["baud"] = d.serial.format.baud;
      o["parity"] = std::string(1, d.serial.format.parity);
      o["data_bits"] = d.serial.format.data_bits;
      o["stop_bits"] = d.serial.format.stop_bits;
      o["turnaround_ms"] = d.serial.turnaround_ms;
    }
    o["unit_id"] = d.unit_id;
    write_numbers<DriveConfig>(o, fields::kDrive, d);
    if (d.fieldbus_loss_stop_in_drive) o["fieldbus_loss_stop_in_drive"] = true;
    write_numbers<DriveLimits>(o["limits"], fields::kLimits, d.limits);
    o["profile"] = d.drive_profile().key;
    if (d.speed_reference()) write_numbers<SpeedDrive>(o["speed"], fields::kSpeed, d.speed);
    json regs;
    for (const auto& [name, f] : d.registers.fields()) regs[name] = field_json(f);
    for (const auto& [key, member] : kOptionalRegisters)
      if (!regs.contains(key)) regs[key] = nullptr;
    regs["process_data"] = d.registers.process_data
                               ? json{{"address", d.registers.process_data->address},
                                      {"count", d.registers.process_data->count}}
                               : json(nullptr);
    o["registers"] = regs;
    for (const auto& [key, sensor] : {std::pair{"position_sensor", &d.position_sensor},
                                      std::pair{"rope_length_sensor", &d.rope_sensor}}) {
      if (!*sensor) continue;
      json pj = field_json((*sensor)->field);
      write_numbers<PositionSensor>(pj, fields::kPositionSensor, **sensor);
      pj["direction"] = (*sensor)->direction;
      if ((*sensor)->unit_id) pj["unit_id"] = *(*sensor)->unit_id;
      o[key] = pj;
    }
    if (d.sensor) {
      json sj = {{"register", d.sensor->register_address}, {"scale", d.sensor->scale}};
      if (d.sensor->unit_id) sj["unit_id"] = *d.sensor->unit_id;
      o["sensor"] = sj;
    }
    if (d.hook_load) {
      json hj = field_json(d.hook_load->field);
      if (d.hook_load->unit_id) hj["unit_id"] = *d.hook_load->unit_id;
      o["hook_load"] = hj;
    }
    if (d.transport == Transport::Sim) {
      json& sj = o["sim"];
      write_numbers<SimDriveParams>(sj, fields::kSim, d.sim);
      write_numbers<FaultInjection>(sj["faults"], fields::kFaults, d.sim.faults);
      sj["faults"]["fault_code"] = d.sim.faults.fault_code;
    }
    if (DrivesConfig::is_hoist(i)) {
      const RopeMapping& m = (*c.hoists)[static_cast<std::size_t>(i - 2)].rope;
      json& rj = o["rope_length"];
      write_numbers<RopeMapping>(rj, fields::kRopeMapping, m);
      rj["direction"] = m.direction;
    }
    // In the file's order (file_index), or in the drives' where that is not a permutation.
    const auto at = static_cast<std::size_t>(c.file_index[static_cast<std::size_t>(i)]);
    if (at < slots.size() && slots[at].is_null())
      slots[at] = std::move(o);
    else
      for (json& s : slots)
        if (s.is_null()) {
          s = std::move(o);
          break;
        }
  }
  json arr = json::array();
  for (json& o : slots) arr.push_back(std::move(o));
  top["drives"] = arr;
  return top.dump(2) + "\n";
}

DrivesConfig default_sim_config(double spacing_m) {
  DrivesConfig c;
  for (int i = 0; i < 2; ++i) {
    auto& d = c.drives[static_cast<std::size_t>(i)];
    d.name = "trolley" + std::to_string(i + 1);
    d.transport = Transport::Sim;
    d.unit_id = static_cast<std::uint8_t>(i + 1);
    d.limits.travel_min_m = -1.0 + (i == 0 ? 0.0 : spacing_m);
    d.limits.travel_max_m = 20.0 + (i == 0 ? 0.0 : spacing_m);
    // The paper's 10 m exponential move peaks at about 2.4 m/s and 1.6 m/s^2 unshaped.
    d.limits.max_speed_m_s = 3.0;
    d.limits.max_acceleration_m_s2 = 2.0;
    d.limits.tracking_error_limit_m = 0.05;
    d.sim.initial_position_m = i == 0 ? 0.0 : spacing_m;
    d.sim.max_speed_m_s = 4.0;
    d.sim.max_acceleration_m_s2 = 4.0;
    d.sim.quick_stop_deceleration_m_s2 = 3.0;
  }
  return c;
}

void add_sim_hoists(DrivesConfig& c, std::array<double, 2> ropes_m) {
  c.hoists.emplace();
  for (std::size_t k = 0; k < 2; ++k) {
    HoistDrive& h = (*c.hoists)[k];
    DriveConfig& d = h.drive;
    d.name = "hoist" + std::to_string(k + 1);
    d.transport = Transport::Sim;
    d.unit_id = static_cast<std::uint8_t>(k + 3);
    d.limits.travel_min_m = 1.0;
    d.limits.travel_max_m = 40.0;
    d.limits.max_speed_m_s = 0.5;
    d.limits.max_acceleration_m_s2 = 0.5;
    d.limits.tracking_error_limit_m = 0.05;
    d.sim.initial_position_m = h.rope.position(ropes_m[k]);
    d.sim.max_speed_m_s = 1.0;
    d.sim.max_acceleration_m_s2 = 1.0;
    d.sim.quick_stop_deceleration_m_s2 = 1.0;
    c.file_index[k + 2] = static_cast<int>(k + 2);
  }
  c.file_index[0] = 0;
  c.file_index[1] = 1;
}

double rtu_bus_time_per_cycle_ms(const DrivesConfig& c, int i) {
  const auto& me = c.drive(i);
  if (me.transport != Transport::Rtu) return 0;
  double total_ns = 0;
  for (int k = 0; k < c.drive_count(); ++k) {
    const DriveConfig& d = c.drive(k);
    if (d.transport != Transport::Rtu || d.serial.device != me.serial.device) continue;
    const auto use = bus_use(d);
    const auto turn =
        std::chrono::nanoseconds(static_cast<long long>(d.serial.turnaround_ms * 1e6));
    const auto& f = d.serial.format;
    total_ns += static_cast<double>(
        modbus::rtu_exchange_time(f, modbus::rtu_write_multiple_request_bytes(use.write_regs),
                                  modbus::rtu_write_multiple_response_bytes(), turn)
            .count());
    for (const auto& b : use.read_blocks) {
      total_ns += static_cast<double>(
          modbus::rtu_exchange_time(f, modbus::rtu_read_request_bytes(),
                                    modbus::rtu_read_response_bytes(b.count), turn)
              .count());
    }
  }
  return total_ns * 1e-6;
}

namespace {

void add_range(std::vector<ValidationIssue>& out, const std::string& field, double v,
               const std::string& unit, const std::string& allowed) {
  out.push_back({field, v, out_of_range_text(field, v, unit, allowed), unit, allowed});
}

// A heartbeat shorter than two cycles would stop a jog between two commands on time.
void check_jog_heartbeat(const DrivesConfig& c, std::vector<ValidationIssue>& out) {
  if (!(c.jog_heartbeat_ms >= std::max(10.0, 2 * c.cycle_period_ms) &&
        c.jog_heartbeat_ms <= 10000)) {
    add_range(out, "jog_heartbeat_ms", c.jog_heartbeat_ms, "ms",
              ">= max(10 ms, 2 x cycle_period_ms) = " +
                  number_text(std::max(10.0, 2 * c.cycle_period_ms), "ms") + " and <= 10000 ms");
  }
}

// Drive i's rules across its own fields and against the pair's timing.
// A speed drive's reference word must carry the fastest reference the controller may send: the
// speed limit plus the trim (a 16-bit ABB REF1 reaches 32767 / 20000 = 164 % of the reference
// speed); beyond it every setpoint of a fast move would be refused mid-run.
void check_reference_word(const DriveConfig& d, const std::string& p,
                          std::vector<ValidationIssue>& out) {
  if (!d.speed_reference()) return;
  const RegisterField& f = d.registers.target_velocity;
  const double top =
      (f.width == 32 ? 2147483647.0 : (f.is_signed ? 32767.0 : 65535.0)) * std::fabs(f.scale);
  const double needed = d.limits.max_speed_m_s + d.speed.trim_max_m_s;
  if (needed <= top) return;
  add_range(
      out, p + ".limits.max_speed_m_s", d.limits.max_speed_m_s, "m/s",
      "<= " + number_text(top - d.speed.trim_max_m_s, "m/s") + ": the reference word reaches " +
          number_text(top, "m/s") +
          " (speed.reference_speed_m_s = " + number_text(d.speed.reference_speed_m_s, "m/s") +
          "), less the trim's speed.trim_max_m_s = " + number_text(d.speed.trim_max_m_s, "m/s"));
}

void check_drive(const DrivesConfig& c, int i, std::vector<ValidationIssue>& out) {
  const auto range = [&](const std::string& field, double v, const std::string& unit,
                         const std::string& allowed) { add_range(out, field, v, unit, allowed); };
  const auto& d = c.drive(i);
  const std::string p = c.path(i);
  if (!(d.limits.travel_min_m < d.limits.travel_max_m)) {
    range(p + ".limits.travel_max_m", d.limits.travel_max_m, "m",
          "> travel_min_m = " + number_text(d.limits.travel_min_m, "m"));
  }
  if (!(d.limits.jog_speed() > 0 && d.limits.jog_speed() <= d.limits.max_speed_m_s)) {
    range(p + ".limits.jog_speed_m_s", d.limits.jog_speed(), "m/s",
          "> 0 and <= max_speed_m_s = " + number_text(d.limits.max_speed_m_s, "m/s"));
  }
  // The watchdog must outlast the missed-reply budget, or the drive would trip itself before
  // the controller had decided anything.
  const double min_watchdog = c.cycle_period_ms * (c.missed_reply_cycles + 1);
  if (d.comm_loss_timeout_ms < min_watchdog) {
    range(p + ".comm_loss_timeout_ms", d.comm_loss_timeout_ms, "ms",
          ">= cycle_period_ms x (missed_reply_cycles + 1) = " + number_text(min_watchdog, "ms"));
  }
  if (d.reply_timeout_ms > c.cycle_period_ms) {
    range(p + ".reply_timeout_ms", d.reply_timeout_ms, "ms",
          "0 (auto) or <= cycle_period_ms = " + number_text(c.cycle_period_ms, "ms"));
  }
  for (auto& problem : d.registers.problems(p + ".registers")) out.push_back(std::move(problem));
  check_reference_word(d, p, out);
  check_unit_ids(d, p, out);
  check_watchdog(d, p, out);
  for (auto& issue : sensor_problems(d, p)) out.push_back(std::move(issue));
  // A simulated drive serves only its own crane's angle: another unit is nowhere to be read.
  if (d.sensor && d.transport == Transport::Sim && d.sensor->unit_id &&
      *d.sensor->unit_id != d.unit_id) {
    out.push_back(issue(p + ".sensor.unit_id",
                        out_of_range_text(p + ".sensor.unit_id", *d.sensor->unit_id, "",
                                          "the drive's own unit_id " + std::to_string(d.unit_id) +
                                              " for transport \"sim\"")));
  }
  if (d.hook_load) {
    for (auto& issue : hook_load_problems(d, p)) out.push_back(std::move(issue));
  }
  if (d.transport == Transport::Rtu) {
    const double need = rtu_bus_time_per_cycle_ms(c, i);
    if (need > c.cycle_period_ms) {
      range("cycle_period_ms", c.cycle_period_ms, "ms",
            ">= " + number_text(std::ceil(need * 10) / 10, "ms") + ": the RTU bus " +
                d.serial.device + " at " + std::to_string(d.serial.format.baud) +
                " baud needs that long for one setpoint write, one feedback read and (where "
                "configured) one swing sensor and one hook load read per drive");
    }
  }
}

// Two drives against each other (every pair of the two or four): names, one drive commanded
// twice, a shared RTU line. `b` is the later one, which the issue names.
void check_pair(const DrivesConfig& c, int ia, int ib, std::vector<ValidationIssue>& out) {
  const auto& a = c.drive(ia);
  const auto& b = c.drive(ib);
  const std::string pa = c.path(ia), pb = c.path(ib);
  if (a.name == b.name) {
    out.push_back(issue(pb + ".name", not_allowed_text(pb + ".name", b.name, "is not allowed",
                                                       "a name different from " + pa)));
  }
  if (a.transport == b.transport && a.unit_id == b.unit_id &&
      ((a.transport == Transport::Tcp && a.tcp.host == b.tcp.host && a.tcp.port == b.tcp.port) ||
       (a.transport == Transport::Rtu && a.serial.device == b.serial.device))) {
    // Both would command one drive.
    out.push_back(issue(pb + ".unit_id",
                        out_of_range_text(pb + ".unit_id", b.unit_id, "",
                                          "a unit id other than " + pa + "'s " +
                                              std::to_string(a.unit_id) + " on the same link")));
  }
  if (a.transport == Transport::Rtu && b.transport == Transport::Rtu &&
      a.serial.device == b.serial.device &&
      (a.serial.format.baud != b.serial.format.baud ||
       a.serial.format.parity != b.serial.format.parity ||
       a.serial.format.data_bits != b.serial.format.data_bits ||
       a.serial.format.stop_bits != b.serial.format.stop_bits)) {
    out.push_back(issue(
        pb + ".baud", out_of_range_text(pb + ".baud", b.serial.format.baud, "",
                                        "the serial format of " + pa + " (" +
                                            std::to_string(a.serial.format.baud) +
                                            " baud, same parity, data and stop bits), which shares "
                                            "the RTU device " +
                                            clipped(b.serial.device))));
  }
}

// A hoist drive is its crane's rope length: a rope length sensor on that crane's trolley would
// be a second one (which of them would the controller believe?), and the trolley's sensors
// (swing, hook load) belong to the trolley's entry.
void check_hoists(const DrivesConfig& c, std::vector<ValidationIssue>& out) {
  if (!c.hoists) return;
  for (int k = 0; k < 2; ++k) {
    const DriveConfig& t = c.drive(k);
    const DriveConfig& h = c.drive(k + 2);
    const std::string pt = c.path(k), ph = c.path(k + 2);
    if (t.rope_sensor) {
      out.push_back(issue(pt + ".rope_length_sensor",
                          pt +
                              ".rope_length_sensor is not allowed with a hoist drive for the "
                              "same crane (" +
                              ph + ", \"" + h.name +
                              "\"): its rope length is the hoist's position (" + ph +
                              ".rope_length); remove one of them"));
    }
    for (const auto& [key, given] : {std::pair{"rope_length_sensor", h.rope_sensor.has_value()},
                                     std::pair{"sensor", h.sensor.has_value()},
                                     std::pair{"hook_load", h.hook_load.has_value()}}) {
      if (!given) continue;
      out.push_back(issue(ph + "." + key, ph + "." + key +
                                              " is not allowed on a hoist drive: give it on its "
                                              "crane's trolley, " +
                                              pt));
    }
  }
}

}  // namespace

std::vector<ValidationIssue> cross_check(const DrivesConfig& c) {
  std::vector<ValidationIssue> out;
  check_jog_heartbeat(c, out);
  for (int i = 0; i < c.drive_count(); ++i) check_drive(c, i, out);
  for (int b = 1; b < c.drive_count(); ++b)
    for (int a = 0; a < b; ++a) check_pair(c, a, b, out);
  check_hoists(c, out);
  return out;
}

bool NumberRange::contains(double v) const {
  return std::isfinite(v) && (lo_inclusive ? v >= lo : v > lo) && (hi_inclusive ? v <= hi : v < hi);
}

std::string NumberRange::text() const {
  return bounds_text(lo, lo_inclusive, hi, hi_inclusive, unit);
}

namespace {
// A table's numbers against their ranges, each named by its JSON path (`prefix` + key); an
// optional one only when set.
template <class Owner>
void check_numbers(std::vector<ValidationIssue>& out, const std::string& prefix,
                   std::span<const NumberField<Owner>> table, const Owner& owner) {
  for (const NumberField<Owner>& f : table) {
    const auto v = f.get(owner);
    if (!v || f.range->contains(*v)) continue;
    const NumberRange& r = *f.range;
    const std::string field = prefix + f.key;
    out.push_back({field, *v, out_of_range_text(field, *v, r.unit, r.text()), r.unit, r.text()});
  }
}
// A trolley's position must come from somewhere: the map's actual_position or a position sensor.
void check_position_source(const DriveConfig& d, const std::string& p,
                           std::vector<ValidationIssue>& out) {
  if (d.position_sensor) {
    const double scale = std::fabs(d.position_sensor->field.scale);
    if (!ranges::kPositionScaleM.contains(scale)) {
      const std::string f = p + "position_sensor.scale";
      out.push_back({f, scale,
                     out_of_range_text(f, scale, "m per count", ranges::kPositionScaleM.text()),
                     "m per count", ranges::kPositionScaleM.text()});
    }
    return;
  }
  if (d.registers.actual_position) return;
  out.push_back(issue(p + "position_sensor",
                      p + "position_sensor is required: profile \"" + d.drive_profile().key +
                          "\" with this register map reads no trolley position, so tracking, "
                          "spacing and the plan's start would be blind (give an external encoder "
                          "or the motor encoder's register, or map registers.actual_position)"));
}

// The rope length sensor: its numbers, and for a simulated drive its own unit (the simulator
// serves only its own crane's rope).
void check_rope_sensor(const DriveConfig& d, const std::string& p,
                       std::vector<ValidationIssue>& out) {
  if (!d.rope_sensor) return;
  const std::string me = p + "rope_length_sensor.";
  check_numbers<PositionSensor>(out, me, fields::kPositionSensor, *d.rope_sensor);
  const double scale = std::fabs(d.rope_sensor->field.scale);
  if (!ranges::kPositionScaleM.contains(scale)) {
    out.push_back(
        {me + "scale", scale,
         out_of_range_text(me + "scale", scale, "m per count", ranges::kPositionScaleM.text()),
         "m per count", ranges::kPositionScaleM.text()});
  }
  if (d.transport == Transport::Sim && d.rope_sensor_unit() != d.unit_id) {
    out.push_back(issue(me + "unit_id",
                        out_of_range_text(me + "unit_id", d.rope_sensor_unit(), "",
                                          "the drive's own unit_id " + std::to_string(d.unit_id) +
                                              " for transport \"sim\"")));
  }
}

// The tilt is computed from both ropes: without a sensor on each it would never be supervised.
void check_tilt_source(const DrivesConfig& c, std::vector<ValidationIssue>& out) {
  if (!c.tilt_limit_deg || c.hoists || (c.drives[0].rope_sensor && c.drives[1].rope_sensor)) return;
  out.push_back(issue("tilt_limit_deg",
                      "tilt_limit_deg needs a rope_length_sensor on both drives (or hoist "
                      "drives): the tilt is computed from the two measured rope lengths"));
}

}  // namespace

std::vector<ValidationIssue> validate(const DrivesConfig& c) {
  std::vector<ValidationIssue> out;
  const auto check = [&](const std::string& field, double v, const NumberRange& r) {
    if (r.contains(v)) return;
    out.push_back({field, v, out_of_range_text(field, v, r.unit, r.text()), r.unit, r.text()});
  };
  namespace rg = ranges;
  check_numbers<DrivesConfig>(out, "", fields::kTop, c);
  for (int i = 0; i < c.drive_count(); ++i) {
    const DriveConfig& d = c.drive(i);
    const std::string p = c.path(i) + ".";
    if (DrivesConfig::is_hoist(i)) {
      const RopeMapping& m = (*c.hoists)[static_cast<std::size_t>(i - 2)].rope;
      check_numbers<RopeMapping>(out, p + "rope_length.", fields::kRopeMapping, m);
      if (m.direction != 1 && m.direction != -1)
        out.push_back({p + "rope_length.direction", static_cast<double>(m.direction),
                       out_of_range_text(p + "rope_length.direction", m.direction, "", "1 or -1"),
                       "", "1 or -1"});
    }
    check_numbers<DriveConfig>(out, p, fields::kDrive, d);
    if (d.transport == Transport::Rtu)
      check(p + "turnaround_ms", d.serial.turnaround_ms, rg::kTurnaroundMs);
    check_numbers<DriveLimits>(out, p + "limits.", fields::kLimits, d.limits);
    if (d.hook_load) check(p + "hook_load.scale", d.hook_load->field.scale, rg::kHookLoadScaleN);
    // Either sign (a sensor mounted the other way round); the magnitude must be plausible.
    if (d.sensor && !rg::kSensorScaleRad.contains(std::fabs(d.sensor->scale))) {
      const std::string f = p + "sensor.scale";
      const std::string allowed = "|scale| " + rg::kSensorScaleRad.text() +
                                  ": the int32 register's full range must cover ±90 deg and "
                                  "resolve 0.57 deg or better (1e-06 = urad per count)";
      out.push_back({f, d.sensor->scale,
                     out_of_range_text(f, d.sensor->scale, "rad per count", allowed),
                     "rad per count", allowed});
    }
    if (d.speed_reference()) check_numbers<SpeedDrive>(out, p + "speed.", fields::kSpeed, d.speed);
    check_position_source(d, p, out);
    check_rope_sensor(d, p, out);
    if (d.transport == Transport::Sim) {
      check_numbers<SimDriveParams>(out, p + "sim.", fields::kSim, d.sim);
      check_numbers<FaultInjection>(out, p + "sim.faults.", fields::kFaults, d.sim.faults);
    }
  }
  // The rules across fields need their numbers in range first (a NaN cycle would make every
  // one of them fire).
  if (!out.empty()) return out;
  check_tilt_source(c, out);
  for (ValidationIssue& i : cross_check(c)) out.push_back(std::move(i));
  return out;
}

void require_valid(const DrivesConfig& c) {
  const auto issues = validate(c);
  if (issues.empty()) return;
  const ValidationIssue& i = issues.front();
  throw InputError(i.field, i.message, i.value, i.unit, i.allowed);
}

}  // namespace dualcrane::drivers
