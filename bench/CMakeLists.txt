# Google Benchmark programs, run by `make bench`: bench/engine/bench_<x>.cpp
# links the engine, bench/widgets/bench_<x>.cpp the widgets.
function(intentscope_add_bench source)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} benchmark::benchmark)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    INTENTSCOPE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    INTENTSCOPE_SHARED_DIR="${INTENTSCOPE_SHARED_DIR}")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  intentscope_set_warnings(${name})
endfunction()

file(GLOB _engine_benches CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/engine/bench_*.cpp)
foreach(src IN LISTS _engine_benches)
  intentscope_add_bench(${src} LIBS intentscope::engine benchmark::benchmark_main)
endforeach()
if(INTENTSCOPE_BUILD_GUI)
  file(GLOB _widget_benches CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/widgets/bench_*.cpp)
  foreach(src IN LISTS _widget_benches)
    intentscope_add_bench(${src} LIBS intentscope::widgets)
  endforeach()
endif()
