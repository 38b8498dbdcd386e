# SPDX-License-Identifier: GPL-3.0-or-later
# The lift plan's PDF (QPdfWriter, QTextDocument, QPainter): QtGui only, no widgets, so the CLI's
# `dualcrane lift-plan` links it as well as the studio's File > Export lift plan (one code path).
file(GLOB DUALCRANE_LIFTPLAN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/src/*.hpp
     ${CMAKE_CURRENT_SOURCE_DIR}/include/dualcrane/liftplan/*.hpp)
add_library(dualcrane_liftplan STATIC ${DUALCRANE_LIFTPLAN_SOURCES})
add_library(dualcrane::liftplan ALIAS dualcrane_liftplan)
target_include_directories(dualcrane_liftplan PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                              PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(dualcrane_liftplan PUBLIC dualcrane_core dualcrane_drivers Qt6::Gui)
dualcrane_warnings(dualcrane_liftplan)

# The software's identity printed on the plan: the project version and the commit it was built
# from, the latter refreshed on every build (a header rewritten only when the commit changes).
set(DUALCRANE_COMMIT_HEADER ${CMAKE_CURRENT_BINARY_DIR}/generated/dualcrane_commit.hpp)
add_custom_target(dualcrane_liftplan_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${DUALCRANE_COMMIT_HEADER}
          -P ${PROJECT_SOURCE_DIR}/cmake/git_commit.cmake
  BYPRODUCTS ${DUALCRANE_COMMIT_HEADER}
  COMMENT "Reading the git commit for the lift plan" VERBATIM)
add_dependencies(dualcrane_liftplan dualcrane_liftplan_commit)
target_include_directories(dualcrane_liftplan PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_compile_definitions(dualcrane_liftplan PRIVATE DUALCRANE_VERSION="${PROJECT_VERSION}")

# The plan's own catalogues (its texts are in no widget): compiled into the library under
# ":/i18n/liftplan". `cmake --build ... --target update_translations` refreshes them.
qt_add_translations(dualcrane_liftplan
  TS_FILES i18n/dualcrane_liftplan_en.ts i18n/dualcrane_liftplan_zh_CN.ts
  SOURCES ${DUALCRANE_LIFTPLAN_SOURCES}
  RESOURCE_PREFIX "/i18n/liftplan"
  LUPDATE_OPTIONS -no-obsolete -locations none)
