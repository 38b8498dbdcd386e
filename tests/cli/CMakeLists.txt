# SPDX-License-Identifier: GPL-3.0-or-later
# Black-box tests of the dualcrane executable: exit codes, JSON output, error messages.
file(GLOB TEST_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# lift-plan is built only with Qt (widgets/liftplan).
if(NOT TARGET dualcrane_liftplan)
  list(FILTER TEST_CLI_SOURCES EXCLUDE REGEX "test_cli_lift_plan.*\\.cpp$")
endif()
if(TEST_CLI_SOURCES)
  add_executable(test_cli ${TEST_CLI_SOURCES})
  target_link_libraries(test_cli PRIVATE GTest::gtest GTest::gtest_main nlohmann_json::nlohmann_json)
  target_compile_definitions(test_cli PRIVATE
    DUALCRANE_CLI="$<TARGET_FILE:dualcrane>"
    DUALCRANE_PRESETS_DIR="${PROJECT_SOURCE_DIR}/resources/presets"
    DUALCRANE_CLI_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
  add_dependencies(test_cli dualcrane)
  dualcrane_warnings(test_cli)
  gtest_discover_tests(test_cli DISCOVERY_MODE PRE_TEST PROPERTIES LABELS cli)
endif()
