# SPDX-License-Identifier: GPL-3.0-or-later
# Boost.Asio drive layer: no Qt.
file(GLOB DUALCRANE_DRIVERS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(dualcrane_drivers STATIC ${DUALCRANE_DRIVERS_SOURCES})
add_library(dualcrane::drivers ALIAS dualcrane_drivers)
target_include_directories(dualcrane_drivers PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dualcrane_drivers PUBLIC dualcrane_core Boost::boost Boost::system
                                        Threads::Threads PRIVATE nlohmann_json::nlohmann_json)
set_target_properties(dualcrane_drivers PROPERTIES POSITION_INDEPENDENT_CODE ON)
dualcrane_warnings(dualcrane_drivers)
