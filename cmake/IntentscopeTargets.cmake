# Helpers that keep each folder's CMakeLists.txt to a few lines.
#
# intentscope_engine_module(<name> SOURCES ... [DEPENDS ...] [PRIVATE_DEPENDS ...])
#   A Qt-free engine module `intentscope_<name>` (alias intentscope::<name>),
#   built from engine/<name>/, included as "engine/<name>/<file>.h". DEPENDS
#   are what its public headers include (PUBLIC), PRIVATE_DEPENDS what only
#   its sources use. Every module is linked into the aggregate target
#   intentscope_engine.
function(intentscope_engine_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS;PRIVATE_DEPENDS" ${ARGN})
  add_library(intentscope_${name} STATIC ${ARG_SOURCES})
  add_library(intentscope::${name} ALIAS intentscope_${name})
  target_include_directories(intentscope_${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_compile_features(intentscope_${name} PUBLIC cxx_std_20)
  target_link_libraries(intentscope_${name} PUBLIC Eigen3::Eigen ${ARG_DEPENDS} PRIVATE ${ARG_PRIVATE_DEPENDS})
  set_target_properties(intentscope_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  intentscope_set_warnings(intentscope_${name})
  set_property(GLOBAL APPEND PROPERTY INTENTSCOPE_ENGINE_MODULES intentscope_${name})
endfunction()

# intentscope_add_test(<name> SOURCES ... LIBS ... [LABELS ...])
#   A GoogleTest executable; tests are discovered when ctest runs (so GUI
#   tests need no display at build time). The working directory is the
#   repository root, so tests may read ../shared relative to it.
function(intentscope_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  if(NOT ARG_LABELS)
    set(ARG_LABELS unit)
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gmock GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    INTENTSCOPE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    INTENTSCOPE_SHARED_DIR="${INTENTSCOPE_SHARED_DIR}"
    INTENTSCOPE_BINARY_DIR="${PROJECT_BINARY_DIR}")
  intentscope_set_warnings(${name})
  gtest_discover_tests(${name}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    DISCOVERY_MODE PRE_TEST
    PROPERTIES LABELS "${ARG_LABELS}" TIMEOUT 600
               # Tests never read or write the user's feature cache (engine/features/feature_cache.h).
               ENVIRONMENT "XDG_CACHE_HOME=${PROJECT_BINARY_DIR}/test-cache")
endfunction()

# intentscope_add_subdirectories(): add every direct subfolder that has a
# CMakeLists.txt, so a new module is one new folder and no edit elsewhere.
macro(intentscope_add_subdirectories)
  file(GLOB _children LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}
       CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
  list(SORT _children)
  foreach(_child IN LISTS _children)
    if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${_child}
       AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${_child}/CMakeLists.txt)
      add_subdirectory(${_child})
    endif()
  endforeach()
endmacro()
