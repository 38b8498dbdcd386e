// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// The dual-drive controller's stepped core: state machine, arm/disarm/reset sequencing and
// fault supervisor, with no I/O and no clock of its own. Whoever drives it (the Asio shell in
// controller.cpp, or a test in simulated time) passes the time into every call, performs the
// drive requests it asks for, and hands their replies back:
//
//        operator ──command(now)──▶ ┌──────────────┐ ──requests──▶ drives (TCP / RTU / sim)
//        schedule ───tick(now)────▶ │ControllerCore│ ◀──replies──── (reply(now, …))
//                                   └──────────────┘ ──output────▶ events, outcomes, log rows
//
// States (ControllerState) and what moves between them; every arrow into Stopping sends a
// quick stop to both drives, and Stopped is left only by a fault reset confirmed by both
// drives' status words (the latch also survives Disconnected). With hoist drives (the drives
// file's "role": "hoist") "both" reads "all four" throughout: connect, arm, disarm, reset, every
// stop and the supervision take the hoists as they take the trolleys (d_, n_), and the hoists
// hold where they stood when armed:
//
//   Disconnected ─connect─▶ Connecting ─both links up─▶ Connected ──arm──▶ Arming
//        ▲  ▲                   │ stop / link error         ▲  ▲             │ both operation
//        │  └───────────────────┘                           │  │ disarm      │ enabled
//        │ disconnect                    fault reset ───────┘  │ confirmed   ▼
//        └────────── Stopped ◀── standstill ── Stopping ◀──── Armed ◀─completed─ Running
//                      ▲   (or stop_timeout)      ▲  ▲ any     │ start            │
//                      │                          │  └─────────┴──────────────────┘
//                      └ drive in fault / quick   └ stop, fault, link loss, log failure,
//                        stop active on connect     foreign master (also from Arming)
//
// Jogs and the operator's shaped stop (a measured hook overload takes the operator Stop's
// arrows; every other stop above stays the immediate quick stop, also from these two states,
// and also when it comes during a shaped stop):
//
//   Armed ──jog(c ≠ 0)──▶ Jogging ──c = 0, shaped output at rest──▶ Armed (no latch)
//     ▲                    │    │ no jog() for jog_heartbeat_ms while c ≠ 0
//     │ at rest (no latch) ▼    ▼
//     └──────────────── Decelerating ◀──operator Stop── Running (a move)
//                           │ ▲──────operator Stop───── Jogging
//                           │ at rest, after an operator Stop: quick stop of all, latched
//                           └──────────────▶ Stopping ──▶ Stopped
//
// jog_hoists(c1, c2) takes jog()'s arrows in the same session: any command ≠ 0 starts or keeps
// the jog, Jogging ends at rest once every command is 0, and each of the two (the trolleys',
// the hoists') has its own heartbeat, either one's silence taking the timeout arrow for all.
//
// Jog and shaped stop feed a speed reference, ramp-limited to the tighter drive's acceleration
// limit, through a RealtimeShaper per trolley (the same reference for both in a jog, so the
// spacing holds; each trolley's own velocity in the stop of a move). A jog reference goes on
// only where the shaped output can still come to rest inside both trolleys' travel limits;
// a shaped stop of a move that could not is a quick stop instead. A jog's hoists (jog_hoists,
// one command per crane) follow a rope reference of their own in the same session: one ramp
// for both while their commands are equal (the ropes change alike: only the rest angle moves,
// unshaped), each rope its own ramp through a RealtimeShaper from the moment they differ until
// both are at rest (unequal ropes tilt and swing the load); held back likewise where a rope
// could not come to rest inside its hoist's travel limits (its rope range). Every shaper runs
// at phase_rate(), the swing's phase on the live ropes. A move's shaped stop brings its hoists
// to rest within their acceleration limits (step_hoists_to_rest).
//
// Each cycle (tick) the core asks for, per drive: at most one setpoint write (Armed, Running,
// Jogging, Decelerating), at most one control-word step (Arming, disarm, fault reset, quick
// stop repeats), and one feedback read. A control step is taken only on feedback read after the
// previous step, so the enable sequence can be cancelled between any two steps and nothing moves
// after a stop.
//
// Inside, the state is ControllerState plus small types for what used to be combinations of
// bools, each holding the data that only means something in it:
//
//   Latch      latched, E-STOP, and the reason and text of the latest stop: set by a stop,
//              cleared only by a confirmed fault reset (Latch::clear).
//   Sequence   the control-word sequence under way (Phase: Arming, ArmBackingOut, Disarming,
//              Resetting), its deadline and error, and the arm's drive and claim checks.
//   Run        std::variant<NoRun, MoveRun, JogRun>: the move (started and t0 from its first
//              cycle, settling) or the jog session (the trolleys' and the hoists' commands and
//              when each came, options, at rest since) whose outcome is due. Its RunFigures
//              (clock, cycles, errors, swing meters, start positions) outlive it for the
//              snapshot and summary() until the next run.
//   ShapedRef  the ramped, shaped reference of Jogging and Decelerating (the trolleys', and a
//              jog's hoists'), and whether that shaped stop ends latched.
//
// The run each state holds:
//
//   Running        MoveRun
//   Jogging        JogRun
//   Decelerating   the MoveRun or JogRun it stops
//   Armed          NoRun, or a JogRun holding at rest for JogOptions::hold_s
//   Stopping       the run it stopped (its outcome is out on Stopped), or NoRun
//   every other    NoRun
//
// tick() dispatches on the state to one handler each (tick_move, step_jog, tick_armed,
// tick_stopping, tick_arming), then steps the sequence and exchanges reads and setpoints;
// trigger_stop() to the shaped stop, stop_not_armed or stop_latching. The definitions are split
// by what they hold: controller_core.cpp (commands, snapshot, cycle), controller_core_sequence
// (arm, disarm, reset), _run (moves), _jog (jogs, shaped stops), _stop, and _supervise (replies,
// fault supervision).
#include <array>
#include <cstdint>
#include <deque>
#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "dualcrane/drivers/controller.hpp"
#include "dualcrane/drivers/jog_limits.hpp"
#include "dualcrane/drivers/run_log.hpp"
#include "dualcrane/drivers/swing_track.hpp"
#include "dualcrane/drivers/trolley_drive.hpp"
#include "dualcrane/realtime_shaper.hpp"
#include "dualcrane/swing_meter.hpp"

