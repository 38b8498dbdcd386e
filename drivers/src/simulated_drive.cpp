// SPDX-License-Identifier: GPL-3.0-or-later
#include "dualcrane/drivers/simulated_drive.hpp"

#include <algorithm>
#include <boost/asio/post.hpp>
#include <boost/asio/steady_timer.hpp>
#include <functional>
#include <vector>

#include "link_queue.hpp"

namespace dualcrane::drivers {
namespace {

using Clock = std::chrono::steady_clock;

std::chrono::nanoseconds to_ns(double s) {
  return std::chrono::nanoseconds(static_cast<long long>(s * 1e9));
}

}  // namespace

DriveFeedback model_feedback(DriveModel& m, double now) {
  const auto s = m.status(now);
  DriveFeedback fb;
  fb.status_word = s.status_word;
  fb.state = s.state;
  fb.fault_code = s.fault_code;
  fb.position_m = s.position_m;
  fb.velocity_m_s = s.velocity_m_s;
  // What a Modbus master's feedback read takes in (RegisterMap::feedback_blocks), no more.
  const auto& blocks = m.feedback_blocks();
  const auto read = [&](const RegisterField& f) {
    return std::any_of(blocks.begin(), blocks.end(), [&](const RegisterBlock& b) {
      return f.address >= b.address && f.address + f.registers() <= b.address + b.count;
    });
  };
  if (m.map().target_position && read(*m.map().target_position))
    fb.target_position_m = s.target_position_m;
  if (read(m.map().target_velocity)) fb.reference_m_s = s.target_velocity_m_s;
  fb.comm_timeout_s = s.comm_timeout_s;
  if (read(m.map().control_word)) fb.control_word = s.control_word;
  if (m.map().ramp_time) fb.ramp_time_s = m.params().ramp_time_s;
  if (m.map().comm_loss_action) fb.comm_loss_action = m.params().comm_loss_action;
  if (m.map().comm_loss_time) fb.comm_loss_time_s = s.comm_timeout_s;
  return fb;
}

double sim_clock_now() {
  // A process-wide origin keeps the doubles small, so microseconds are not lost to rounding.
  static const Clock::time_point origin = Clock::now();
  return std::chrono::duration<double>(Clock::now() - origin).count();
}

SimulatedDrive::SimulatedDrive(boost::asio::any_io_executor ex, DriveConfig cfg,
                               std::shared_ptr<DriveModel> model)
    : TrolleyDrive(std::move(ex)), cfg_(std::move(cfg)), model_(std::move(model)) {
  if (!model_) model_ = std::make_shared<DriveModel>(cfg_.sim, cfg_.registers, cfg_.profile);
}

void SimulatedDrive::async_connect(DoneHandler h) {
  connected_ = true;
  ++generation_;
  boost::asio::post(executor(), [h = std::move(h)] { h({}); });
}

void SimulatedDrive::close() {
  connected_ = false;
  ++generation_;
}

// Runs `apply` (the drive acting on the request) unless the link is down, then delivers
// `complete` after the injected reply delay, or a timeout when that delay exceeds the deadline.
template <class F>
void SimulatedDrive::reply(F&& work) {
  const double now = sim_clock_now();
  const double timeout_s = (cfg_.reply_timeout_ms > 0 ? cfg_.reply_timeout_ms : 16.0) * 1e-3;
  const auto gen = generation_;
  auto self = shared_from_this();
  const bool dropped = model_->link_dropped(now);
  // work(true) applies the request and returns the completion; work(false) the timeout.
  auto completion = work(!dropped);
  const double delay = dropped ? timeout_s : model_->reply_delay_s(now);
  const bool late = dropped || delay >= timeout_s;
  auto finish = [self, gen, late, completion = std::move(completion)]() mutable {
    if (gen != self->generation_) {
      return completion(DriveResult{DriveErrc::Cancelled, "closed"});
    }
    if (late) {
      return completion(DriveResult{DriveErrc::Timeout, self->name() + ": no reply in time"});
    }
    completion(DriveResult{});
  };
  if (!late && delay <= 0) {
    boost::asio::post(executor(), std::move(finish));
    return;
  }
  auto timer = std::make_shared<boost::asio::steady_timer>(executor());
  timer->expires_after(to_ns(std::min(delay, timeout_s)));
  timer->async_wait(
      [timer, finish = std::move(finish)](const boost::system::error_code&) mutable { finish(); });
}

void SimulatedDrive::async_write_control(std::uint16_t control_word, DoneHandler h, Priority) {
  if (!connected_) {
    return boost::asio::post(executor(), [h = std::move(h)] {
      h({DriveErrc::NotConnected, "not connected"});
    });
  }
  auto m = model_;
  reply([m, control_word, h = std::move(h)](bool apply) mutable {
    if (apply) m->write_control(sim_clock_now(), control_word);
    return [h = std::move(h)](const DriveResult& r) { h(r); };
  });
}

void SimulatedDrive::async_write_setpoint(double position_m, double velocity_m_s, DoneHandler h) {
  if (!connected_) {
    return boost::asio::post(executor(), [h = std::move(h)] {
      h({DriveErrc::NotConnected, "not connected"});
    });
  }
  auto m = model_;
  reply([m, position_m, velocity_m_s, h = std::move(h)](bool apply) mutable {
    if (apply) m->write_setpoint(sim_clock_now(), position_m, velocity_m_s);
    return [h = std::move(h)](const DriveResult& r) { h(r); };
  });
}

void SimulatedDrive::async_write_comm_timeout(double timeout_s, DoneHandler h) {
  if (!connected_) {
    return boost::asio::post(executor(), [h = std::move(h)] {
      h({DriveErrc::NotConnected, "not connected"});
    });
  }
  auto m = model_;
  reply([m, timeout_s, h = std::move(h)](bool apply) mutable {
    if (apply) m->write_comm_timeout(sim_clock_now(), timeout_s);
    return [h = std::move(h)](const DriveResult& r) { h(r); };
  });
}

void SimulatedDrive::async_read_feedback(FeedbackHandler h) {
  if (!connected_) {
    return boost::asio::post(executor(), [h = std::move(h)] {
      h({DriveErrc::NotConnected, "not connected"}, {});
    });
  }
  auto m = model_;
  // Each sensor the drives file configures, read through the model's registers as a Modbus
  // master would read them.
  struct SensorRead {
    RegisterField field;
    const char* what;
    std::function<void(DriveFeedback&, const std::uint16_t*)> store;
  };
  std::vector<SensorRead> sensors;
  if (cfg_.sensor)
    sensors.push_back({cfg_.sensor_field(), "swing sensor",
                       [f = cfg_.sensor_field()](DriveFeedback& fb, const std::uint16_t* r) {
                         fb.swing_rad = f.decode(r);
                       }});
  if (cfg_.hook_load)
    sensors.push_back({cfg_.hook_load->field, "hook load",
                       [f = cfg_.hook_load->field](DriveFeedback& fb, const std::uint16_t* r) {
                         fb.hook_load_n = f.decode(r);
                       }});
  if (cfg_.rope_sensor)
    sensors.push_back({cfg_.rope_sensor->field, "rope length sensor",
                       [s = *cfg_.rope_sensor](DriveFeedback& fb, const std::uint16_t* r) {
                         fb.rope_length_m = s.position(r);
                       }});
  reply([m, sensors = std::move(sensors), name = name(), h = std::move(h)](bool apply) mutable {
    DriveFeedback fb;
    std::optional<DriveResult> failed;
    if (apply) {
      const double now = sim_clock_now();
      fb = model_feedback(*m, now);
      for (const SensorRead& s : sensors) {
        std::vector<std::uint16_t> regs;
        const RegisterField& f = s.field;
        if (const auto ex = m->read_registers(now, f.address, f.registers(), regs)) {
          const modbus::Request req{
              modbus::Function::ReadHoldingRegisters, f.address, f.registers(), {}};
          failed =
              DriveResult{DriveErrc::Exception,
                          name + ": " + s.what + ": " + detail::exception_message(ex, req), ex};
          break;
        }
        s.store(fb, regs.data());
      }
    }
    return [h = std::move(h), fb, failed](const DriveResult& r) {
      if (r.ok() && failed) return h(*failed, DriveFeedback{});
      h(r, r.ok() ? fb : DriveFeedback{});
    };
  });
}

}  // namespace dualcrane::drivers
