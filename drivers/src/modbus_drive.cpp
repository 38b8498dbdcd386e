// SPDX-License-Identifier: GPL-3.0-or-later
#include <algorithm>
#include <array>
#include <boost/asio/post.hpp>
#include <map>

#include "dualcrane/drivers/modbus_client.hpp"
#include "dualcrane/drivers/simulated_crane.hpp"
#include "dualcrane/drivers/simulated_drive.hpp"

namespace dualcrane::drivers {
namespace {

namespace asio = boost::asio;
using modbus::Function;

// Completes `done` once, after `n` parts, with the first failure if any part failed.
struct Join {
  int remaining;
  DriveResult first;
  DoneHandler done;
  void part(const DriveResult& r) {
    if (!r.ok() && first.ok()) first = r;
    if (--remaining == 0 && done) done(first);
  }
};

class ModbusDrive final : public TrolleyDrive {
 public:
  ModbusDrive(asio::any_io_executor ex, DriveConfig cfg, ModbusLinkPtr link)
      : TrolleyDrive(std::move(ex)), cfg_(std::move(cfg)), link_(std::move(link)) {
    read_blocks_ = cfg_.registers.feedback_blocks();
    if (cfg_.sensor) {
      sensor_ = cfg_.sensor_field();
      sensor_in_block_ = join_sensor_to_feedback();
    }
    if (cfg_.hook_load) hook_ = cfg_.hook_load->field;
    if (cfg_.position_sensor) position_ = cfg_.position_sensor->field;
    if (cfg_.rope_sensor) rope_ = cfg_.rope_sensor->field;
    const double ms = cfg_.reply_timeout_ms > 0 ? cfg_.reply_timeout_ms : 16.0;
    timeout_ = std::chrono::milliseconds(static_cast<long long>(std::max(1.0, ms)));
  }

  const DriveConfig& config() const override { return cfg_; }

  void async_connect(DoneHandler h) override {
    link_->async_open(std::chrono::milliseconds(static_cast<long long>(cfg_.connect_timeout_ms)),
                      [this, h = std::move(h)](const DriveResult& r) mutable {
                        if (!r.ok()) return h(DriveResult{r.code, name() + ": " + r.message});
                        read_parameters(std::move(h));
                      });
  }
  void close() override { link_->close(); }
  bool is_connected() const override { return link_->is_open(); }

  void async_write_control(std::uint16_t cw, DoneHandler h, Priority p) override {
    // The word is the profile's already (ControllerCore encodes each DriveCommand).
    write_field(cfg_.registers.control_word, static_cast<double>(cw), std::move(h), p,
                "control word");
  }

  void async_write_setpoint(double position_m, double velocity_m_s, DoneHandler h) override {
    const auto& m = cfg_.registers;
    std::map<unsigned, std::uint16_t> regs;
    try {
      // A speed drive ignores a target position; where its map still has one (CiA 402 pv) it is
      // written anyway, so that the read-back catches another master as on a position drive.
      if (m.target_position) put(regs, *m.target_position, position_m, "target position");
      put(regs, m.target_velocity, velocity_m_s,
          cfg_.speed_reference() ? "speed reference" : "target velocity");
    } catch (const std::out_of_range& e) {
      return fail(std::move(h), {DriveErrc::Refused, name() + ": " + e.what()});
    }
    write_regs(regs, std::move(h), Priority::Normal);
  }

  void async_write_comm_timeout(double timeout_s, DoneHandler h) override {
    if (!cfg_.registers.comm_timeout) return fail(std::move(h), {});
    write_field(*cfg_.registers.comm_timeout, timeout_s, std::move(h), Priority::Normal,
                "communication-loss timeout");
  }

