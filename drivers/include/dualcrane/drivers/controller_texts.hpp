// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// The controller's sentences for the operator, structured: a pattern from the one table below
// ("{0}: link lost ({1})") and its arguments. Text::str() renders the English the CLI, the run
// log and the tests read; the studio translates the pattern and each argument instead
// (widgets/src/driver_text.cpp), so no English sentence has to be taken apart again.
//
// Arguments are themselves Texts: a plain string (a drive's configured name, a number already
// formatted with its unit, an OS or Modbus error text, which stays as the layer below gave it),
// a nested sentence (a stop's reason inside "quick stop of both trolleys ({0}): {1}", so the
// whole line can be translated, not just its outer words), or one of the drive layer's
// enumerations (status word, fault code, stop reason, controller state), which the studio
// names in its own words.
#include <cstdint>
#include <string>
#include <vector>

namespace dualcrane::drivers {

enum class StopReason;
enum class ControllerState;

// Every pattern, once: X(identifier, "English with {0}, {1}, ..."). A new sentence is added here
// and used as texts::kIdentifier; the studio's list of translations
// (widgets/src/driver_texts_tr.cpp) is checked against this table by test_driver_texts.
// clang-format off
#define DUALCRANE_DRIVER_TEXTS(X)                                                                \
  /* state changes and links */                                                                 \
  X(kControllerState, "controller {0}")                                                         \
  X(kLinkUp, "{0}: link up")                                                                    \
  X(kLinkLost, "{0}: link lost ({1})")                                                          \
  X(kLinkLostStop, "{0}: link lost: {1}")                                                       \
  X(kWriteFailed, "{0}: write failed: {1}")                                                     \
  X(kRejectedWrite, "{0} rejected a write: {1}")                                                \
  X(kDriveSays, "{0}: {1}")                                                                     \
  X(kNoValidReply, "{0}: no valid reply for {1} cycles (missed_reply_cycles = {2})")            \
  X(kMissedDeadline, "{0} missed its reply deadline ({1}) in {2} consecutive cycles (allowed: "  \
                     "fewer than missed_reply_cycles = {3}); last: {4}")                        \
  X(kAnswersAgain, "{0} answers again")                                                         \
  /* why a drive cannot be armed, and the drives' states */                                     \
  X(kLinkIsDown, "{0}: link is down")                                                           \
  X(kNoFreshReply, "{0}: no fresh reply yet")                                                   \
  X(kEnabledByOther, "{0} is operation enabled by another master")                              \
  X(kReportsResetFirst, "{0} reports {1}: fault reset first")                                   \
  X(kReports, "{0} reports {1}")                                                                \
  X(kReportsNothing, "{0} reports nothing")                                                     \
  X(kReportsFault, "{0} reports {1} ({2})")                                                     \
  X(kReportsNotReset, "{0} reports {1} (a stop not yet reset)")                                 \
  X(kMovingArmAtStandstill, "{0} is moving ({1}); arm only at standstill")                      \
  X(kDisarmOrResetInProgress, "a disarm or fault reset is in progress")                         \
  X(kDisarmInProgress, "a disarm is in progress")                                               \
  /* command outcomes */                                                                        \
  X(kCannotConnect, "cannot connect: {0}")                                                      \
  X(kAlreadyConnected, "already connected")                                                     \
  X(kConnectRunning, "connect already running")                                                 \
  X(kCannotDisconnect, "cannot disconnect: {0}")                                                \
  X(kDisconnected, "disconnected")                                                              \
  X(kArmRunning, "arm already running")                                                         \
  X(kNotReadyToArm, "not ready to arm: {0}")                                                    \
  X(kLatchedBy, "{0} (latched by {1})")                                                         \
  X(kLatchedByBecause, "{0} (latched by {1}: {2})")                                             \
  X(kCannotDisarm, "cannot disarm: {0}")                                                        \
  X(kResetRunning, "reset already running")                                                     \
  X(kCannotReset, "cannot reset: {0}")                                                          \
  X(kResetNeedsBoth, "{0} does not answer; the reset must be confirmed by both drives")        \
  X(kResetWhileEnabled, "{0} is operation enabled (another master may be moving it); nothing "  \
                        "was written, reset once both drives are disabled")                    \
  X(kResetWhileMoving, "{0} is moving ({1}); nothing was written, reset once both stand still") \
  X(kPlanRefused, "plan refused: {0}")                                                          \
  X(kPlanRefusedMore, "plan refused: {0} (and {1} more)")                                       \
  X(kCannotStart, "cannot start: {0}")                                                          \
  X(kMoveRunning, "a move is running")                                                          \
  X(kMoveStarted, "move started: {0}")                                                          \
  X(kCannotJog, "cannot jog: {0}")                                                              \
  X(kRunStillReporting, "a run is still reporting")                                             \
  X(kOtherCallWaits, "another call waits for this run")                                         \
  X(kNothingToJog, "nothing to jog: the command is 0 and the trolleys stand still")             \
  X(kControllerShutDown, "controller shut down")                                                \
  X(kRealtimeRefused, "realtime priority {0} refused ({1}); running with normal scheduling")    \
  /* jog and shaped stop */                                                                     \
  X(kRestBeyondMin, "{0} would come to rest at {1}, beyond drives[{2}].limits.travel_min_m = {3}") \
  X(kRestBeyondMax, "{0} would come to rest at {1}, beyond drives[{2}].limits.travel_max_m = {3}") \
  X(kJogNotANumber, "jog command {0} is not a number in -1..1")                                 \
  X(kJogRefused, "jog refused: {0}")                                                            \
  X(kNoHoistDrives, "no hoist drives to jog: the drives file has no drive with \"role\": "     \
                    "\"hoist\"")                                                               \
  X(kJogStarted, "jog started ({0}, {1} impulses over {2}; at most {3}, {4})")                  \
  X(kNoShapedStop, "no shaped stop: {0}; quick stop of both trolleys instead")                  \
  X(kShapedStop, "shaped stop of both trolleys ({0}): {1}")                                     \
  X(kShapedStopTo, "shaped stop of both trolleys ({0}): {1}; coming to rest at {2}")            \
  X(kNoJogCommand, "no jog command for {0} (jog_heartbeat_ms = {1}): input lost or released")  \
  X(kJogHeldBack, "jog held back to stop inside the travel limits: {0}")                        \
  X(kPositions, "x1 = {0}, x2 = {1}")                                                           \
  X(kAtRestLatched, "both trolleys at rest after the shaped stop ({0}): quick stop, latched")  \
  X(kAtRestLatchedOff1, "both trolleys at rest after the shaped stop ({0}): the converters' "    \
                        "normal stop (OFF1), latched")                                         \
  X(kJogAtRest, "jog at rest, holding at {0}")                                                  \
  X(kHookLoadExcess, "crane {0}: predicted hook load {1} at t = {2} exceeds its limit {3}")     \
  X(kJogLoadHeld, "jog acceleration held to {0} (the drives allow {1}): at {1}, {2}")          \
  X(kNoJogAtRest, "no jog: {0} with the payload hanging still")                                 \
  X(kNoJogEvenAt, "no jog: even at {0}, {1}")                                                   \
  /* stops */                                                                                   \
  X(kRunLog, "run log: {0}")                                                                    \
  X(kRunLogFailed, "run log write failed: {0}")                                                 \
  X(kShapedStopContinues, "shaped stop continues ({0})")                                        \
  X(kQuickStopRepeated, "quick stop of both trolleys repeated ({0}): {1}")                      \
  X(kEStopNothingConnected, "E-STOP latched; nothing connected, nothing sent ({0})")            \
  X(kStopNothingConnected, "stop: nothing connected ({0})")                                     \
  X(kConnectCancelledBy, "connect cancelled ({0}): {1}")                                        \
  X(kConnectCancelled, "connect cancelled: {0}")                                                \
  X(kQuickStop, "quick stop of both trolleys ({0}): {1}")                                       \
  X(kQuickStopNoLink, "quick stop of both trolleys ({0}): {1}; no link is up")                  \
  X(kDisarmInterrupted, "disarm interrupted: {0}")                                              \
  X(kResetInterrupted, "reset interrupted: {0}")                                                \
  X(kArmingInterrupted, "arming interrupted: {0}")                                              \
  X(kStandstillNotConfirmed, "standstill of both trolleys not confirmed within "                \
                             "stop_timeout_ms = {0}")                                           \
  X(kNoStandstillReply, "{0}: standstill not confirmed (no reply); relying on its "             \
                        "communication-loss watchdog")                                          \
  X(kFaultStop, "{0} reports fault {1} (status {2})")                                           \
  X(kLeftOperation, "{0} left operation enabled on its own: status {1}")                        \
  X(kForeignTarget, "{0} holds target {1}, which this controller did not write (nearest of "    \
                    "ours {2} away): another master is writing to it")                         \
  X(kClaimedByOther, "{0} holds target {1}, not the one this controller wrote to claim it: "   \
                     "another master is arming it or holds it; nothing was enabled")           \
  X(kForeignWatchdog, "{0}: its communication-loss timeout reads {1}, this controller wrote {2}: " \
                      "another master changed it")                                             \
  X(kForeignControl, "{0}: its control word reads {1}, this controller wrote {2}: another "     \
                     "master is writing to it")                                                \
  X(kLocalControl, "{0} is under local control (status {1}, its remote bit clear): it "      \
                   "takes no commands from this fieldbus; hand control back at the drive")    \
  X(kCommLossUnread, "{0}: its fieldbus-loss parameters ({1}) could not be read: reconnect; "  \
                     "nothing is armed without them")                                          \
  X(kCommLossAction, "{0}: {1} reads {2}, which does not stop the trolley should this "        \
                     "controller fall silent: set it to {3}")                                  \
  X(kCommLossTime, "{0}: {1} reads {2}, not within 0 < time <= "                               \
                   "drives[{3}].comm_loss_timeout_ms = {4}: set it to at most {4} ms")            \
  X(kTrackingError, "{0}: tracking error {1} (actual {2}, commanded {3}) exceeds "              \
                    "drives[{4}].limits.tracking_error_limit_m = {5}")                          \
  X(kSwingLimit, "{0}: swing {1} (rope at {2}, at rest {3} for x2 - x1 = {4}) exceeds "         \
                 "swing_limit_deg = {5}")                                                       \
  X(kHookOverload, "{0}: measured hook load {1} exceeds its limit {2} (crane.rated_loads.{3} = "  \
                   "{4} x crane.tandem_derating = {5}) by {6}")                                 \
  X(kRopeChanged, "{0}: the rope measures {1}, the move was planned for {2} "                     \
                  "(rope_length_tolerance_m = {3}): a hoist moved during the move")             \
  X(kTiltLimit, "payload tilt {0} at rest on the measured ropes ({1}, {2}; x2 - x1 = {3}) "       \
                "exceeds tilt_limit_deg = {4}")                                                 \
  X(kSpacingError, "spacing error (x2 - x1) - (x2_cmd - x1_cmd) = {0} (x2 - x1 = {1}) exceeds " \
                   "spacing_error_limit_m = {2}")                                               \
  X(kSettleTimeout, "the trolleys did not come to rest at their end positions within "          \
                    "settle_timeout_ms = {0}")                                                  \
  X(kMoveCompleted, "move completed in {0}; max tracking error {1}, max spacing error {2}")      \
  /* the cycle */                                                                               \
  X(kCycleLate, "controller cycle ran {0} late (cycle {1})")                                    \
  X(kNoSetpointAck, "{0}: no setpoint acknowledged for {1}, its watchdog trips at {2}")         \
  X(kBoth, "{0}; {1}")                                                                          \
  /* arm, disarm and fault reset sequences */                                                   \
  X(kArmTimeout, "both drives did not reach operation enabled within arm_timeout_ms = {0}")     \
  X(kReportsWhileArming, "{0} reports {1} while arming")                                        \
  X(kArmedHolding, "both drives operation enabled, holding at {0}")                             \
  X(kArmFailed, "arm failed, both drives disabled again: {0}")                                  \
  X(kDisarmed, "disarmed: both drives ready to switch on")                                      \
  X(kStayedEnabledArm, "after the failed arm ({0}), a drive stayed operation enabled")          \
  X(kStayedEnabledDisarm, "on disarm, a drive stayed operation enabled")                        \
  X(kLinkLostInReset, "{0}: link lost during the reset")                                        \
  X(kStillReports, "{0} still reports {1}")                                                     \
  X(kStillReportsFault, "{0} still reports {1} ({2})")                                          \
  X(kLatchCleared, "stop latch cleared: both drives confirm {0} / {1}")                         \
  X(kResetConfirmed, "fault reset: both drives confirm {0} / {1}")                              \
  X(kResetNotConfirmed, "fault reset not confirmed")                                            \
  X(kResetNotConfirmedBecause, "fault reset not confirmed: {0}")                                \
  X(kStaysLatched, "{0}; the stop stays latched")                                               \
  X(kStopLatched, "stop latched: {0}")                                                          \
  /* the reasons a shell hands stop() and estop() */                                            \
  X(kOperatorStop, "operator stop")                                                             \
  X(kEmergencyStop, "emergency stop")                                                           \
  X(kStopButton, "operator stop (Stop button)")                                                 \
  X(kEStopByOperator, "E-STOP pressed by the operator")                                         \
  X(kCarriedLatch, "a stop latched before the drive settings changed")                          \
  X(kCarriedLatchBecause, "a stop latched before the drive settings changed ({0})")
// clang-format on

// One pattern of the table, by identity (texts::kLinkUp), not by its words.
struct TextPattern {
  const char* english;
};

namespace texts {
#define DUALCRANE_TEXT_CONSTANT(id, english) inline constexpr TextPattern id{english};
DUALCRANE_DRIVER_TEXTS(DUALCRANE_TEXT_CONSTANT)
#undef DUALCRANE_TEXT_CONSTANT
#define DUALCRANE_TEXT_ENTRY(id, english) english,
// The whole table, for the studio's check that each pattern has its translation.
inline constexpr const char* kAll[] = {DUALCRANE_DRIVER_TEXTS(DUALCRANE_TEXT_ENTRY)};
#undef DUALCRANE_TEXT_ENTRY
}  // namespace texts

struct Text {
  enum class Kind {
    Plain,       // `plain` as it is (empty Text: nothing to say)
    Pattern,     // `pattern` with `args` for {0}, {1}, ...
    Drive,       // drive `value` (0, 1), configured name in `plain`
    Status,      // a CiA 402 status word `value`: "0x0627 Operation enabled"
    FaultCode,   // an emergency code `value`: "0x2310 Continuous over-current"
    Reason,      // a StopReason `value`: its identifier, "estop"
    State,       // a ControllerState `value`: its identifier, "armed"
    Permission,  // allowed()'s words in `plain`
  };
  Kind kind = Kind::Plain;
  const char* pattern = nullptr;
  std::string plain;
  int value = 0;
  std::vector<Text> args;

  Text() = default;
  // A literal argument: converting, so call sites read Text(texts::kLinkLost, {name, why}).
  Text(std::string s) : plain(std::move(s)) {}   // NOLINT(google-explicit-constructor)
  Text(const char* s) : plain(s) {}              // NOLINT(google-explicit-constructor)
  Text(TextPattern p, std::vector<Text> a = {})  // NOLINT(google-explicit-constructor)
      : kind(Kind::Pattern), pattern(p.english), args(std::move(a)) {}

  static Text drive(int index, std::string name);
  static Text status(std::uint16_t status_word);
  static Text fault(std::uint16_t code);
  static Text reason(StopReason r);
  static Text state(ControllerState s);
  static Text permission(std::string why);

  bool empty() const { return kind == Kind::Plain && plain.empty(); }
  // The English sentence: the pattern with each {n} replaced by args[n].str().
  std::string str() const;
};

// The placeholders a pattern uses, in order of first appearance: "{0} ({1})" -> {0, 1}.
std::vector<int> placeholders(const std::string& pattern);

}  // namespace dualcrane::drivers
