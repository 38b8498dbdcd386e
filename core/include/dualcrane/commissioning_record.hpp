// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "dualcrane/config.hpp"
#include "dualcrane/identify.hpp"
#include "dualcrane/setting_changes.hpp"
#include "dualcrane/shaper_ranking.hpp"

// The commissioning record (issue 24): what `dualcrane calibrate` did to a crane, dated and
// signed off. Who made it from what, the test move, the swing fitted to the free swing after it
// (with the samples the fit plot draws), every shaper ranked on the identified plant, the
// recommendation, what the calibrated config changed, when the verification moves ran the
// measured residual swing of the same move with the old config and with the new one, and the
// limits and ratings changed in commissioning mode (old, new, when). The
// JSON file is the record; the PDF (widgets/liftplan) and the lift plan's section print it.
namespace dualcrane {

inline constexpr const char* kCommissioningRecordFormat = "dualcrane-commissioning-record";
inline constexpr int kCommissioningRecordVersion = 1;
// The fit plot's samples: at most this many (the record's rows are thinned evenly).
inline constexpr std::size_t kMaxRecordPlotSamples = 600;

struct RecordFile {
  std::string name;    // the file name, without its directory
  std::string sha256;  // 64 lower-case hex digits of its bytes
};

struct RecordIdentity {
  std::string date;  // YYYY-MM-DD, UTC
  std::string time;  // HH:MM:SS UTC
  std::string software_version, git_commit;
  RecordFile config, drives;
  std::string crane_name;  // "" when not given
};

struct RecordTestMove {
  double distance_m = 0;  // signed
  double max_velocity_m_s = 0, max_acceleration_m_s2 = 0;
  double record_s = 0;  // free swing recorded after the move
  std::string log;      // the run log the fit was made from
};

// What identify_swing found, and the rope length that explains the natural period.
struct RecordFit {
  double period_s = 0, period_sigma_s = 0;  // damped period and its standard error
  double natural_period_s = 0;
  double damping = 0, damping_sigma = 0;
  double rope_length_m = 0, rope_length_sigma_m = 0;
  double config_rope_length_m = 0;  // what the config said
  double amplitude_deg = 0, fit_rms_deg = 0;
  double window_start_s = 0, window_end_s = 0;
  std::size_t samples = 0;
  // The fit plot: the measured swing and the fitted one at the same instants (log time).
  std::vector<double> t_s, measured_deg, fitted_deg;
};

struct RecordShaperRow {
  std::string type;  // the shaper registry's key
  bool ok = false;
  std::string error;
  double residual_deg = 0, worst_residual_deg = 0, delay_s = 0;
};

struct RecordRanking {
  double period_s = 0, period_lo_s = 0, period_hi_s = 0;
  double threshold_deg = 0;
  std::vector<RecordShaperRow> shapers;
  std::string recommended;  // "" when none
  bool within_threshold = false;
  std::string recommendation;
};

// One value the calibrated config changed: a number in `unit`, or a text (shaper.type).
struct AppliedChange {
  std::string field;  // the config's dotted path: "design.rope_length", "shaper.type"
  std::string unit;
  std::optional<double> old_number, new_number;
  std::string old_text, new_text;  // for a text field
};

// One verification move as its run measured it (the figures of its run log's summary).
struct VerificationRun {
  std::string shaper;  // the shaper it ran with
  std::optional<double> residual_deg;
  double residual_sigma_deg = 0;
  std::optional<double> peak_swing_deg;
  std::string log;
};

struct RecordVerification {
  double distance_m = 0;  // the config's move, signed as it ran
  double hold_s = 0;
  VerificationRun before, after;  // the old config, the calibrated one
};

struct CommissioningRecord {
  RecordIdentity identity;
  RecordTestMove test_move;
  RecordFit fit;
  RecordRanking ranking;
  std::vector<AppliedChange> applied;
  std::string written;  // the calibrated config's file ("" when not written)
  std::optional<RecordVerification> verification;
  // The limits and ratings changed in the studio's commissioning mode, in the order made
  // (setting_changes.hpp); JSON "settings_changed", absent in records made without one.
  std::vector<SettingChange> settings_changed;
};

// The fit as the record keeps it: the identification, the rope length for its natural period
// (and that length's standard error from the period's), and the plot's samples from `rec`.
RecordFit record_fit(const SwingIdentification& id, const RunRecord& rec,
                     const CraneParams& config_crane);
RecordRanking record_ranking(const ShaperRanking& r);
// Every value `calibrated` has other than `old` among the design (each crane parameter, the
// design being the plant where there is none), shaper.type and shaper.damping.
std::vector<AppliedChange> applied_changes(const Config& old, const Config& calibrated);
// "2026-12-24" and "09:47:20 UTC" of now.
void stamp_now(RecordIdentity& id);

// Every problem of a record (finite figures, sigmas >= 0, a known shaper type, a SHA-256 of 64
// hex digits, the plot's three series of one length, ...), all at once; empty = valid.
std::vector<ValidationIssue> validate(const CommissioningRecord& r);
// Pretty JSON; parse_commissioning_record reads it back equal.
std::string to_json_text(const CommissioningRecord& r);
// Throws InputError naming the field (value and range where it is one) for malformed JSON, a
// missing or wrong-typed field, another format or version, and any issue of validate().
CommissioningRecord parse_commissioning_record(const std::string& text,
                                               const std::string& source = "record");
// read_regular_file (a regular file of at most 16 MiB) then parse. InputError(field).
CommissioningRecord read_commissioning_record(const std::string& path,
                                              const std::string& field = "--record");
// Writes to_json_text atomically (write_file_atomically), never over o.inputs.
void save_commissioning_record(const std::string& path, const CommissioningRecord& r,
                               const OutputFile& o);

}  // namespace dualcrane
