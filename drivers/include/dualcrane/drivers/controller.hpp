// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <future>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "dualcrane/drivers/cia402.hpp"
#include "dualcrane/drivers/controller_texts.hpp"
#include "dualcrane/drivers/drives_config.hpp"
#include "dualcrane/drivers/jog_limits.hpp"
#include "dualcrane/drivers/motion_plan.hpp"
#include "dualcrane/drivers/simulated_crane.hpp"
#include "dualcrane/run_result.hpp"
#include "dualcrane/shaper.hpp"

namespace boost::asio {
class io_context;
}

// The dual-drive controller: both trolleys armed together, the plan checked before anything is
// sent, setpoints streamed to both drives in the same cycle from one clock, and any fault
// stopping both. Asio runs on the controller's own thread; every public member is thread-safe
// and never blocks on I/O, so a GUI can call it from its event loop.
namespace dualcrane::drivers {

class TrolleyDrive;

enum class ControllerState {
  Disconnected,  // nothing open (initial, after disconnect(), after a link loss)
  Connecting,
  Connected,  // links up, drives polled every cycle, not enabled
  Arming,
  Armed,     // both drives operation enabled, holding position, setpoints every cycle
  Running,   // streaming the plan
  Stopping,  // quick stop sent to both, waiting for standstill
  Stopped,   // stopped after a fault or operator stop; fault_reset() to go on
  // Both trolleys following the operator's jog command, ramp-limited and shaped (a released
  // command decelerates here too, shaped, and returns to Armed at rest).
  Jogging,
  // A shaped stop to rest: the operator's Stop during a move or a jog (then a quick stop at
  // rest latches it: Stopping, Stopped), or a jog whose commands stopped coming (then Armed).
  Decelerating,
};
// "disconnected", "connecting", ..., "jogging", "decelerating"
const char* to_string(ControllerState s);

enum class StopReason {
  None,
  OperatorStop,    // stop()
  EStop,           // estop()
  DriveFault,      // a drive reported a fault
  DriveStateLost,  // a drive left operation enabled on its own (e.g. its watchdog tripped)
  ReplyTimeout,    // a drive missed its reply deadline for missed_reply_cycles cycles
  LinkLost,        // connection closed / serial error
  TrackingError,   // |commanded - actual| over the drive's tracking limit
  SpacingError,    // |(x2 - x1) - (x2_cmd - x1_cmd)| over spacing_error_limit_m
  StopTimeout,     // both trolleys not at standstill within stop_timeout_ms
  SettleTimeout,   // the plan ended but the trolleys did not come to rest on target in time
  LogFailed,       // the run log could not be written: no move runs unrecorded
  ForeignMaster,   // another master writes setpoints to, or enabled, one of our drives
  SwingLimit,      // a measured swing beyond swing_limit_deg
  Internal,
  JogTimeout,  // no jog command within jog_heartbeat_ms: shaped stop to rest, not latched
  // A measured hook load above its crane's rated load x tandem derating (the plan's crane)
  // while the trolleys move: shaped stop to rest, latched.
  HookOverload,
  // A rope's measured length left rope_length_tolerance_m of the plan's during a move (a hoist
  // moved under it): shaped stop to rest, latched.
  RopeChanged,
  // The payload's tilt on the measured ropes beyond tilt_limit_deg while the drives are enabled.
  TiltLimit,
};
// What the program knows of a stop reason: one row per reason in controller_table.cpp, in the
// enum's order, so a new reason is one enumerator above and one row there.
struct StopReasonRow {
  StopReason reason;
  const char* id;    // to_string(): the stable identifier of JSON, logs and the CLI
  const char* name;  // the operator's words, English (the studio translates them); nullptr: id
  // While the trolleys move, a shaped stop to rest rather than the quick stop (trigger_stop).
  bool shaped;
  // Latches with nothing enabled too (disconnected, connecting, connected): only the E-STOP.
  bool latches_unarmed;
};
std::span<const StopReasonRow> stop_reasons();       // every row, in the enum's order
const StopReasonRow* stop_reason_row(StopReason r);  // nullptr for a value not in the enum
// Stable identifiers for JSON and logs: "none", "operator_stop", "estop", "drive_fault",
// "drive_state_lost", "reply_timeout", "link_lost", "tracking_error", "spacing_error",
// "stop_timeout", "settle_timeout", "log_failed", "foreign_master", "swing_limit", "internal",
// "jog_timeout", "hook_overload", "rope_changed", "tilt_limit"; "?" for a value not in the enum.
const char* to_string(StopReason r);

// What an operator (GUI or CLI) can ask of the controller.
enum class Command { Connect, Disconnect, Arm, Disarm, Start, Stop, EStop, FaultReset, Jog };
const char* to_string(Command c);  // "connect", "disconnect", "arm", ...

// The one state/command table: whether `c` is accepted in state `s` (with a stop latched or
// not), and if not, why, in words for the operator ("stopped (estop): fault reset first").
// Stop and EStop are accepted in every state. The GUI enables its buttons from this and the
// controller refuses with the same words, so the two cannot disagree.
struct Permission {
  bool ok = false;
  std::string why;  // empty when ok
};
Permission allowed(ControllerState s, bool stop_latched, Command c);

// What each state means for the drives, beside allowed() and from one row per state
// (controller_table.cpp), for the controller, the studio and the CLI alike:
// Armed, Running, Jogging, Decelerating: both drives in operation enabled, under our setpoints.
bool drives_enabled(ControllerState s);
// The same and Arming: a stop here latches until fault reset.
bool arming_or_enabled(ControllerState s);
// The same and Stopping: the drives follow this controller (the case behind the plan must not
// change; a controller shut down here quick-stops both first).
bool operating(ControllerState s);
// Running, Stopping, Jogging, Decelerating: the trolleys may be moving.
bool trolleys_may_move(ControllerState s);
// Running, Jogging, Decelerating: the operator's Stop is a shaped stop to rest (a move's once
// it has started), not a quick stop.
bool stop_is_shaped(ControllerState s);
// Disconnected, Connected, Stopped: nothing is under way (not connecting, not operating).
bool idle(ControllerState s);

struct DriveSnapshot {
  std::string name;
  bool link_up = false;
  std::uint16_t status_word = 0;
  cia402::State state = cia402::State::Unknown;
  std::string state_text;  // e.g. "0x0627 Operation enabled"
  std::uint16_t fault_code = 0;
  std::string fault_text;  // e.g. "0x2310 Continuous over-current"
  double commanded_position_m = 0, commanded_velocity_m_s = 0;
  double actual_position_m = 0, actual_velocity_m_s = 0;
  double tracking_error_m = 0;  // actual - commanded
  int missed_replies = 0;       // consecutive cycles without a reply
  std::uint64_t setpoint_writes = 0;
  // The rope angle from the vertical its swing sensor read last [deg]; none without a sensor
  // (or before its first reading).
  std::optional<double> theta_meas_deg;
  std::optional<double> ramp_time_s;  // the converter's ramp as it reports it (ramp_time register)
  ProfileId profile = ProfileId::Cia402Csp;
  // A speed drive's last speed reference (shaped speed, lead and trim), as written.
  std::optional<double> speed_reference_m_s;
  // Its readings over the last kSwingWindow_s: what check_live measures the swing from.
  std::optional<SwingWindow> swing;
  // This crane's hook load its hook_load register read last [N]; none without one configured.
  std::optional<double> hook_load_n;
  // This crane's rope length its rope_length_sensor read last [m]; none without one.
  std::optional<double> rope_length_m;
  // Where this trolley's setpoint comes to rest [m] while jogging or decelerating (the shaped
  // stop's end, or a jog's should its command go to 0 now): exact for the ramp and shaper. A
  // hoist's in a jog likewise, as its position (rope through the mapping).
  std::optional<double> predicted_rest_m;
};

struct Snapshot {
  ControllerState state = ControllerState::Disconnected;
  std::array<DriveSnapshot, 2> drives;  // the trolleys
  // With hoist drives (the drives file's "role": "hoist"): crane 1's, crane 2's; else empty.
  // Their rope_length_m is their crane's rope (direction x position + offset).
  std::vector<DriveSnapshot> hoists;
  double plan_time_s = 0;  // time into the running plan
  double plan_duration_s = 0;
  double spacing_error_m = 0;       // (x2 - x1) - (x2_cmd - x1_cmd), actual
  double max_tracking_error_m = 0;  // over the current/last move, both drives
  double max_spacing_error_m = 0;
  std::uint64_t cycles = 0;  // since the move started
  std::uint64_t late_cycles = 0;
  StopReason stop_reason = StopReason::None;
  std::string stop_message;  // full sentence naming drive, value and limit
  Text stop_text{};          // the same, structured (stop_message == stop_text.str())
  // A stop latches until a fault reset confirmed by both drives' status words; the latch
  // survives disconnect/connect. estop_latched: the latched stop was an E-STOP.
  bool stop_latched = false;
  bool estop_latched = false;
  // Tracking and spacing errors mean something only against our own setpoints: false until
  // armed (the GUI shows "—"), true while armed, running and stopping after a move.
  bool tracking_valid = false;
  // Empty when arm() would be accepted now; else why not, e.g. "trolley 1: quick stop active
  // (a stop not yet reset)", "trolley 2 is enabled by another master".
  std::string not_ready_to_arm;
  Text not_ready_text{};                      // the same, structured
  double jog_command = 0;                     // the operator's jog command in effect, -1..1
  std::array<double, 2> hoist_jog_command{};  // per crane's hoist, -1..1, + raises the hook
  bool jog_at_travel_limit = false;  // the jog is held back to stop inside the travel limits
                                     // (a trolley's, or a hoist's rope range)
  double cycle_lateness_ms = 0;      // how late the latest cycle woke up against its schedule
  std::uint64_t total_cycles = 0;    // since connect, idle polling included
};
// What a snapshot says of the positions and the swing (check_live's input).
LiveState live_state(const Snapshot& s);

enum class EventKind { Info, Warning, Fault, Stop, StateChange, MoveCompleted };
struct Event {
  double time_s = 0;  // seconds since the controller was created
  EventKind kind = EventKind::Info;
  int drive = -1;  // 0, 1, or -1 for both / the controller
  std::string message;
  Text text{};  // the same sentence, structured (message == text.str())
};
// An event whose message is `text` in English.
Event make_event(double time_s, EventKind kind, int drive, Text text);
const char* to_string(EventKind k);  // "info", "warning", "fault", "stop", "state", "completed"

struct CommandResult {
  bool ok = false;
  std::string message;  // why not, when !ok
  std::vector<Violation> violations;
  Text text{};  // message, structured
};

struct RunSummary {
  bool completed = false;
  StopReason stop_reason = StopReason::None;
  std::string stop_message;
  Text stop_text{};  // stop_message, structured
  double max_tracking_error_m = 0;
  double max_spacing_error_m = 0;
  std::uint64_t cycles = 0;
  std::uint64_t late_cycles = 0;
  std::vector<Violation> violations;  // when start() refused the plan
  std::string log_path;
  // Measured by the swing sensors (none without readings), the larger of the two ropes:
  // max |theta - theta at the start| over the run, and half the peak-to-peak since the trolleys
  // last moved, observed over residual_window_s (an amplitude once that spans a period).
  std::optional<double> max_swing_deg, residual_swing_deg;
  double residual_window_s = 0;
  double duration_s = 0;  // from the run's first cycle to its end (a jog's hold included)
  double travel_m = 0;    // trolley 1's actual end position minus its actual start position
  // The run's result from the readings the controller recorded (measure_run: trolley 1's swing
  // sensor, both hook loads, the trolleys' motion end), the residual fitted over the plan's
  // hold (a jog's: every reading at rest); none for a refused run. What the plan predicts is
  // the caller's to compute (predict_plan_result: a simulation, never on the controller's cycle).
  std::optional<RunResult> measured;
};

// A jog session, fixed by its first jog() from Armed.
struct JogOptions {
  // After the trolleys come to rest the run stays open this long (still Armed, logged every
  // cycle, the swing recorded) before it completes, so the swing a jog leaves is measured; a
  // jog() meanwhile continues the same run. 0: the run completes at rest.
  double hold_s = 0;
};

// Everything the controller tells: called on the controller thread holding only the observer
// lock (set_observer waits on it; the snapshot and command paths are free, so they may be used
// from inside). Keep it short, never block and never wait on a future of the same controller
// or on a thread that may be in set_observer. The studio's adapter (widgets/src/drive_adapter.cpp)
// only files each call in a mutex-guarded inbox and posts one queued call to the GUI thread,
// which takes everything filed since.
class ControllerObserver {
 public:
  virtual ~ControllerObserver() = default;
  virtual void on_event(const Event&) {}
  // Every cycle (idle polling included) and on each state change.
  virtual void on_snapshot(const Snapshot&) {}
  // The outcome of connect/disconnect/arm/disarm/fault_reset, also when refused at once.
  virtual void on_command_done(Command, const CommandResult&) {}
  // start()'s outcome: completed, stopped or refused.
  virtual void on_run_done(const RunSummary&) {}
};

struct ControllerOptions {
  // Run log CSV (empty = none); rewritten by each start(), which is refused when the log cannot
  // be opened (see RunLog::open). A write error during the move stops both (log_failed).
  std::string log_path;
  // Files the run log must never overwrite (the config and drives files of this run).
  std::vector<std::string> protected_paths;
  // Builds the drives; default: DriveFactory (sim / Modbus TCP / Modbus RTU per config). Tests
  // pass their own to hold on to simulated drive models. Called on the controller thread.
  std::function<std::shared_ptr<TrolleyDrive>(int index, const DriveConfig&,
                                              boost::asio::io_context&)>
      make_drive;
  // The crane behind drives on transport "sim" (the truth their swing sensors measure); none:
  // the paper's crane. `dualcrane run` hands its config's crane.
  std::optional<SimPlant> sim_plant;
  // SCHED_FIFO priority (1..99) for the controller thread, so compilers and GUIs on the same
  // machine cannot delay a cycle; 0 = normal scheduling. Needs CAP_SYS_NICE; when refused the
  // controller runs normally and says so in a warning event.
  int realtime_priority = 0;
  // The impulses that shape jogs and the operator's Stop (see set_shaper); none: unshaped.
  std::optional<Shaper> shaper;
  // The crane the drives move (see set_shaper): the swing limit's reference while jogging,
  // and with crane.rated_loads the hook-load limit on jogs' and shaped stops' acceleration.
  std::optional<CraneParams> crane;
};

class DualDriveController {
 public:
  // Throws InputError when cfg fails validate(DrivesConfig) (cross_check included).
  explicit DualDriveController(DrivesConfig cfg, ControllerOptions opt = {});
  ~DualDriveController();  // quick-stops both if moving, closes links, joins the thread
  DualDriveController(const DualDriveController&) = delete;
  DualDriveController& operator=(const DualDriveController&) = delete;

