# libFuzzer targets, one per kind of input file (docs/RELIABILITY.md). Built
# by the `fuzz` preset (clang, ASan + UBSan); run with `make fuzz`.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "INTENTSCOPE_BUILD_FUZZ needs clang's libFuzzer: configure with `cmake --preset fuzz`")
endif()

add_library(intentscope_fuzz_support STATIC fuzz_support.cpp)
target_link_libraries(intentscope_fuzz_support PUBLIC intentscope::sim intentscope::study intentscope::scene)
intentscope_set_warnings(intentscope_fuzz_support)

# intentscope_add_fuzzer(<kind> [libs...]): fuzz_<kind> from fuzz_<kind>.cpp.
function(intentscope_add_fuzzer kind)
  add_executable(fuzz_${kind} fuzz_${kind}.cpp)
  target_link_libraries(fuzz_${kind} PRIVATE intentscope_fuzz_support nlohmann_json::nlohmann_json ${ARGN})
  target_link_options(fuzz_${kind} PRIVATE -fsanitize=fuzzer)
  intentscope_set_warnings(fuzz_${kind})
endfunction()
intentscope_add_fuzzer(csv)
intentscope_add_fuzzer(manifest)
intentscope_add_fuzzer(scene)
intentscope_add_fuzzer(labels)
intentscope_add_fuzzer(model intentscope::intent)
intentscope_add_fuzzer(hmm intentscope::hmm)

# Seed corpora, one folder per target under seeds/, made from the demo: the
# CLI simulates a one-participant study and trains a model on it, and
# make_seeds.cmake cuts the files each target reads to a few hundred bytes.
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/seeds/.stamp
  COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:intentscope-cli> -DMANIFEST_FUZZER=$<TARGET_FILE:fuzz_manifest>
          -DSCENE=${PROJECT_SOURCE_DIR}/resources/scenes/pick-place-12.json
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/seeds -P ${CMAKE_CURRENT_SOURCE_DIR}/make_seeds.cmake
  DEPENDS intentscope-cli fuzz_manifest ${CMAKE_CURRENT_SOURCE_DIR}/make_seeds.cmake
  COMMENT "Making the fuzz seed corpora from the demo study"
  VERBATIM)
add_custom_target(fuzz_seeds ALL DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/seeds/.stamp)
