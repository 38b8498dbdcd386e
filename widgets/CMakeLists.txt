# SPDX-License-Identifier: GPL-3.0-or-later
# Every Qt widget of the studio. Globbed so each GUI engineer's files join the library as they
# land, without editing this file.
# Laid out like core/ and drivers/: the headers other targets include under
# include/dualcrane/widgets/, the sources and the library's own headers under src/.
file(GLOB DUALCRANE_WIDGETS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/src/*.hpp ${CMAKE_CURRENT_SOURCE_DIR}/include/dualcrane/widgets/*.hpp)
add_library(dualcrane_widgets STATIC ${DUALCRANE_WIDGETS_SOURCES})
add_library(dualcrane::widgets ALIAS dualcrane_widgets)
set_target_properties(dualcrane_widgets PROPERTIES AUTOMOC ON AUTORCC ON)
target_include_directories(dualcrane_widgets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                             PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(dualcrane_widgets PUBLIC dualcrane_core Qt6::Widgets Qt6::PrintSupport
                                        QCustomPlotQt6::QCustomPlotQt6)
# The Drives tab talks to the drive layer (always built: Boost is a hard dependency).
target_link_libraries(dualcrane_widgets PUBLIC dualcrane_drivers dualcrane_liftplan)
dualcrane_warnings(dualcrane_widgets)
# Qt's and QCustomPlot's headers parsed once for the library's sixty-odd files.
target_precompile_headers(dualcrane_widgets PRIVATE <QtWidgets> <qcustomplot.h>)

# The presets ship inside the binary so the Presets menu works from any install location.
file(GLOB DUALCRANE_PRESET_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/resources/presets/*.json)
qt_add_resources(dualcrane_widgets "dualcrane_presets" PREFIX "/presets"
                 BASE ${PROJECT_SOURCE_DIR}/resources/presets FILES ${DUALCRANE_PRESET_FILES})

# The example drives files likewise, so the console offers them wherever the studio runs; the
# file dialog starts where they are installed (/usr/share/dualcrane/drives), or in the source
# tree for a build that is not installed.
file(GLOB DUALCRANE_DRIVES_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/resources/drives/*.json)
qt_add_resources(dualcrane_widgets "dualcrane_drives" PREFIX "/drives"
                 BASE ${PROJECT_SOURCE_DIR}/resources/drives FILES ${DUALCRANE_DRIVES_FILES})
target_compile_definitions(dualcrane_widgets PRIVATE
  DUALCRANE_SOURCE_DRIVES_DIR="${PROJECT_SOURCE_DIR}/resources/drives")
add_subdirectory(liftplan)
