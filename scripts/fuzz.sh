#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Builds the libFuzzer harnesses (fuzz/, clang-14, ASan + UBSan) and runs each for a bounded
# time from its seed corpus in fuzz/corpus/<name>/. CI (.ci/run) runs this after
# scripts/test.sh with the default 60 s each and the fixed libFuzzer seed 1, so a CI run explores
# the same inputs as the last one did (as far as the machine's speed takes it); by hand, vary it.
#   bash scripts/fuzz.sh                          # modbus, config, drives_config, 60 s each
#   FUZZ_SECONDS=3600 FUZZ_SEED=0 bash scripts/fuzz.sh modbus # one harness, longer, random seed
# New inputs go to build/fuzz/corpus/<name>/ (kept between runs, so a long run picks up where the
# last stopped), crashes to build/fuzz/artifacts/. A crash found becomes a regression test in
# the normal suites and its input a file in fuzz/corpus/<name>/.
set -euo pipefail
cd "$(dirname "$0")/.."
log_prefix=fuzz
source scripts/lib.sh
seconds="${FUZZ_SECONDS:-60}"
seed="${FUZZ_SEED:-1}" # 0: libFuzzer picks one
names=("${@:-modbus config drives_config}")
read -r -a names <<<"${names[*]}"

# The one compiler with libFuzzer in Debian 12; the runtime is a separate package.
install_missing clang-14 libclang-rt-14-dev

targets=()
for n in "${names[@]}"; do
  [ -d "fuzz/corpus/$n" ] || {
    echo "fuzz.sh: no harness '$n' (allowed: modbus, config, drives_config)" >&2
    exit 2
  }
  targets+=("fuzz_$n")
done
stage "configure" cmake --preset fuzz
stage "build" cmake --build --preset fuzz -j "$(nproc)" --target "${targets[@]}"

export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_stack_use_after_return=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
mkdir -p build/fuzz/artifacts build/fuzz/logs

# One harness: -timeout, one input taking this long, is a hang worth reporting; -rss_limit_mb
# likewise for memory. The writable corpus comes first; the committed seeds are only read. Its
# output goes to build/fuzz/logs/<name>.txt, printed when it is done.
fuzz_one() {
  local n="$1" t0="$SECONDS" rc=0
  mkdir -p "build/fuzz/corpus/$n"
  "build/fuzz/fuzz/fuzz_$n" -max_total_time="$seconds" -seed="$seed" \
    -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix="build/fuzz/artifacts/$n-" "build/fuzz/corpus/$n" "fuzz/corpus/$n" \
    >"build/fuzz/logs/$n.txt" 2>&1 || rc=$?
  cat "build/fuzz/logs/$n.txt" >&2
  echo "fuzz: $n (${seconds} s) took $((SECONDS - t0)) s$([ "$rc" -eq 0 ] || echo ", FAILED (exit $rc)")" >&2
  return "$rc"
}

# As many harnesses at once as there are cores (each is one process on one core): each still
# runs its full time, the stage takes a third less on 2 cores.
jobs="$(nproc)"
failed=()
pids=()
run_names=()
for n in "${names[@]}"; do
  while (($(jobs -rp | wc -l) >= jobs)); do wait -n || true; done
  fuzz_one "$n" &
  pids+=("$!")
  run_names+=("$n")
done
for i in "${!pids[@]}"; do
  wait "${pids[$i]}" || failed+=("${run_names[$i]}")
done
if ((${#failed[@]})); then
  echo "fuzz: ${failed[*]} found a failing input (build/fuzz/artifacts/)" >&2
  exit 1
fi