namespace dualcrane::drivers {

enum class RequestKind { Connect, Close, WriteControl, WriteSetpoint, WriteCommTimeout, Read };

struct DriveRequest {
  int drive = 0;
  RequestKind kind = RequestKind::Read;
  std::uint64_t id = 0;  // echoed in the reply (Close has no reply)
  std::uint16_t control_word = 0;
  bool urgent = false;  // quick stops jump the queue of a shared link
  double position_m = 0, velocity_m_s = 0;
  double timeout_s = 0;  // WriteCommTimeout
};

struct DriveReply {
  int drive = 0;
  std::uint64_t id = 0;
  DriveResult result;
  DriveFeedback feedback;  // Read only
};

// What a call produced, for the caller to act on.
struct CoreOutput {
  std::vector<DriveRequest> requests;  // in order; per drive the order matters
  std::vector<Event> events;
  struct Done {
    std::uint64_t ticket = 0;
    Command command = Command::Connect;
    CommandResult result;
  };
  std::vector<Done> done;
  std::optional<RunSummary> run_done;  // log_path left for the shell to fill
  std::vector<LogRow> log_rows;        // to the run log, in order
  bool sync_log = false;               // a stop began: flush the log to disk now
  bool close_log = false;              // the run ended: sync and close
  bool snapshot_changed = false;       // state changed or a cycle ran
};

class ControllerCore {
 public:
  // `cfg` must pass require_valid(); reply timeouts given as "auto" are resolved here.
  explicit ControllerCore(DrivesConfig cfg);
  const DrivesConfig& config() const { return cfg_; }

