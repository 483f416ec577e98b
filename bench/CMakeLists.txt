# Google Benchmark programs, run by `make bench`: bench/engine/bench_<x>.cpp
# links the engine, bench/widgets/bench_<x>.cpp the widgets; each folder
# lists its programs. All land in <build>/bench/.
set(INTENTSCOPE_BENCH_OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR})
function(intentscope_add_bench source)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} benchmark::benchmark)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    INTENTSCOPE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    INTENTSCOPE_SHARED_DIR="${INTENTSCOPE_SHARED_DIR}")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${INTENTSCOPE_BENCH_OUTPUT_DIR})
  intentscope_set_warnings(${name})
endfunction()

add_subdirectory(engine)
if(INTENTSCOPE_BUILD_GUI)
  add_subdirectory(widgets)
endif()