  void async_read_feedback(FeedbackHandler h) override {
    auto reads = std::make_shared<FeedbackReads>();
    auto join = std::make_shared<Join>();
    const bool sensor_request = sensor_ && !sensor_in_block_;
    join->remaining = static_cast<int>(read_blocks_.size()) + (sensor_request ? 1 : 0) +
                      (hook_ ? 1 : 0) + (position_ ? 1 : 0) + (rope_ ? 1 : 0);
    join->done = [this, reads, h = std::move(h)](const DriveResult& r) {
      if (!r.ok()) return h({r.code, name() + ": " + r.message, r.exception_code}, {});
      DriveFeedback fb;
      const DriveResult decoded = decode_feedback(*reads, fb);
      if (!decoded.ok()) return h(decoded, {});
      h({}, fb);
    };
    for (const auto& b : read_blocks_) {
      modbus::Request req{Function::ReadHoldingRegisters, b.address, b.count, {}};
      link_->async_request(cfg_.unit_id, req, timeout_,
                           [reads, join, b](const DriveResult& r, const modbus::Response& resp) {
                             if (r.ok()) {
                               for (std::size_t i = 0; i < resp.registers.size(); ++i) {
                                 reads->regs[b.address + static_cast<unsigned>(i)] =
                                     resp.registers[i];
                               }
                             }
                             join->part(r);
                           });
    }
    // Queued behind the feedback blocks, so it goes out in the same cycle; a sensor on a unit
    // of its own (a separate inclinometer) is addressed there.
    if (sensor_request)
      request_into(cfg_.sensor_unit(), *sensor_, reads, &FeedbackReads::sensor, join);
    // Likewise the hook load, on its own request: a load cell is often a unit of its own.
    if (hook_) request_into(cfg_.hook_load_unit(), *hook_, reads, &FeedbackReads::hook, join);
    // And the trolley's position, where an encoder of its own gives it.
    if (position_)
      request_into(cfg_.position_unit(), *position_, reads, &FeedbackReads::position, join);
    // And the crane's rope length, from its hoist's encoder.
    if (rope_) request_into(cfg_.rope_sensor_unit(), *rope_, reads, &FeedbackReads::rope, join);
  }

 private:
  // The converter's parameters (its ramp, its fieldbus-loss function), once per connection:
  // they change only when someone edits the drive, and a read every cycle would cost a serial
  // bus a request each time. One after the other; the first that fails fails the connect.
  struct Parameter {
    std::optional<RegisterField> RegisterMap::*field;
    const char* what;
    void (*put)(DriveFeedback&, double);
  };
  static constexpr Parameter kParameters[] = {
      {&RegisterMap::ramp_time, "its ramp time",
       [](DriveFeedback& fb, double v) { fb.ramp_time_s = v; }},
      {&RegisterMap::comm_loss_action, "its fieldbus-loss action",
       [](DriveFeedback& fb, double v) { fb.comm_loss_action = static_cast<std::uint16_t>(v); }},
      {&RegisterMap::comm_loss_time, "its fieldbus-loss time",
       [](DriveFeedback& fb, double v) { fb.comm_loss_time_s = v; }},
  };
  void read_parameters(DoneHandler h, std::size_t k = 0) {
    if (k == 0) params_ = {};
    while (k < std::size(kParameters) && !(cfg_.registers.*kParameters[k].field)) ++k;
    if (k == std::size(kParameters)) return h({});
    const RegisterField f = *(cfg_.registers.*kParameters[k].field);
    modbus::Request req{Function::ReadHoldingRegisters, f.address, f.registers(), {}};
    link_->async_request(
        cfg_.unit_id, req, timeout_,
        [this, f, k, h = std::move(h)](const DriveResult& r, const modbus::Response& resp) mutable {
          if (!r.ok()) {
            return h({r.code,
                      name() + ": " + kParameters[k].what + " (register " +
                          std::to_string(f.address) + "): " + r.message,
                      r.exception_code});
          }
          if (resp.registers.size() == f.registers()) params_[k] = f.decode(resp.registers.data());
          read_parameters(std::move(h), k + 1);
        });
  }
  void put_parameters(DriveFeedback& fb) const {
    for (std::size_t k = 0; k < std::size(kParameters); ++k)
      if (params_[k]) kParameters[k].put(fb, *params_[k]);
  }

  // What one feedback read collects: the feedback blocks' registers by address, and the
  // replies of the sensor and the hook load where they are requests of their own.
  struct FeedbackReads {
    std::map<unsigned, std::uint16_t> regs;
    std::vector<std::uint16_t> sensor, hook, position, rope;
  };

  // One request for field `f`'s registers at `unit`, its reply into `reads->*into`.
  void request_into(std::uint8_t unit, const RegisterField& f, std::shared_ptr<FeedbackReads> reads,
                    std::vector<std::uint16_t> FeedbackReads::*into, std::shared_ptr<Join> join) {
    modbus::Request req{Function::ReadHoldingRegisters, f.address, f.registers(), {}};
    link_->async_request(unit, req, timeout_,
                         [reads, into, join](const DriveResult& r, const modbus::Response& resp) {
                           if (r.ok()) (*reads).*into = resp.registers;
                           join->part(r);
                         });
  }

