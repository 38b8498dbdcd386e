// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// The controller's stepped core against two drive models in simulated time: every request is
// applied to its model when issued and answered `latency` later (or times out), cycles come
// exactly on schedule unless a test delays one. Nothing here reads a clock, so the outcome is
// the same on an idle machine and on a loaded one.

#include <algorithm>
#include <functional>
#include <map>
#include <memory>
#include <optional>

#include "dualcrane/drivers/controller_core.hpp"
#include "dualcrane/drivers/drive_model.hpp"
#include "dualcrane/drivers/simulated_crane.hpp"
#include "dualcrane/drivers/simulated_drive.hpp"
#include "test_support.hpp"

namespace dualcrane::drivers::test {

class CoreRig {
 public:
  explicit CoreRig(DrivesConfig c)
      : cfg(std::move(c)), core(std::make_unique<ControllerCore>(cfg)) {
    for (int i = 0; i < cfg.drive_count(); ++i) {
      const DriveConfig& d = cfg.drive(i);
      models[static_cast<std::size_t>(i)] =
          std::make_shared<DriveModel>(d.sim, d.registers, d.profile);
    }
    next_tick = cfg.cycle_period_s();
  }

  // A crane behind both drive models (as DriveFactory puts one behind sim drives); drives with
  // a "sensor" (a "hook_load") in cfg then read its angle (its load) with every feedback read.
  // With hoist drives in cfg the ropes follow them (SimHoistDrives, the cfg's rope mappings).
  std::shared_ptr<SimulatedCrane> bind_crane(const SimPlant& plant = {}) {
    if (cfg.hoists) {
      crane = SimulatedCrane::bind(
          plant, models[0], models[1],
          {{models[2], models[3]}, {(*cfg.hoists)[0].rope, (*cfg.hoists)[1].rope}});
    } else {
      crane = SimulatedCrane::bind(plant, models[0], models[1]);
    }
    return crane;
  }

  // A new core on the same drives, as when the console or the CLI restarts.
  void restart_core() {
    core = std::make_unique<ControllerCore>(cfg);
    inflight.clear();
    connected = {};
  }

  // ---- commands (outcome by ticket) ---------------------------------------------------------
  std::uint64_t connect() {
    return command([&](auto t) { core->connect(now, t); });
  }
  std::uint64_t disconnect() {
    return command([&](auto t) { core->disconnect(now, t); });
  }
  std::uint64_t arm() {
    return command([&](auto t) { core->arm(now, t); });
  }
  std::uint64_t disarm() {
    return command([&](auto t) { core->disarm(now, t); });
  }
  std::uint64_t fault_reset() {
    return command([&](auto t) { core->fault_reset(now, t); });
  }
  void start(const MotionPlan& p) {
    core->start(now, admit(cfg, p));
    pump();
  }
  void stop(StopReason r = StopReason::OperatorStop, const std::string& why = "test stop") {
    core->stop(now, r, why);
    pump();
  }
  Permission jog(double command, const JogOptions& opt = {}) {
    const auto p = core->jog(now, command, opt);
    pump();
    return p;
  }
  Permission jog_hoists(std::array<double, 2> command, const JogOptions& opt = {}) {
    const auto p = core->jog_hoists(now, command, opt);
    pump();
    return p;
  }

  std::optional<CommandResult> result(std::uint64_t ticket) const {
    const auto it = done.find(ticket);
    if (it == done.end()) return std::nullopt;
    return it->second;
  }
  // Runs until the command has an outcome (or `limit` simulated seconds pass).
  CommandResult wait(std::uint64_t ticket, double limit = 5.0) {
    run_until([&] { return result(ticket).has_value(); }, limit);
    auto r = result(ticket);
    return r ? *r : CommandResult{false, "no outcome within the simulated limit", {}};
  }
  // With swing sensors, a swing period of readings first (at most kSwingWindow_s): a plan's
  // start is judged on them (check_live).
  void connect_and_arm() {
    const auto c = wait(connect());
    ASSERT_TRUE(c.ok) << c.message;
    if (cfg.drives[0].sensor || cfg.drives[1].sensor) run_for(kSwingWindow_s);
    const auto a = wait(arm());
    ASSERT_TRUE(a.ok) << a.message;
  }
  std::optional<RunSummary> run(const MotionPlan& p, double limit = 30.0) {
    const auto before = runs.size();
    start(p);
    run_until([&] { return runs.size() > before; }, limit);
    if (runs.size() == before) return std::nullopt;
    return runs.back();
  }
  MotionPlan tandem(double distance = 0.3, double v = 0.5, double a = 1.0) const {
    const double x1 = models[0]->status(now).position_m;
    const double x2 = models[1]->status(now).position_m;
    // The plan carries the crane it is made for (the swing limit's equilibrium).
    std::optional<CraneParams> p;
    if (crane) p = crane->plant().crane;
    return make_tandem_plan(trapezoid(distance, v, a), x1, x2 - x1, p);
  }

