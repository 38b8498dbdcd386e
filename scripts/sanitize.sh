#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The headless suites (core, drivers, CLI) under AddressSanitizer + UndefinedBehaviorSanitizer,
# then the drivers suites under ThreadSanitizer. CI (.ci/run) runs this after scripts/test.sh.
# Any sanitizer report fails its test: UBSan is built with -fno-sanitize-recover, ASan and TSan
# stop at the first report (halt_on_error), and ctest fails the run.
#   bash scripts/sanitize.sh          # both
#   bash scripts/sanitize.sh asan     # or: tsan
set -euo pipefail
cd "$(dirname "$0")/.."
jobs="$(nproc)"
stages=("${@:-asan tsan}")
read -r -a stages <<<"${stages[*]}"

# Prints how long each stage took, so the CI budget (90 min on 2 cores) can be checked from
# the log.
stage() {
  local name="$1" t0="$SECONDS"
  shift
  local rc=0
  "$@" || rc=$?
  echo "sanitize: ${name} took $((SECONDS - t0)) s$([ "$rc" -eq 0 ] || echo ", FAILED (exit $rc)")" >&2
  return "$rc"
}

# Tests that cannot work under a sanitizer, and why (exclude as few as possible):
asan_exclude=''
tsan_exclude=''

run_asan() {
  stage "asan configure" cmake --preset asan
  stage "asan build" cmake --build --preset asan -j "$jobs"
  # LSan is part of ASan: a leak is a failure too.
  stage "asan tests" ctest --preset asan -j "$jobs" ${asan_exclude:+-E "$asan_exclude"}
}

run_tsan() {
  stage "tsan configure" cmake --preset tsan
  # The CMake options build core, drivers and the CLI together (headless); only the drivers
  # suites and what they run (the CLI and drivesim for test_drivers_cli) are built here.
  stage "tsan build" cmake --build --preset tsan -j "$jobs" --target test_drivers \
    test_drivers_e2e test_drivers_libmodbus test_drivers_cli
  stage "tsan tests" ctest --preset tsan -j "$jobs" -L drivers ${tsan_exclude:+-E "$tsan_exclude"}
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
