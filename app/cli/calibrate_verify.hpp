// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "cmd_run_session.hpp"
#include "dualcrane/commissioning_record.hpp"
#include "dualcrane/config.hpp"

// calibrate --verify: the config's own move, shaped, run on the crane once with the old config
// and once with the calibrated one, each from a load brought to rest by a settle move and each
// held still afterwards so its residual swing is measured, as `run --hold` measures it. The
// two measured residuals are the commissioning record's before and after.
namespace dualcrane::cli {

struct VerifyRequest {
  Config old_config, new_config;
  CraneParams identified;  // the plant as calibrated: the settle moves' period
  drivers::DrivesConfig drives;
  std::vector<std::string> inputs;  // never overwritten by a log
  std::string log_before, log_after;
  std::string case_name;  // the config file's name, for the runs' records
  double hold_s = 0;
  bool quiet = false;  // --json: no plan or progress text
};

struct VerifyOutcome {
  int exit_code = kOk;  // a verification move that did not complete: its run's
  std::string failed;   // which step did not complete ("" when all did)
  RecordVerification verification;
  std::optional<RunResult> before, after;
};

// "<stem>-verify-before.csv" (and -after) beside the calibration's log.
std::string verification_log(const std::string& calibration_log, const char* which);

VerifyOutcome run_verification(const VerifyRequest& r);

}  // namespace dualcrane::cli
