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
  gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                       DISCOVERY_MODE PRE_TEST PROPERTIES LABELS gui TIMEOUT 600)
endfunction()
intentscope_add_gui_test(main_window_test main_window_test.cpp)
