# SPDX-License-Identifier: GPL-3.0-or-later
# One executable per test_*.cpp, so every GUI engineer's tests join without editing this file.
# Qt Test files use QTEST_MAIN; a file that includes gtest gets GoogleTest (and must create
# its own QApplication in main()).
file(GLOB WIDGET_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(src ${WIDGET_TESTS})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  set_target_properties(${name} PROPERTIES AUTOMOC ON)
  target_link_libraries(${name} PRIVATE dualcrane_widgets Qt6::Test)
  file(READ ${src} _body)
  if(_body MATCHES "gtest/gtest\\.h")
    target_link_libraries(${name} PRIVATE GTest::gtest)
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

# The screenshot and language tests run the real program and its compiled catalogues.
if(TARGET dualcrane-studio)
  foreach(name test_screenshot test_mainwindow_language test_catalogue test_small_screen
               test_studio_details)
    if(TARGET ${name})
      add_dependencies(${name} dualcrane-studio)
    endif()
  endforeach()
endif()