  // ---- time ---------------------------------------------------------------------------------
  // Advances simulated time event by event (cycles and replies) until `pred` holds or `limit`
  // seconds have passed; true if it held.
  bool run_until(const std::function<bool()>& pred, double limit) {
    const double end = now + limit;
    while (!pred()) {
      if (!step(end)) return pred();
    }
    return true;
  }
  void run_for(double s) {
    const double end = now + s;
    while (step(end)) {
    }
    now = end;
  }
  // The next cycle runs `delay` seconds after it was due (a stalled scheduler).
  void delay_next_tick(double delay) { tick_delay = delay; }

  Snapshot snapshot() const { return core->snapshot(); }
  DriveModel::Status status(int i) const {
    return models[static_cast<std::size_t>(i)]->status(now);
  }
  bool has_event(const std::string& fragment) const {
    return std::any_of(events.begin(), events.end(), [&](const Event& e) {
      return e.message.find(fragment) != std::string::npos;
    });
  }
  std::size_t count(RequestKind k, int drive, std::optional<std::uint16_t> cw = {}) const {
    return static_cast<std::size_t>(std::count_if(sent.begin(), sent.end(), [&](const auto& q) {
      return q.kind == k && q.drive == drive && (!cw || q.control_word == *cw);
    }));
  }

  DrivesConfig cfg;
  std::unique_ptr<ControllerCore> core;
  std::array<std::shared_ptr<DriveModel>, 4> models;  // the trolleys, then any hoists
  std::shared_ptr<SimulatedCrane> crane;
  double now = 0;
  double latency = 0.002;
  std::array<bool, 4> connected{};
  std::array<bool, 4> silent{};  // requests time out
  std::array<bool, 4> refuse_connect{};
  std::array<double, 4> connect_delay{};
  // A hoist encoder under each crane, run by someone else (drives with a "rope_length_sensor"):
  // the rope length it reads at `now`. Unset: the rope_length register as the model serves it.
  std::array<std::function<double(double now)>, 2> rope_reading;
  // Called after a request reached its model (tests inject a second master here).
  std::function<void(const DriveRequest&)> on_request;

  std::map<std::uint64_t, CommandResult> done;
  std::vector<RunSummary> runs;
  std::vector<Event> events;
  std::vector<LogRow> rows;
  std::vector<DriveRequest> sent;
  int log_fail_after_rows = -1;  // the shell's log write fails after this many rows

 private:
  template <class F>
  std::uint64_t command(F f) {
    const auto t = next_ticket++;
    f(t);
    pump();
    return t;
  }

  void pump() {
    for (int guard = 0; guard < 8; ++guard) {
      CoreOutput o = core->take_output();
      if (o.requests.empty() && o.events.empty() && o.done.empty() && !o.run_done &&
          o.log_rows.empty())
        return;
      for (const auto& q : o.requests) handle(q);
      for (auto& e : o.events) events.push_back(e);
      for (auto& d : o.done) done[d.ticket] = d.result;
      if (o.run_done) runs.push_back(*o.run_done);
      bool log_failed = false;
      for (auto& r : o.log_rows) {
        if (log_fail_after_rows >= 0 && static_cast<int>(rows.size()) >= log_fail_after_rows) {
          log_failed = true;
          break;
        }
        rows.push_back(r);
      }
      if (log_failed) {
        log_fail_after_rows = -1;
        core->log_failed(now, "write failed: No space left on device");
      }
    }
  }

