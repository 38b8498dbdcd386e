# SPDX-License-Identifier: GPL-3.0-or-later
file(GLOB DUALCRANE_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# lift-plan writes its PDF with QtGui (widgets/liftplan): only in a build with Qt.
if(NOT TARGET dualcrane_liftplan)
  list(FILTER DUALCRANE_CLI_SOURCES EXCLUDE REGEX "cmd_lift_plan\\.cpp$")
endif()
add_executable(dualcrane ${DUALCRANE_CLI_SOURCES})
target_link_libraries(dualcrane PRIVATE dualcrane_core dualcrane_drivers CLI11::CLI11
                                        nlohmann_json::nlohmann_json)
if(TARGET dualcrane_liftplan)
  target_link_libraries(dualcrane PRIVATE dualcrane_liftplan)
  target_compile_definitions(dualcrane PRIVATE DUALCRANE_LIFT_PLAN=1)
  # Qt's keyword macros (emit, signals, slots) stay out of the other commands' batches.
  set_source_files_properties(cmd_lift_plan.cpp calibrate_record_pdf.cpp
                              PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
endif()
target_compile_definitions(dualcrane PRIVATE DUALCRANE_VERSION="${PROJECT_VERSION}")
# The commit the commissioning record names (as the lift plan does), refreshed on every build.
set(DUALCRANE_CLI_COMMIT_HEADER ${CMAKE_CURRENT_BINARY_DIR}/generated/dualcrane_commit.hpp)
add_custom_target(dualcrane_cli_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${DUALCRANE_CLI_COMMIT_HEADER}
          -P ${PROJECT_SOURCE_DIR}/cmake/git_commit.cmake
  BYPRODUCTS ${DUALCRANE_CLI_COMMIT_HEADER}
  COMMENT "Reading the git commit for the commissioning record" VERBATIM)
add_dependencies(dualcrane dualcrane_cli_commit)
dualcrane_warnings(dualcrane)
install(TARGETS dualcrane RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The paper's cases are compiled in, so reproduce-paper runs from any directory and always
# uses exactly the shipped presets.
file(READ ${PROJECT_SOURCE_DIR}/resources/presets/paper-simulation.json DUALCRANE_PRESET_SIMULATION)
file(READ ${PROJECT_SOURCE_DIR}/resources/presets/paper-experiment.json DUALCRANE_PRESET_EXPERIMENT)
configure_file(paper_presets.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/paper_presets.hpp @ONLY)
target_include_directories(dualcrane PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/resources/presets/paper-simulation.json
  ${PROJECT_SOURCE_DIR}/resources/presets/paper-experiment.json)