  const DrivesConfig& config() const;

  // Every command returns at once; the future is ready when the command has finished (or was
  // refused, with the reason in words: the same words as allowed()). Outcomes also reach the
  // observer. Progress is visible through events and snapshots.
  //
  // connect(): opens both links (also the explicit reconnect after a link loss; nothing
  // reconnects by itself). From then on both drives are polled every cycle. A latched stop
  // survives disconnect/connect, and a drive found in fault or quick stop active on connect
  // latches one: the state after connecting is then Stopped. stop()/estop() cancel a connect
  // in progress at once (links closed, future ready).
  std::future<CommandResult> connect();
  std::future<CommandResult> disconnect();  // refused while armed or moving
  // Only from Connected, with no stop latched and both drives disabled, at standstill and
  // answering: writes each drive's communication-loss watchdog, then walks both through the
  // CiA 402 enable sequence one step per cycle, holding the position they stand at. Both, or
  // neither: when one fails the other is disabled again before the future is ready. A stop
  // during arming sends no further enable step (quick stop of both instead).
  std::future<CommandResult> arm();
  // Armed only: both back to ready to switch on (shutdown, no quick stop), confirmed by both
  // status words.
  std::future<CommandResult> disarm();
  // The one check every motion passes (motion_plan.hpp admit: the drives' limits, the
  // predicted hook loads and slack rope), computed in the caller's thread (a simulation).
  CheckedPlan admit(const MotionPlan& plan) const;
  // A checked plan's violations plus what the drives say now (check_live: where the trolleys
  // stand, the swing the load has) when connected; sends nothing. Thread-safe.
  std::vector<Violation> check_plan(const CheckedPlan& plan) const;
  std::vector<Violation> check_plan(const MotionPlan& plan) const;  // admit() first
  // Refuses (future ready at once, RunSummary::violations and stop_message filled, nothing
  // written) unless the plan passes the controller's start verdict (the plan's own, check_live,
  // the state), the controller is armed and the run log opens. Otherwise the move begins on
  // the next cycle and the future is ready when it has completed (the controller then stays
  // Armed, holding the end positions) or was stopped (Stopped).
  std::future<RunSummary> start(CheckedPlan plan);
  std::future<RunSummary> start(const MotionPlan& plan);  // admit() first, in this thread
  // Quick stop of both trolleys, whatever the state. Any stop of armed, arming or moving
  // drives latches (state Stopped until fault_reset()); estop() latches in every state, also
  // when nothing is connected (the latch then holds for the next connect). Both cancel a
  // connect or an arm in progress at once.
  // Operator stop: while a move or a jog is on, a shaped deceleration of both to rest within
  // their limits, then a quick stop at rest that latches; otherwise as estop().
  // `reason` is a plain string or one of the table's sentences (texts::kStopButton, ...).
  void stop(const Text& reason = texts::kOperatorStop);
  void estop(const Text& reason = texts::kEmergencyStop);
  // The operator's jog command, -1..1 of the jog speed (the lower drive's
  // limits.jog_speed_m_s): from Armed it starts a jog of both trolleys together (spacing kept),
  // ramp-limited to the lower acceleration limit and shaped with set_shaper()'s impulses; 0
  // brings them to a shaped stop and back to Armed. A non-zero command must be repeated within
  // jog_heartbeat_ms, or the jog comes to a shaped stop (jog_timeout). Refused (an event) unless
  // allowed(Command::Jog). `opt` counts when the call starts a jog run. The run's outcome
  // reaches the observer's on_run_done.
  void jog(double command, const JogOptions& opt = {});
  // The same, with the run's outcome as a future (for a scripted jog): ready when the run this
  // call starts (or continues) ends, or at once when refused.
  std::future<RunSummary> start_jog(double command, const JogOptions& opt = {});
  // The operator's hoist jog (with hoist drives): per crane, -1..1 of its hoist's jog speed
  // (limits.jog_speed_m_s; both on one command: the lower one's), + raising the hook. In the
  // same jog session as jog() (either may start it), with the same heartbeat (each repeats its
  // own command), stops and supervision; ramp-limited to each hoist's acceleration limit
  // (both together: the lower), held back where a rope could not come to rest inside its
  // hoist's travel limits, and shaped with set_shaper()'s impulses while the ropes change
  // unequally. Refused (an event) without hoist drives, and as jog() is.
  void jog_hoists(std::array<double, 2> command, const JogOptions& opt = {});
  // The same, with the run's outcome as a future (a scripted hoist jog, as start_jog()).
  std::future<RunSummary> start_jog_hoists(std::array<double, 2> command,
                                           const JogOptions& opt = {});
  // The impulses that shape jogs and operator stops (the crane config's designed shaper);
  // default unshaped (a plain ramp stop). Takes effect from the next jog or stop. With `crane`
  // (the config's, at the spacing the trolleys keep), the swing limit measures a jog's swing
  // from its rest angle, and when it has rated loads jog_load_limit() holds the acceleration of
  // jogs and shaped stops so neither crane's predicted hook load exceeds its limit (jogs are
  // refused, with the crane and loads, when even the payload at rest exceeds one). That
  // prediction (some full simulations) runs here, in the caller's thread, not in a cycle.
  void set_shaper(const Shaper& s, const std::optional<CraneParams>& crane = {});
  // The same with the jog limit computed by the caller (jog_load_limit_for, off a GUI thread):
  // cheap, for a console whose thread must not stall.
  void set_shaper(const Shaper& s, const CraneParams& crane, const JogLoadLimit& limit);
  // How many times set_shaper() computed that limit: it keeps the last one and computes again
  // only for another shaper or crane (for tests and diagnostics).
  std::size_t jog_limit_computations() const;
  // Both drives through 0x00, 0x80 (rising edge), 0x00, one step per cycle; the latch clears
  // only when both drives' status words then show neither fault nor quick stop active nor
  // operation enabled. Needs both links up; refused while armed or moving.
  std::future<CommandResult> fault_reset();

  Snapshot snapshot() const;
  // The one push channel: set_observer(nullptr) returns only once no callback is running, so
  // an observer can be destroyed right after; the destructor detaches it before shutting down
  // and never calls it.
  void set_observer(std::shared_ptr<ControllerObserver> obs);
  // The whole session's event log so far (the last 10000; tests read it, the consoles take
  // events from the observer).
  std::vector<Event> event_log() const;

  struct Impl;

 private:
  std::shared_ptr<Impl> impl_;
};

// The jog limit set_shaper() computes for `crane` and `s` on the drives `cfg` (some full
// simulations of the payload): for a caller that computes it in a thread of its own.
JogLoadLimit jog_load_limit_for(const DrivesConfig& cfg, const Shaper& s, const CraneParams& crane);

}  // namespace dualcrane::drivers