  void handle(const DriveRequest& q) {
    sent.push_back(q);
    const auto i = static_cast<std::size_t>(q.drive);
    auto& m = *models[i];
    const DriveConfig& dc = cfg.drive(q.drive);
    if (q.kind == RequestKind::Close) {
      connected[i] = false;
      // Replies of the closed link arrive as Cancelled, which the core must ignore.
      for (auto& f : inflight) {
        if (f.r.drive == q.drive) f.r.result = {DriveErrc::Cancelled, "closed"};
      }
      return;
    }
    DriveReply r{q.drive, q.id, {}, {}};
    double due = now + latency;
    const double timeout = dc.reply_timeout_ms * 1e-3;
    if (q.kind == RequestKind::Connect) {
      due = now + connect_delay[i];
      if (refuse_connect[i]) {
        r.result = {DriveErrc::LinkDown, dc.name + ": connection refused"};
      } else {
        connected[i] = true;
      }
    } else if (!connected[i]) {
      r.result = {DriveErrc::NotConnected, "not connected"};
    } else if (silent[i] || m.link_dropped(now)) {
      r.result = {DriveErrc::Timeout, dc.name + ": no reply in time"};
      due = now + (timeout > 0 ? timeout : 0.016);
    } else {
      switch (q.kind) {
        case RequestKind::WriteControl:
          m.write_control(now, q.control_word);
          break;
        case RequestKind::WriteSetpoint:
          m.write_setpoint(now, q.position_m, q.velocity_m_s);
          break;
        case RequestKind::WriteCommTimeout:
          m.write_comm_timeout(now, q.timeout_s);
          break;
        case RequestKind::Read: {
          r.feedback = model_feedback(m, now);
          if (dc.sensor) {
            // As SimulatedDrive reads it: through the model's registers.
            const auto f = dc.sensor_field();
            std::vector<std::uint16_t> regs;
            if (const auto ex = m.read_registers(now, f.address, f.registers(), regs)) {
              r.result = {DriveErrc::Exception, dc.name + ": swing sensor exception", ex};
              r.feedback = {};
            } else {
              r.feedback.swing_rad = f.decode(regs.data());
            }
          }
          if (dc.hook_load && r.result.ok()) {
            const auto& f = dc.hook_load->field;
            std::vector<std::uint16_t> regs;
            if (const auto ex = m.read_registers(now, f.address, f.registers(), regs)) {
              r.result = {DriveErrc::Exception, dc.name + ": hook load exception", ex};
              r.feedback = {};
            } else {
              r.feedback.hook_load_n = f.decode(regs.data());
            }
          }
          if (dc.rope_sensor && r.result.ok()) {
            if (rope_reading[i]) {
              r.feedback.rope_length_m = rope_reading[i](now);
            } else {
              const auto& s = *dc.rope_sensor;
              std::vector<std::uint16_t> regs;
              if (const auto ex =
                      m.read_registers(now, s.field.address, s.field.registers(), regs)) {
                r.result = {DriveErrc::Exception, dc.name + ": rope sensor exception", ex};
                r.feedback = {};
              } else {
                r.feedback.rope_length_m = s.position(regs.data());
              }
            }
          }
          break;
        }
        default:
          break;
      }
      if (on_request) on_request(q);
    }
    inflight.push_back({due, r});
  }

  // One event (a reply or a cycle) no later than `end`; false when there is none.
  bool step(double end) {
    const double tick_at = next_tick + tick_delay;
    auto first = std::min_element(inflight.begin(), inflight.end(),
                                  [](const auto& a, const auto& b) { return a.due < b.due; });
    const bool reply_first = first != inflight.end() && first->due <= tick_at;
    const double t = reply_first ? first->due : tick_at;
    if (t > end) return false;
    now = std::max(now, t);
    if (reply_first) {
      const auto r = first->r;
      inflight.erase(first);
      core->reply(now, r);
    } else {
      core->tick(now, next_tick);
      next_tick += cfg.cycle_period_s();
      while (next_tick <= now) next_tick += cfg.cycle_period_s();
      tick_delay = 0;
    }
    pump();
    return true;
  }

  struct InFlight {
    double due;
    DriveReply r;
  };
  std::vector<InFlight> inflight;
  double next_tick = 0;
  double tick_delay = 0;
  std::uint64_t next_ticket = 1;
};

}  // namespace dualcrane::drivers::test
