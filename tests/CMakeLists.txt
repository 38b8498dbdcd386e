# SPDX-License-Identifier: GPL-3.0-or-later
find_package(GTest REQUIRED)
# The suites' own code at -O1 in a Release build: the libraries they test keep -O3 (what ships),
# and a test file, mostly gtest macros, compiles in about two thirds of the time (test_run_cli.cpp:
# 14.2 s at -O3, 9.5 s at -O1), which is most of the CI budget's build time.
string(REPLACE "-O3" "-O1" CMAKE_CXX_FLAGS_RELEASE "${CMAKE_CXX_FLAGS_RELEASE}")
include(GoogleTest)
# Each suite links only the library it tests.
add_subdirectory(core)
add_subdirectory(core_alloc)
add_subdirectory(drivers)
add_subdirectory(cli)
if(DUALCRANE_BUILD_GUI)
  add_subdirectory(widgets)
endif()
