# SPDX-License-Identifier: GPL-3.0-or-later
add_subdirectory(cli)
add_subdirectory(drivesim)
if(DUALCRANE_BUILD_GUI)
  add_subdirectory(studio)
endif()
