# SPDX-License-Identifier: GPL-3.0-or-later
find_package(GTest REQUIRED)
include(GoogleTest)
# Each suite links only the library it tests.
add_subdirectory(core)
add_subdirectory(core_alloc)
if(TARGET dualcrane_drivers)
  add_subdirectory(drivers)
endif()
add_subdirectory(cli)
if(DUALCRANE_BUILD_GUI)
  add_subdirectory(widgets)
endif()
