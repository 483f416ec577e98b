# Qt widgets over the engine: views and models only, no algorithm. One
# library; each folder (one per widget) lists its files in its own
# CMakeLists.txt.
# SVG → PNG/PDF of the report's figures and the report's files: Qt Gui and
# Svg only (no widgets), also for the CLI.
add_library(intentscope_figures STATIC figures/svg_raster.cpp figures/svg_raster.h
            figures/report_files.cpp figures/report_files.h)
add_library(intentscope::figures ALIAS intentscope_figures)
target_include_directories(intentscope_figures PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(intentscope_figures PUBLIC intentscope::engine PRIVATE Qt6::Gui Qt6::Svg)
intentscope_set_warnings(intentscope_figures)

add_library(intentscope_widgets STATIC)
add_library(intentscope::widgets ALIAS intentscope_widgets)
foreach(folder analysis common export intent labeling mainwindow playback replay sceneview study timeline)
  add_subdirectory(${folder})
endforeach()
get_target_property(_widget_sources intentscope_widgets SOURCES)  # for lupdate, below
target_include_directories(intentscope_widgets PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(intentscope_widgets
  PUBLIC intentscope::engine Qt6::Widgets Qt6::OpenGLWidgets Qt6::OpenGL Qt6::Charts
  PRIVATE intentscope::figures Qt6::Svg assimp::assimp fmt::fmt)
target_compile_definitions(intentscope_widgets PRIVATE
  INTENTSCOPE_RESOURCE_DIR="${PROJECT_SOURCE_DIR}/resources")
intentscope_set_warnings(intentscope_widgets)

# Shaders, the built-in gripper mesh and the icon are compiled into the program, so the
# installed binary needs no resource directory: :/shaders/…, :/meshes/….
qt_add_resources(intentscope_widgets intentscope_widget_resources
  PREFIX "/"
  BASE ${PROJECT_SOURCE_DIR}/resources
  FILES
    ${PROJECT_SOURCE_DIR}/resources/shaders/scene.vert
    ${PROJECT_SOURCE_DIR}/resources/shaders/scene.frag
    ${PROJECT_SOURCE_DIR}/resources/shaders/gaze_depth.frag
    ${PROJECT_SOURCE_DIR}/resources/meshes/gripper.obj
    ${PROJECT_SOURCE_DIR}/resources/icons/intentscope.svg)

# The German and Japanese user interfaces (docs/GUI.md "Languages"): lrelease
# compiles translations/intentscope_XX.ts into :/i18n/intentscope_XX.qm
# whenever the library builds; `cmake --build … --target update_translations`
# re-extracts the strings of the widgets and the GUI's main.cpp with lupdate.
# intentscope_en.ts holds the English plural forms only ("%n trial(s)").
# The same sources and catalogues go to the test that fails on an untranslated
# or obsolete entry (tests/widgets/catalogue_test.cpp).
set(_translated_sources ${_widget_sources} ${PROJECT_SOURCE_DIR}/app/gui/main.cpp)
set(_ts_files ${PROJECT_SOURCE_DIR}/translations/intentscope_de.ts ${PROJECT_SOURCE_DIR}/translations/intentscope_en.ts
              ${PROJECT_SOURCE_DIR}/translations/intentscope_ja.ts)
set_property(GLOBAL PROPERTY INTENTSCOPE_TRANSLATED_SOURCES ${_translated_sources})
set_property(GLOBAL PROPERTY INTENTSCOPE_TS_FILES ${_ts_files})
qt_add_translations(intentscope_widgets
  TS_FILES ${_ts_files}
  RESOURCE_PREFIX /i18n
  SOURCES ${_translated_sources}
  INCLUDE_DIRECTORIES ${PROJECT_SOURCE_DIR}
  LUPDATE_OPTIONS -locations relative)
