# SPDX-License-Identifier: GPL-3.0-or-later
# dualcrane-studio: the Qt 6 operator and tuning application.
add_executable(dualcrane-studio main.cpp)
target_link_libraries(dualcrane-studio PRIVATE dualcrane_widgets)
target_compile_definitions(dualcrane-studio PRIVATE DUALCRANE_VERSION="${PROJECT_VERSION}")
dualcrane_warnings(dualcrane-studio)

set_source_files_properties(resources/icons/dualcrane-studio-256.png
                            PROPERTIES QT_RESOURCE_ALIAS dualcrane-studio.png)
qt_add_resources(dualcrane-studio "studio_icons" PREFIX "/icons"
                 FILES resources/icons/dualcrane-studio-256.png)

# Catalogues for every translatable string of the studio: this program and all of widgets/.
# `cmake --build ... --target update_translations` refreshes the .ts files from the sources;
# the .qm files are compiled on every build and embedded under ":/i18n".
file(GLOB DUALCRANE_TR_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/widgets/src/*.cpp
     ${PROJECT_SOURCE_DIR}/widgets/src/*.hpp
     ${PROJECT_SOURCE_DIR}/widgets/include/dualcrane/widgets/*.hpp)
qt_add_translations(dualcrane-studio
  TS_FILES resources/i18n/dualcrane_en.ts resources/i18n/dualcrane_zh_CN.ts
  SOURCES main.cpp ${DUALCRANE_TR_SOURCES}
  INCLUDE_DIRECTORIES ${PROJECT_SOURCE_DIR}/widgets/include ${PROJECT_SOURCE_DIR}/widgets/src
                      ${PROJECT_SOURCE_DIR}/core/include ${PROJECT_SOURCE_DIR}/drivers/include
  RESOURCE_PREFIX "/i18n"
  LUPDATE_OPTIONS -no-obsolete -locations none)

include(GNUInstallDirs)
install(TARGETS dualcrane-studio RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES dualcrane-studio.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES resources/icons/dualcrane-studio.svg
        DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
foreach(px 48 128 256)
  install(FILES resources/icons/dualcrane-studio-${px}.png
          DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/${px}x${px}/apps
          RENAME dualcrane-studio.png)
endforeach()
