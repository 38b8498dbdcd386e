# SPDX-License-Identifier: GPL-3.0-or-later
# libFuzzer harnesses (DUALCRANE_FUZZ, clang only). The top CMakeLists compiles every target with
# -fsanitize=fuzzer-no-link, so the libraries under test carry the coverage the fuzzer steers
# by; only the harnesses link libFuzzer's main. Seed corpora: fuzz/corpus/<name>/.
function(dualcrane_fuzzer name)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE ${ARGN})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  dualcrane_warnings(fuzz_${name})
endfunction()

dualcrane_fuzzer(modbus dualcrane_drivers)
dualcrane_fuzzer(config dualcrane_core)
dualcrane_fuzzer(drives_config dualcrane_drivers)
