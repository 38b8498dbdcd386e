# SPDX-License-Identifier: GPL-3.0-or-later
# Drive layer: codec and models alone (test_drivers), the controller end to end on simulated
# drives and over loopback Modbus (test_drivers_e2e), and interoperability with libmodbus as an
# independent peer over TCP and over a socat pty pair for RTU (test_drivers_libmodbus).
# Label "drivers_realtime" (one label: gtest_discover_tests cannot pass a list): the suites whose
# controller cycles on the wall clock (the e2e, libmodbus, CLI and calibrate executables), whose
# tracking margins assume a CPU of their own; under a sanitizer scripts/sanitize.sh runs them one
# at a time. `-L drivers` still selects every drivers suite, `-L realtime` these.
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBMODBUS REQUIRED IMPORTED_TARGET libmodbus)

set(_defs DUALCRANE_DRIVES_DIR="${PROJECT_SOURCE_DIR}/resources/drives")

add_executable(test_drivers
  test_cia402.cpp test_codec.cpp test_register_map.cpp test_drives_config.cpp
  test_drives_fields.cpp
  test_drive_model.cpp test_motion_plan.cpp test_motion_target.cpp test_controller_core.cpp
  test_plan_hold.cpp test_simulated_crane.cpp test_jog.cpp test_rope_sensors.cpp test_jog_loads.cpp test_server_limits.cpp
  test_calibration.cpp test_replay_run.cpp test_motion_gate.cpp test_support.cpp
  test_joystick.cpp test_drive_profile.cpp test_speed_drives.cpp test_fieldbus_loss.cpp
  test_two_masters.cpp test_run_result.cpp test_verification.cpp test_hoist_drives.cpp
  test_hoist_jog.cpp
  process.cpp)
target_link_libraries(test_drivers PRIVATE dualcrane_drivers GTest::gtest GTest::gtest_main)
target_compile_definitions(test_drivers PRIVATE ${_defs})
# The server's limits are also tried on the simulator binary, under a low descriptor limit.
if(TARGET dualcrane-drivesim)
  target_compile_definitions(test_drivers PRIVATE
    DUALCRANE_DRIVESIM="$<TARGET_FILE:dualcrane-drivesim>")
  add_dependencies(test_drivers dualcrane-drivesim)
endif()
dualcrane_warnings(test_drivers)
gtest_discover_tests(test_drivers DISCOVERY_MODE PRE_TEST PROPERTIES LABELS drivers TIMEOUT 60)

add_executable(test_drivers_e2e test_controller.cpp test_controller_modbus.cpp test_support.cpp)
target_link_libraries(test_drivers_e2e PRIVATE dualcrane_drivers GTest::gtest GTest::gtest_main)
target_compile_definitions(test_drivers_e2e PRIVATE ${_defs})
dualcrane_warnings(test_drivers_e2e)
gtest_discover_tests(test_drivers_e2e DISCOVERY_MODE PRE_TEST PROPERTIES LABELS drivers_realtime
                     TIMEOUT 60)

add_executable(test_drivers_libmodbus test_libmodbus_tcp.cpp test_libmodbus_rtu.cpp
                                      test_support.cpp)
target_link_libraries(test_drivers_libmodbus PRIVATE dualcrane_drivers PkgConfig::LIBMODBUS
                                                     GTest::gtest GTest::gtest_main)
dualcrane_warnings(test_drivers_libmodbus)
gtest_discover_tests(test_drivers_libmodbus DISCOVERY_MODE PRE_TEST PROPERTIES
                     LABELS drivers_realtime TIMEOUT 60)

# The executables as black boxes (exit codes, JSON summary, fault flags); links no library.
if(TARGET dualcrane AND TARGET dualcrane-drivesim)
  # One such suite: `name` from the sources after `timeout` (seconds per test) and `cost`
  # (ctest's COST: a fresh build has no timings yet, and the suites of a minute or more per
  # test start first, so that they do not end the run alone).
  function(dualcrane_cli_suite name timeout cost)
    add_executable(${name} ${ARGN})
    target_link_libraries(${name} PRIVATE GTest::gtest GTest::gtest_main
                                          nlohmann_json::nlohmann_json)
    target_compile_definitions(${name} PRIVATE ${_defs}
      DUALCRANE_CLI="$<TARGET_FILE:dualcrane>"
      DUALCRANE_DRIVESIM="$<TARGET_FILE:dualcrane-drivesim>"
      DUALCRANE_PRESETS_DIR="${PROJECT_SOURCE_DIR}/resources/presets")
    add_dependencies(${name} dualcrane dualcrane-drivesim)
    dualcrane_warnings(${name})
    gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST PROPERTIES
                         LABELS drivers_realtime TIMEOUT ${timeout} COST ${cost})
  endfunction()
  dualcrane_cli_suite(test_drivers_cli 60 0 test_run_cli.cpp test_jog_cli.cpp test_gate_cli.cpp
                      test_settle_cli.cpp test_profiles_cli.cpp process.cpp)
  # Commissioning end to end (real-time runs of a minute or more each).
  dualcrane_cli_suite(test_drivers_calibrate 400 100 test_calibrate_cli.cpp process.cpp)
  # The commissioning record with its verification moves (one calibration, four motions, in
  # real time: about 100 s); it reads the run logs back with the core.
  dualcrane_cli_suite(test_drivers_commissioning 300 100 test_commissioning_cli.cpp process.cpp)
  target_link_libraries(test_drivers_commissioning PRIVATE dualcrane_core)
  # The converters' lag identified by calibrate (one real-time test move).
  dualcrane_cli_suite(test_drivers_calibrate_lag 200 30 test_calibrate_lag.cpp process.cpp)
endif()