  // Operator commands, at time `now` [s]; each outcome arrives in output().done with its ticket
  // (at once when refused). stop() is Stop, EStop or a shell's own reason (Internal).
  void connect(double now, std::uint64_t ticket);
  void disconnect(double now, std::uint64_t ticket);
  void arm(double now, std::uint64_t ticket);
  void disarm(double now, std::uint64_t ticket);
  void fault_reset(double now, std::uint64_t ticket);
  // Whether `plan` starts now, decided in one place for every way of moving the crane (move,
  // go to, return, settle, calibration): the plan's own verdict (admit, computed by the
  // caller), where the trolleys stand, the swing the load has now (start_swing_limit_deg; a
  // settle move is exempt) and the controller's state. start() decides from it, and the shell
  // asks it before it opens a run log. Cheap: no simulation.
  struct StartVerdict {
    std::vector<Violation> violations;  // the plan's, the start offset, the swing now
    Text state;  // why the controller's state refuses it (not armed, latched, a run on); empty
    bool ok() const { return violations.empty() && state.empty(); }
  };
  StartVerdict start_verdict(const CheckedPlan& plan) const;
  // The run's outcome arrives as output().run_done (at once when refused, with violations).
  void start(double now, const CheckedPlan& plan);
  // A jog run holding at rest (JogOptions::hold_s) ends now, its outcome out, so that a move
  // can begin with a summary and a log of its own. Nothing happens otherwise.
  void end_jog_hold(double now);
  // Where the trolleys stand and the swing readings of the last kSwingWindow_s (check_live).
  LiveState live_state() const;
  // OperatorStop during a move or a jog is the shaped stop (see the diagram above).
  void stop(double now, StopReason reason, const Text& why);
  // The operator's jog command (DualDriveController::jog); refused in words (and an event)
  // unless allowed(Command::Jog) and the command is finite.
  Permission jog(double now, double command, const JogOptions& opt = {});
  // The operator's hoist jog (DualDriveController::jog_hoists): per crane, -1..1 of its hoist's
  // jog speed, + raising the hook (the rope shortens). The same jog session, heartbeat, stops and
  // supervision as jog() (a jog may move trolleys and hoists at once, each axis repeating its
  // own command); refused in words as jog() is, and without hoist drives.
  Permission jog_hoists(double now, std::array<double, 2> command, const JogOptions& opt = {});
  // The impulses for jogs and shaped stops (default unshaped); used from the next jog or stop.
  void set_shaper(const Shaper& s);
  // The crane the jogs move (the run's config, at the trolleys' spacing): while jogging, the
  // swing limit measures from its rest angle; and `limit` (jog_load_limit, computed by the
  // caller, never in a cycle) holds the acceleration of jogs and shaped stops so that neither
  // crane's hook load exceeds its limit, or refuses jogs when none would. Used from the next
  // jog or stop.
  void set_crane(const CraneParams& crane, const JogLoadLimit& limit);

  // The shell could not write the run log: both stop (log_failed) if a move is on.
  void log_failed(double now, const std::string& why);

  // One control cycle: `scheduled` is when the cycle was due, `now` when it runs.
  void tick(double now, double scheduled);
  void reply(double now, const DriveReply& r);

  CoreOutput take_output();
  Snapshot snapshot() const;
  ControllerState state() const { return state_; }
  bool stop_latched() const { return latch_.latched; }
  // A move or jog run whose outcome is due.
  bool run_active() const { return !std::holds_alternative<NoRun>(run_); }
  // The plan's own verdict, plus check_live (start offset, swing now) once both have answered.
  std::vector<Violation> violations_for(const CheckedPlan& plan) const;
  // The current (or last) move's figures, as a run that ended now would report them.
  RunSummary summary(bool completed) const;
  // True while quick stops are queued or in flight (the shell waits for them before closing).
  bool quick_stop_in_flight() const;

