# SPDX-License-Identifier: GPL-3.0-or-later
cmake_minimum_required(VERSION 3.25)
project(dualcrane VERSION 0.1.0 DESCRIPTION "Anti-swing input shaping for dual overhead cranes"
        LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()

option(DUALCRANE_WERROR "Treat compiler warnings as errors" OFF)
option(DUALCRANE_BUILD_GUI "Build the Qt 6 studio (widgets/, app/studio)" ON)
option(DUALCRANE_BUILD_TESTS "Build the test suites" ON)
option(DUALCRANE_BUILD_BENCH "Build the Google Benchmark programs" ON)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS system)
find_package(Threads REQUIRED)

# One place for the warning set, so CI's -Werror covers every target alike.
function(dualcrane_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                           -Wno-sign-conversion)
  if(DUALCRANE_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

add_subdirectory(core)
add_subdirectory(drivers)
if(DUALCRANE_BUILD_GUI)
  find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets PrintSupport Network Test LinguistTools)
  find_package(QCustomPlotQt6 REQUIRED)
  add_subdirectory(widgets)
endif()
add_subdirectory(app)

if(DUALCRANE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(DUALCRANE_BUILD_BENCH)
  add_subdirectory(bench)
endif()

include(GNUInstallDirs)
install(FILES README.md LICENSE DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY resources/presets DESTINATION ${CMAKE_INSTALL_DATADIR}/dualcrane)
# The example drives files beside the presets (/usr/share/dualcrane/drives), which
# `dualcrane run --help` and the studio name.
install(DIRECTORY resources/drives DESTINATION ${CMAKE_INSTALL_DATADIR}/dualcrane)

set(CPACK_PACKAGE_NAME dualcrane)
set(CPACK_PACKAGE_CONTACT "dualcrane developers <dualcrane@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_GENERATOR DEB)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# The xcb platform plugin is a separate package; without it the studio can't open a window.
set(CPACK_DEBIAN_PACKAGE_DEPENDS "qt6-qpa-plugins")
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "qt6-translations-l10n, fonts-wqy-microhei")
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
include(CPack)