  // The feedback from what was read; a sensor or hook load reply of the wrong size is a
  // protocol error. (Registers a reply left out read as 0.)
  DriveResult decode_feedback(FeedbackReads& in, DriveFeedback& fb) const {
    const auto& m = cfg_.registers;
    const auto value = [&](const RegisterField& f) {
      std::uint16_t v[2] = {in.regs[f.address],
                            f.width == 32 ? in.regs[f.address + 1u] : std::uint16_t{0}};
      return f.decode(v);
    };
    const auto raw = [&](const RegisterField& f) {
      std::uint16_t v[2] = {in.regs[f.address], std::uint16_t{0}};
      return static_cast<std::uint16_t>(f.decode_raw(v) & 0xFFFF);
    };
    fb.status_word = raw(m.status_word);
    fb.state = cfg_.drive_profile().state(fb.status_word);
    if (m.fault_code) fb.fault_code = raw(*m.fault_code);
    if (m.actual_position) fb.position_m = value(*m.actual_position);
    fb.velocity_m_s = value(m.actual_velocity);
    put_parameters(fb);
    // Setpoints read back where the feedback blocks took in all of the field's registers.
    const auto read = [&](const RegisterField& f) {
      return in.regs.count(f.address) && (f.width != 32 || in.regs.count(f.address + 1u));
    };
    if (m.target_position && read(*m.target_position))
      fb.target_position_m = value(*m.target_position);
    if (read(m.target_velocity)) fb.reference_m_s = value(m.target_velocity);
    if (in.regs.count(m.control_word.address)) fb.control_word = raw(m.control_word);
    if (m.comm_timeout && in.regs.count(m.comm_timeout->address)) {
      fb.comm_timeout_s = value(*m.comm_timeout);
    }
    if (sensor_ && sensor_in_block_) {
      fb.swing_rad = value(*sensor_);
    } else if (sensor_) {
      if (auto r = sized(in.sensor, *sensor_, "swing sensor"); !r.ok()) return r;
      fb.swing_rad = sensor_->decode(in.sensor.data());
    }
    if (hook_) {
      if (auto r = sized(in.hook, *hook_, "hook load"); !r.ok()) return r;
      fb.hook_load_n = hook_->decode(in.hook.data());
    }
    if (position_) {
      if (auto r = sized(in.position, *position_, "position sensor"); !r.ok()) return r;
      fb.position_m = cfg_.position_sensor->position(in.position.data());
    }
    if (rope_) {
      if (auto r = sized(in.rope, *rope_, "rope length sensor"); !r.ok()) return r;
      fb.rope_length_m = cfg_.rope_sensor->position(in.rope.data());
    }
    return {};
  }

  // A reply of a request of its own (swing sensor, hook load, position sensor) must carry its
  // field's registers, no fewer and no more: otherwise a protocol error.
  DriveResult sized(const std::vector<std::uint16_t>& reply, const RegisterField& f,
                    const char* what) const {
    if (reply.size() == f.registers()) return {};
    return {DriveErrc::Protocol, name() + ": " + what + " reply has " +
                                     std::to_string(reply.size()) + " registers, expected " +
                                     std::to_string(f.registers())};
  }

  // A sensor on the drive's own unit just past a feedback block (only mapped registers in
  // between) is read in that block: one request, so the angle and the trolley position are
  // sampled at the same instant (the model replays a run from them), and one reply less per
  // cycle on the bus.
  bool join_sensor_to_feedback() {
    if (cfg_.sensor_unit() != cfg_.unit_id) return false;
    const unsigned s_from = sensor_->address, s_end = s_from + sensor_->registers();
    for (auto& b : read_blocks_) {
      const unsigned b_end = unsigned{b.address} + b.count;
      if (s_from < b.address || s_end - b.address > 125) continue;
      if (!cfg_.registers.maps_all(b_end, s_from)) continue;
      b.count = static_cast<std::uint16_t>(std::max(b_end, s_end) - b.address);
      return true;
    }
    return false;
  }

  void fail(DoneHandler h, DriveResult r) {
    asio::post(executor(), [h = std::move(h), r] { h(r); });
  }

  static void put(std::map<unsigned, std::uint16_t>& regs, const RegisterField& f, double v,
                  const std::string& what) {
    const auto words = f.encode(v, what);
    for (std::size_t i = 0; i < words.size(); ++i)
      regs[f.address + static_cast<unsigned>(i)] = words[i];
  }