 private:
  struct DriveRt {
    bool link_up = false;
    DriveFeedback fb;
    bool have_fb = false;
    std::uint64_t fb_seq = 0;    // request sequence number of the read whose reply is in fb
    std::uint64_t fb_cycle = 0;  // the cycle that read was issued in
    int missed = 0;
    bool reported_silent = false;
    bool read_pending = false;
    int writes_pending = 0;
    std::uint64_t seq = 0;            // requests issued to this drive
    std::uint64_t last_step_seq = 0;  // the latest control step (or quick stop) issued
    std::uint64_t qs_seq = 0;         // the latest quick stop issued
    int qs_pending = 0;
    double cmd_x = 0, cmd_v = 0, hold_x = 0;
    double prev_cmd_v = 0;      // the last cycle's, for a speed drive's lead (speed_reference)
    double last_reference = 0;  // the speed reference last written
    double err = 0;
    std::optional<double> theta_meas_rad;  // the swing sensor's latest reading
    detail::SwingTrack swing;              // the readings of the last kSwingWindow_s (check_live)
    std::uint64_t setpoint_writes = 0;
    // The last setpoints we wrote, target and speed (foreign-master check).
    std::deque<std::pair<double, double>> recent_targets;
    std::optional<std::uint16_t> control_written;  // the last control word we wrote
    double last_write_ok_t = -1;                   // last acknowledged setpoint (watchdog warning)
    bool arm_done = false;
    bool foreign_warned = false;
    int reset_step = 0;
  };
  struct Pending {
    int drive;
    RequestKind kind;
    std::uint64_t seq;
    bool quick_stop = false;
    std::uint64_t cycle = 0;  // total_cycles_ when issued
  };
  enum class Phase { None, Arming, ArmBackingOut, Disarming, Resetting };
  // The control-word sequence under way (arm, its back-out, disarm, fault reset), stepped one
  // word per drive per fresh reply until confirmed or past its deadline.
  struct Sequence {
    Phase phase = Phase::None;
    double deadline = 0;
    Text error;                  // why the arm failed or the reset is not confirmed, so far
    bool arm_checked = false;    // the drives' states were checked and the first writes sent
    bool claim_checked = false;  // both drives read back the arm's claim (claim_refused)
  };
  // The latch: set by every stop of armed or moving drives, by an E-STOP in any state and by
  // a drive found in fault or quick stop active; cleared only by a confirmed fault reset. The
  // reason and text are the latest stop's, also of one that does not latch (a jog timeout's
  // shaped stop, an E-STOP with nothing armed); an arm or a run begins without them.
  struct Latch {
    bool latched = false;
    bool estop = false;  // an E-STOP set it
    StopReason reason = StopReason::None;
    Text text;

    void set(StopReason r, const Text& why) {
      latched = true;
      note(r, why);
    }
    void set_estop() { estop = latched = true; }  // reason and text: per state (trigger_stop)
    void note(StopReason r, const Text& why) {
      reason = r;
      text = why;
    }
    void clear_reason() { note(StopReason::None, {}); }
    void clear() { *this = {}; }  // a confirmed fault reset, the only way out
  };

