if(NOT INTENTSCOPE_BUILD_GUI)
  return()
endif()
# GUI tests: real widgets, driven headless (Xvfb under `make test`).
function(intentscope_add_gui_test name)
  add_executable(${name} ${ARGN} ${PROJECT_SOURCE_DIR}/tests/support/gui_test_main.cpp)
  target_link_libraries(${name} PRIVATE intentscope::widgets intentscope_test_support
                        Qt6::Test GTest::gtest GTest::gmock)
  target_compile_definitions(${name} PRIVATE
    INTENTSCOPE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    INTENTSCOPE_SHARED_DIR="${INTENTSCOPE_SHARED_DIR}"
    INTENTSCOPE_BINARY_DIR="${PROJECT_BINARY_DIR}")
  intentscope_set_warnings(${name})
  # One GUI test at a time: `make test` runs ctest -j under a single Xvfb, and
  # a window another test process maps takes the activation, so our window's
  # shortcuts (Space = play/pause) stop reaching it mid-test.
  gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                       DISCOVERY_MODE PRE_TEST PROPERTIES LABELS gui TIMEOUT 600 RESOURCE_LOCK display
                       ENVIRONMENT "XDG_CACHE_HOME=${PROJECT_BINARY_DIR}/test-cache")
endfunction()

# The closed-form test study every widget test replays (test_study.h).
add_library(intentscope_widgets_test_study STATIC test_study.cpp simulated_study.cpp)
target_link_libraries(intentscope_widgets_test_study PUBLIC intentscope::engine intentscope_test_support GTest::gtest)
target_compile_definitions(intentscope_widgets_test_study PRIVATE
  INTENTSCOPE_SOURCE_DIR="${PROJECT_SOURCE_DIR}" INTENTSCOPE_SHARED_DIR="${INTENTSCOPE_SHARED_DIR}")
intentscope_set_warnings(intentscope_widgets_test_study)

intentscope_add_gui_test(widgets_test
  main_window_test.cpp study_tree_model_test.cpp playback_clock_test.cpp mesh_test.cpp
  command_line_test.cpp trial_features_test.cpp intention_timeline_test.cpp hand_selection_test.cpp
  scene_view_test.cpp translation_test.cpp decision_path_test.cpp study_dock_test.cpp model_info_test.cpp
  scene_framing_test.cpp timeline_readability_test.cpp segment_track_test.cpp label_files_test.cpp analysis_test.cpp import_test.cpp
  language_test.cpp desktop_test.cpp figure_export_test.cpp compare_test.cpp)
target_link_libraries(widgets_test PRIVATE intentscope_widgets_test_study Qt6::Svg)  # Svg: exported figures read back
# The command-line test runs the real program; the decision-path test the CLI.
add_dependencies(widgets_test intentscope intentscope-cli)
target_compile_definitions(widgets_test PRIVATE
  INTENTSCOPE_GUI_EXECUTABLE="$<TARGET_FILE:intentscope>"
  INTENTSCOPE_CLI="$<TARGET_FILE:intentscope-cli>")

# Saving, autosave and recovery of the labels (issue 19): the test kills a
# child process with SIGKILL mid-session and mid-save (label_crash_child.cpp).
add_executable(label_crash_child label_crash_child.cpp)
target_link_libraries(label_crash_child PRIVATE intentscope::widgets)
intentscope_set_warnings(label_crash_child)
intentscope_add_gui_test(labeling_store_test label_store_test.cpp)
target_link_libraries(labeling_store_test PRIVATE intentscope_widgets_test_study)
add_dependencies(labeling_store_test label_crash_child)
target_compile_definitions(labeling_store_test PRIVATE
  INTENTSCOPE_LABEL_CRASH_CHILD="$<TARGET_FILE:label_crash_child>")

# Every catalogue complete and as lupdate makes it (issue 23): lupdate runs on
# the sources widgets/CMakeLists.txt translates, into temporary copies of the
# .ts files. No display, no widgets: Qt Core and the lupdate program only.
get_property(_translated_sources GLOBAL PROPERTY INTENTSCOPE_TRANSLATED_SOURCES)
get_property(_ts_files GLOBAL PROPERTY INTENTSCOPE_TS_FILES)
list(REMOVE_DUPLICATES _translated_sources)
list(JOIN _translated_sources "\n" _lupdate_list)
list(JOIN _ts_files "|" _ts_joined)  # one compile definition, not one per file
file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/catalogue_sources.lst
     CONTENT "-I${PROJECT_SOURCE_DIR}\n${_lupdate_list}\n")
add_executable(catalogue_test catalogue_test.cpp)
target_link_libraries(catalogue_test PRIVATE Qt6::Core GTest::gtest GTest::gtest_main)
target_compile_definitions(catalogue_test PRIVATE
  INTENTSCOPE_LUPDATE="$<TARGET_FILE:Qt6::lupdate>"
  INTENTSCOPE_CATALOGUE_SOURCES="${CMAKE_CURRENT_BINARY_DIR}/catalogue_sources.lst"
  INTENTSCOPE_TS_FILES="${_ts_joined}")
intentscope_set_warnings(catalogue_test)
gtest_discover_tests(catalogue_test DISCOVERY_MODE PRE_TEST PROPERTIES LABELS i18n TIMEOUT 300)

# Which widget folders include which: one library, so no link graph keeps them layered.
intentscope_add_test(widget_layers_test SOURCES widget_layers_test.cpp LIBS intentscope_test_support)

# Issue 22: the worker-thread job, the feature curves' model, and the replay
# under 1,000 random actions (a binary of its own, so it can run alone under ASan).
intentscope_add_gui_test(replay_robustness_test
  background_job_test.cpp feature_curves_test.cpp replay_stress_test.cpp)
target_link_libraries(replay_robustness_test PRIVATE intentscope_widgets_test_study)
