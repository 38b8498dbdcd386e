# SPDX-License-Identifier: GPL-3.0-or-later
# One executable per test_*.cpp, so every GUI engineer's tests join without editing this file.
# Every widget test is a Qt Test (QTEST_MAIN, or its own main() calling QTest::qExec when the
# screen must exist before the application): one framework, linked here, not guessed from the
# source.
# Qt's and QCustomPlot's headers, parsed once for all of them: one precompiled header, built
# with the first test and reused by the others (their compile flags are the same), takes about a
# third off each suite's compile.
file(GLOB WIDGET_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
set(_pch_owner "")
foreach(src ${WIDGET_TESTS})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  # One source each: a unity build would gain nothing, and GCC's -Wsubobject-linkage refuses a
  # QObject test class using types of the file's anonymous namespace once the file is included.
  set_target_properties(${name} PROPERTIES AUTOMOC ON UNITY_BUILD OFF)
  target_link_libraries(${name} PRIVATE dualcrane_widgets Qt6::Test)
  if(_pch_owner STREQUAL "")
    target_precompile_headers(${name} PRIVATE <QtWidgets> <QtTest> <qcustomplot.h>)
    set(_pch_owner ${name})
  else()
    target_precompile_headers(${name} REUSE_FROM ${_pch_owner})
  endif()
  target_compile_definitions(${name} PRIVATE
    DUALCRANE_PRESETS_DIR="${PROJECT_SOURCE_DIR}/resources/presets"
    DUALCRANE_I18N_DIR="${PROJECT_BINARY_DIR}/app/studio"
    $<$<TARGET_EXISTS:dualcrane-studio>:DUALCRANE_STUDIO_EXE="$<TARGET_FILE:dualcrane-studio>">)
  dualcrane_warnings(${name})
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES
    ENVIRONMENT "QT_QPA_PLATFORM=offscreen"
    LABELS widgets TIMEOUT 300)
endforeach()
# The suites of a minute or more start first (a fresh build has no timings for ctest to order
# by), so that none of them ends the run alone.
foreach(name test_calibrate_page test_jog_console test_small_screen test_drive_operation
             test_next_motion)
  if(TEST ${name})
    set_tests_properties(${name} PROPERTIES COST 100)
  endif()
endforeach()

# The screenshot and language tests run the real program and its compiled catalogues.
if(TARGET dualcrane-studio)
  foreach(name test_screenshot test_mainwindow_language test_catalogue test_small_screen
               test_studio_details test_ui_language test_driver_texts test_move_result)
    if(TARGET ${name})
      add_dependencies(${name} dualcrane-studio)
    endif()
  endforeach()
endif()