  // The run: a move or a jog session, from its start until its outcome is out (finish_run).
  struct NoRun {};
  // A start()'s move of plan_; it begins on the next cycle, so it shares the schedule.
  struct MoveRun {
    bool started = false;  // its first cycle ran, at t0 (when that cycle was due)
    double t0 = 0;
    bool done = false;  // the plan's time is over: settling until settle_deadline
    double settle_deadline = 0;
  };
  // A jog session: from the jog that starts moving until at rest (and opt.hold_s after).
  struct JogRun {
    JogOptions opt;
    double t0 = 0;                      // that first jog
    double cmd = 0, last_cmd_t = 0;     // the operator's latest trolley command, and when it came
    std::array<double, 2> hoist_cmd{};  // the latest hoist command per crane (+ raises)
    double hoist_cmd_t = 0;             // when it came
    double rest_since = -1;             // at rest since then (Armed, holding for opt.hold_s)
    void release() {
      cmd = 0;
      hoist_cmd = {};
    }
  };
  using Run = std::variant<NoRun, MoveRun, JogRun>;
  // What the current run reports (snapshot, summary(), log rows); kept when it ends, until
  // the next run begins.
  struct RunFigures {
    bool jog = false;  // a jog's: no plan duration; set_crane's crane supervises it
    double t = 0;      // the run's clock [s] (the log's time)
    std::uint64_t cycles = 0, late_cycles = 0;
    double max_track = 0, max_spacing = 0;
    std::array<SwingMeter, 2> swing{};  // per rope, the run's readings
    std::optional<Angles> rest0;        // where the ropes hung at rest at the run's first row
    RunTrace trace;                     // per cycle, for the run's measured result
    bool trace_full = false;            // more cycles than kMaxTraceRows
    std::array<double, 2> start_x{};
  };
  // The speed reference of Jogging and Decelerating (a jog's, or a move's shaped stop): one
  // ramp and one causal shaper per trolley, built when the shaper changes (never while
  // stepping), reset at each jog or stop.
  struct ShapedRef {
    std::array<std::optional<RealtimeShaper>, 2> rt;
    std::array<std::optional<RampLimiter>, 2> ramp;
    std::array<double, 2> base_x{};  // setpoint = base + shaped position
    std::array<double, 2> rest_x{};  // predicted rest, for the snapshot
    double prev_t = 0;               // the latest step
    bool limited = false;            // the jog is held back by a travel limit
    bool stop_latches = false;       // Decelerating ends in a latched quick stop at rest
    // The hoists' references in a jog, in rope length (their limits' unit). Both hoists on one
    // command change both ropes alike, which moves only the rest angle: they follow one ramp
    // (the tighter hoist's limits, so the ropes stay equal), unshaped. Once the commands
    // differ the ropes change unequally, which tilts and swings the load: from then until
    // both are at rest each rope follows its own hoist's ramp through a RealtimeShaper (the
    // trolleys' shaper and phase rate), reset to the speed it had, so nothing jumps.
    struct Hoist {
      std::optional<RampLimiter> ramp;  // its own jog speed and acceleration limit
      std::optional<RealtimeShaper> rt;
      double base_l = 0;    // shaped: rope = base + shaped position
      double l = 0, v = 0;  // the reference now: rope length [m] and its rate [m/s]
      double rest_l = 0;    // where it comes to rest, should its command go to 0 now
    };
    std::array<Hoist, 2> hoist;
    std::optional<RampLimiter> hoist_joint;  // both hoists on one command
    bool hoist_shaped = false;
    bool hoist_limited = false;  // the hoist jog is held back by a rope limit
  };

