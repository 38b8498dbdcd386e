# SPDX-License-Identifier: GPL-3.0-or-later
# Pure C++20 + Eigen: no Qt, no I/O beyond config files.
file(GLOB DUALCRANE_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(dualcrane_core STATIC ${DUALCRANE_CORE_SOURCES})
add_library(dualcrane::core ALIAS dualcrane_core)
target_include_directories(dualcrane_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# Eigen is an implementation detail (no public header includes it): PRIVATE. nlohmann_json is
# PUBLIC because json_document.hpp (the one JSON reader, shared with the drives file) returns
# its tree.
target_link_libraries(dualcrane_core PUBLIC Threads::Threads nlohmann_json::nlohmann_json
                                     PRIVATE Eigen3::Eigen)
set_target_properties(dualcrane_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
dualcrane_warnings(dualcrane_core)
