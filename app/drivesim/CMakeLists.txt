# SPDX-License-Identifier: GPL-3.0-or-later
# dualcrane-drivesim: two simulated trolley drives behind a Modbus TCP (and optionally RTU) server.
add_executable(dualcrane-drivesim main.cpp fault_flags.cpp plant_flags.cpp)
target_link_libraries(dualcrane-drivesim PRIVATE dualcrane_drivers CLI11::CLI11)
dualcrane_warnings(dualcrane-drivesim)
install(TARGETS dualcrane-drivesim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