  void write_field(const RegisterField& f, double v, DoneHandler h, Priority p,
                   const std::string& what) {
    std::map<unsigned, std::uint16_t> regs;
    try {
      put(regs, f, v, what);
    } catch (const std::out_of_range& e) {
      return fail(std::move(h), {DriveErrc::Refused, name() + ": " + e.what()});
    }
    write_regs(regs, std::move(h), p);
  }

  // One FC06 for a lone register, one FC16 per contiguous run otherwise, so the default map's
  // position + velocity setpoint goes out as a single request.
  void write_regs(const std::map<unsigned, std::uint16_t>& regs, DoneHandler h, Priority p) {
    std::vector<std::pair<unsigned, std::vector<std::uint16_t>>> runs;
    for (const auto& [a, v] : regs) {
      if (!runs.empty() && runs.back().first + runs.back().second.size() == a &&
          runs.back().second.size() < modbus::kMaxWriteRegisters) {
        runs.back().second.push_back(v);
      } else {
        runs.push_back({a, {v}});
      }
    }
    auto join = std::make_shared<Join>();
    join->remaining = static_cast<int>(runs.size());
    join->done = [this, h = std::move(h)](const DriveResult& r) {
      h(r.ok() ? r : DriveResult{r.code, name() + ": " + r.message, r.exception_code});
    };
    for (auto& [a, vals] : runs) {
      modbus::Request req;
      req.address = static_cast<std::uint16_t>(a);
      req.count = static_cast<std::uint16_t>(vals.size());
      req.function =
          vals.size() == 1 ? Function::WriteSingleRegister : Function::WriteMultipleRegisters;
      req.values = vals;
      link_->async_request(
          cfg_.unit_id, req, timeout_,
          [join](const DriveResult& r, const modbus::Response&) { join->part(r); }, p);
    }
  }

  DriveConfig cfg_;
  ModbusLinkPtr link_;
  std::vector<RegisterBlock> read_blocks_;
  std::optional<RegisterField> sensor_;
  bool sensor_in_block_ = false;  // read with the feedback (join_sensor_to_feedback)
  std::optional<RegisterField> hook_;
  std::optional<RegisterField> position_;
  std::optional<RegisterField> rope_;
  std::array<std::optional<double>, std::size(kParameters)> params_;  // read_parameters
  std::chrono::milliseconds timeout_{16};
};

}  // namespace

TrolleyDrivePtr make_modbus_drive(asio::any_io_executor ex, DriveConfig cfg, ModbusLinkPtr link) {
  return std::make_shared<ModbusDrive>(std::move(ex), std::move(cfg), std::move(link));
}

TrolleyDrivePtr DriveFactory::make(const DriveConfig& cfg, int index) {
  switch (cfg.transport) {
    case Transport::Sim: {
      auto model = std::make_shared<DriveModel>(cfg.sim, cfg.registers, cfg.profile);
      if (index >= 0 && index < (hoist_ropes_ ? 4 : 2)) {
        // Both trolleys of this controller hang one payload: once the second is made (and,
        // with hoist drives, both hoists), one crane goes behind them.
        sim_models_[static_cast<std::size_t>(index)] = model;
        const SimPlant plant = sim_plant_.value_or(SimPlant{});
        if (!hoist_ropes_ && sim_models_[0] && sim_models_[1]) {
          SimulatedCrane::bind(plant, sim_models_[0], sim_models_[1]);
        } else if (hoist_ropes_ && sim_models_[0] && sim_models_[1] && sim_models_[2] &&
                   sim_models_[3]) {
          SimulatedCrane::bind(plant, sim_models_[0], sim_models_[1],
                               {{sim_models_[2], sim_models_[3]}, *hoist_ropes_});
        }
      }
      return std::make_shared<SimulatedDrive>(ex_, cfg, model);
    }
    case Transport::Tcp:
      return make_modbus_drive(ex_, cfg, make_tcp_link(ex_, cfg.tcp));
    case Transport::Rtu: {
      // Both drives on one RS-485 line must share the port, or their frames would collide.
      for (auto& [dev, link] : rtu_links_) {
        if (dev == cfg.serial.device) return make_modbus_drive(ex_, cfg, link);
      }
      auto link = make_rtu_link(ex_, cfg.serial);
      rtu_links_.emplace_back(cfg.serial.device, link);
      return make_modbus_drive(ex_, cfg, link);
    }
  }
  return nullptr;
}

}  // namespace dualcrane::drivers