  DriveRequest& request(int i, RequestKind kind);
  // `stop`: the word that stops the run (a quick stop always is): the stop waits for the
  // drive's answer to it, and says it again if the drive stays enabled.
  void control(int i, DriveCommand c, bool urgent = false, bool stop = false);
  double speed_reference(int i) const;
  void read(int i);
  void setpoint(int i, double x, double v);
  void emit(double now, EventKind k, int drive, Text text);
  void set_state(double now, ControllerState s);
  void finish(std::uint64_t& ticket, Command c, bool ok, const Text& msg);
  void close_links();
  bool fresh(int i) const { return d_[i].have_fb && d_[i].fb_seq > d_[i].last_step_seq; }
  bool reachable(int i) const;
  Text not_ready_to_arm() const;
  Text drive_not_ready(int i, bool* answered) const;
  Text comm_loss_not_set(int i) const;
  // `why`, with the latched stop's reason and sentence when a stop is latched.
  Text latched_why(const Text& why) const;
  Text who(int i) const { return Text::drive(i, name(i)); }  // drive i, as a text argument
  const std::string& name(int i) const { return cfg_.drive(i).name; }
  // Crane k's rope length as measured: its hoist drive's position through the rope mapping,
  // or its trolley's rope_length_sensor; none without a reading.
  std::optional<double> rope_length(int k) const;
  bool all_links_up() const;
  // Hoist k's reference at the move's time t: the plan's rope profile through its mapping
  // (where it stands held without one).
  std::pair<double, double> hoist_reference(int k, double t) const;
  // When the move ends: its last motion (the trolleys' or, ending later, the hoisting's) and then
  // the plan's hold.
  double move_end_s() const;
  void step_hoists_to_rest(double dt);
  // Drive i's place in the drives file, as the texts' "drives[N]" name it.
  std::string file_index(int i) const {
    return std::to_string(cfg_.file_index[static_cast<std::size_t>(i)]);
  }
  DriveSnapshot drive_snapshot(int i, const LiveState& live) const;

  void on_connect_reply(double now, int i, const DriveResult& r);
  void on_read(double now, int i, const DriveFeedback& fb);
  void on_failure(double now, int i, RequestKind kind, const DriveResult& r);
  void supervise(double now, int i);
  bool watchdog_changed(int i) const;
  bool control_changed(int i) const;
  // The setpoint register drive i holds (its target position, or a speed drive's reference
  // where it has none), read back, when it is none of ours: the value and the nearest of ours.
  struct Foreign {
    double held = 0, nearest = 0;
    bool speed = false;  // the reference [m/s], not a target position [m]
    std::string held_text() const;
    std::string nearest_text() const;
  };
  std::optional<Foreign> foreign_target(int i) const;
  bool claim_refused(double now);
  void refuse_arm(double now, const Text& why);
  void check_swing(double now, int i);
  void check_hook_load(double now, int i);
  void check_rope(double now, int i);
  bool check_tilt(double now);
  // The swing's phase rate for the shaped reference (RealtimeShaper::step): the supervised
  // crane's period over its period on the measured ropes, at the trolleys' spacing; 1 without
  // both readings. Recomputed when a rope or the spacing has moved since (phase_).
  double phase_rate();
  void after_both_read(double now);
  void check_completed(double now, MoveRun& m);
  void trigger_stop(double now, StopReason reason, const Text& why, int drive);
  bool shaped_stop_taken(double now, StopReason reason, const Text& why, int drive);
  void stop_not_armed(double now, StopReason reason, const Text& why, int drive, bool any_link);
  void stop_latching(double now, StopReason reason, const Text& why, int drive);
  void check_stopped(double now);
  void finish_stop(double now, bool timed_out);
  void finish_run(double now, bool completed);
  void latch_from_drives(double now);
  void step_arming(double now);
  void write_claim(double now);
  void hold_armed(double now);
  void step_back_out(double now, Phase phase);
  void step_reset(double now);
  void log_row();
  static constexpr std::size_t kMaxTraceRows = 400000;
  void trace_row(const LogRow& row);
  std::optional<RunResult> measured_result() const;
  void warn_late(double now, double lateness_s);
  bool refuse_reset_while_moving(double now);
  bool enabled() const;  // Armed, Running, Jogging, Decelerating: the drives follow setpoints
  void begin_run(Run run);
  std::optional<double> run_t0() const;
  bool move_started() const;
  void tick_move(double now, double scheduled, MoveRun& m);
  void tick_armed(double now);
  void tick_stopping(double now);
  void tick_arming(double now);
  void step_sequence(double now);
  void exchange();
  void check_jog_heartbeat(double now);
  double held_at_travel_limit(double now, double c, double dt);
  enum class JogAxis { Trolleys, Hoists };
  // jog() and jog_hoists(): one path, `c` the trolleys' command twice or each hoist's.
  Permission jog_axis(double now, JogAxis axis, std::array<double, 2> c, const JogOptions& opt);
  // Why this jog command is refused now (empty: it is not).
  Text jog_refusal(JogAxis axis, const std::array<double, 2>& c) const;
  void begin_hoist_jog(double now);
  // One step of the hoists' jog references (JogRun), `rate` the shaper's phase rate.
  void step_hoist_jog(double now, double dt, double rate);
  void shape_hoists(double since, double rate);
  std::array<double, 2> hoists_held_at_rope_limit(double now, std::array<double, 2> u, double dt);
  bool hoists_at_rest() const;
  void begin_jog(double now, const JogOptions& opt);
  bool begin_shaped_stop(double now, StopReason reason, const Text& why);
  void step_jog(double now);
  void jog_at_rest(double now);
  void build_shapers();
  void build_ramps();
  const std::optional<CraneParams>& supervised_crane() const;
  // Where the payload hangs at rest now: the supervised crane at the trolleys' actual spacing,
  // on the measured ropes when both are read (rest_angles); none without a crane.
  std::optional<Angles> rest_now() const;
  Text travel_problem(const std::array<double, 2>& rest) const;
  // Why drive i resting at `rest` (a trolley's position, a hoist's rope) would be beyond its
  // travel limits ("" when within).
  Text beyond_travel(int i, double rest) const;

