#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The headless suites (core, drivers, CLI) under AddressSanitizer + UndefinedBehaviorSanitizer,
# then the drivers suites under ThreadSanitizer. CI (.ci/run) runs this after the tests and
# fuzzing. Any sanitizer report fails the run:
# UBSan is built with -fno-sanitize-recover, ASan and TSan stop at the first report
# (halt_on_error), and every report, also one from a child process a test starts (the CLI,
# drivesim) whose exit status the test does not look at, is written under
# build/<stage>/sanitizer-reports/, which must stay empty.
#   bash scripts/sanitize.sh          # both
#   bash scripts/sanitize.sh asan     # or: tsan
set -euo pipefail
cd "$(dirname "$0")/.."
log_prefix=sanitize
source scripts/lib.sh
jobs="$(nproc)"
stages=("${@:-asan tsan}")
read -r -a stages <<<"${stages[*]}"

# ccache when installed (a CI re-run then rebuilds little), never required; the launcher only
# takes effect when a build directory is configured for the first time.
if [ -z "${CMAKE_CXX_COMPILER_LAUNCHER:-}" ] && command -v ccache >/dev/null; then
  export CMAKE_CXX_COMPILER_LAUNCHER=ccache
fi

# Tests that cannot work under a sanitizer, and why (exclude as few as possible):
# - ServerLimits.DrivesimServesAgainAfterIdleConnectionsExhaustedItsDescriptors uses up the
#   simulator's file descriptors on purpose. UBSan's vptr check reads the vtable only after
#   probing that memory through a new pipe (sanitizer_common's IsAccessibleMemoryRange), which
#   fails with EMFILE then, so every virtual call (boost::system::error_category's, as the
#   simulator logs the failed accept) is reported as "invalid vptr, memory cannot be printed".
#   The test runs in the normal suites and under TSan.
# - Calibrate.IdentifiesTheRealCraneAndItsShaperLeavesFarLessSwing is two minutes of wall clock
#   (three real runs and a 30 s record) for an outcome the normal suites check; under ASan its
#   parts run in the other calibrate tests (the run, the record, the replay, the refusals) and
#   identification and ranking in the core suites.
# - Commissioning.VerifiedCalibrationRecordsTheRealRopeAndTheMeasuredBeforeAndAfter likewise (a
#   calibration, up to four settles and two held moves: 100 s of wall clock); the record's
#   building, reading and refusals run under ASan in test_core, its refusals here.
# - CalibrateLag.ConfirmsARightDrivesFile is CalibrateLag.IdentifiesTheConvertersLag... again
#   (the same two test moves and identification, 33 s of wall clock) with other numbers in the
#   file; JogCli.ShapedJogOnTheSimulatorLeavesLessSwingThanUnshaped is two 9 s jogs whose swing
#   figures the normal suites check, the jog CLI's code running under ASan in JogCli's others.
asan_exclude='^ServerLimits\.DrivesimServesAgainAfterIdleConnectionsExhaustedItsDescriptors$|^Calibrate\.IdentifiesTheRealCraneAndItsShaperLeavesFarLessSwing$|^Commissioning\.VerifiedCalibrationRecordsTheRealRopeAndTheMeasuredBeforeAndAfter$|^CalibrateLag\.ConfirmsARightDrivesFile$|^JogCli\.ShapedJogOnTheSimulatorLeavesLessSwingThanUnshaped$'
# TSan's work is the controller's threads (cycle, link I/O, observer) and the CLI's signal
# watcher. The first are in-process in the drivers suites (test_drivers, _e2e, _libmodbus); the
# CLI end-to-end suites drive the same controller from another process, for outcomes that ASan
# and the normal run already check, at a minute of wall clock apiece. Under TSan only the CLI
# tests that deliver signals run (Signals/..., RunCli.Sigint..., RunCli.CtrlC...): everything in
# Calibrate, CalibrateCli, Commissioning, GateCli, JogCli, SettleCli, Drivesim, and RunCli but
# those, is left out (ERE has no negative lookahead, hence the letter classes).
tsan_exclude='^(Calibrate|CalibrateCli|Commissioning|GateCli|JogCli|SettleCli|Drivesim)\.|^RunCli\.([^SC]|S[^i]|Si[^g]|C[^t])'

# Runs ctest for stage $1 (asan or tsan) with the sanitizers logging to files, one per process
# (<tool>.<pid>), instead of stderr; the test presets append these options to their own. The
# suites labelled "realtime" (a controller cycling on the wall clock, whose tracking margins
# assume a CPU of its own) run after the others, one at a time: under a sanitizer two of them
# side by side on 2 cores miss their margins although each passes alone. Fails when ctest fails
# or when any report was written, and prints each report.
run_ctest() {
  local name="$1" reports="$PWD/build/$1/sanitizer-reports" rc=0
  shift
  rm -rf "$reports"
  mkdir -p "$reports"
  local env=()
  case "$name" in
    asan) env=("ASAN_OPTIONS=log_path=$reports/asan" "UBSAN_OPTIONS=log_path=$reports/ubsan") ;;
    tsan) env=("TSAN_OPTIONS=log_path=$reports/tsan") ;;
  esac
  env "${env[@]}" ctest --preset "$name" -j "$jobs" -LE realtime "$@" || rc=$?
  env "${env[@]}" ctest --preset "$name" -j 1 -L realtime "$@" || rc=$?
  local f
  for f in "$reports"/*; do
    [ -e "$f" ] || continue
    echo "sanitize: report in ${f#"$PWD"/}:" >&2
    cat "$f" >&2
    rc=1
  done
  return "$rc"
}

run_asan() {
  stage "asan configure" cmake --preset asan
  stage "asan build" cmake --build --preset asan -j "$jobs"
  # LSan is part of ASan: a leak is a failure too.
  stage "asan tests" run_ctest asan ${asan_exclude:+-E "$asan_exclude"}
}

run_tsan() {
  stage "tsan configure" cmake --preset tsan
  # The CMake options build core, drivers and the CLI together (headless); only the drivers
  # suites TSan runs (tsan_exclude) and what they run (the CLI and drivesim) are built here.
  stage "tsan build" cmake --build --preset tsan -j "$jobs" --target test_drivers \
    test_drivers_e2e test_drivers_libmodbus test_drivers_cli
  stage "tsan tests" run_ctest tsan -L drivers ${tsan_exclude:+-E "$tsan_exclude"}
}

for s in "${stages[@]}"; do
  case "$s" in
    asan) run_asan ;;
    tsan) run_tsan ;;
    *)
      echo "sanitize.sh: unknown stage '$s' (allowed: asan, tsan)" >&2
      exit 2
      ;;
  esac
done