  DrivesConfig cfg_;
  // Every drive: [0], [1] the trolleys, [2], [3] the hoists (DrivesConfig::drive(i)); n_ of
  // them are in use (2, or 4 with hoist drives). What concerns every drive (connect, arm,
  // disarm, reset, reads, setpoints, every stop, supervision) walks i < n_; what concerns the
  // trolleys (plan, jog, spacing, swing, hook load) walks the first two.
  std::array<DriveRt, 4> d_;
  int n_ = 2;
  ControllerState state_ = ControllerState::Disconnected;
  Sequence seq_;
  std::uint64_t next_id_ = 1;
  std::map<std::uint64_t, Pending> pending_;
  CoreOutput out_;

  std::uint64_t connect_ticket_ = 0, arm_ticket_ = 0, disarm_ticket_ = 0, reset_ticket_ = 0;
  int connect_remaining_ = 0;
  int claim_counts_ = 1;  // this controller's claim offset [target register counts]
  std::string connect_errors_;

  Latch latch_;
  double stop_deadline_ = 0;  // Stopping gives up waiting for standstill then (stop_timeout)
  bool tracking_valid_ = false;

  // The latest move's plan (a jog without set_crane's crane is supervised against its crane).
  std::optional<MotionPlan> plan_;
  // Its ropes' profiles when it hoists on hoist drives (plan_->hoist_ropes()); none otherwise.
  std::optional<RopeSchedule> hoisting_;
  Run run_;
  RunFigures figures_;
  std::uint64_t total_cycles_ = 0;
  double spacing_err_ = 0;
  double lateness_ms_ = 0;
  bool cycle_late_ = false;
  double last_late_warning_t_ = -1e9;
  std::string row_events_;
  double last_tick_ = 0;  // when the latest cycle ran (the setpoints' instant)

  Shaper shaper_;
  bool shapers_stale_ = true;
  ShapedRef ref_;
  std::optional<CraneParams> jog_crane_;  // set_crane's; none: the swing is not supervised
  JogLoadLimit jog_load_;                 // acceleration_m_s2 0 = not computed (drives' limit)
  std::string last_jog_refusal_;  // the refusal last logged; cleared by a jog that is allowed
  // phase_rate()'s last figures: the ropes and spacing it was computed at, and the rate.
  struct PhaseCache {
    std::array<double, 2> ropes{-1, -1};
    double spacing = 0;
    double rate = 1;
  };
  PhaseCache phase_;
};

}  // namespace dualcrane::drivers
