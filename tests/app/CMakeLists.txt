# End-to-end tests of the executables, run as a user would run them.
intentscope_add_test(cli_test
  SOURCES cli_test.cpp
  LIBS intentscope_test_support)
target_compile_definitions(cli_test PRIVATE INTENTSCOPE_CLI="$<TARGET_FILE:intentscope-cli>")
add_dependencies(cli_test intentscope-cli)
intentscope_add_test(cli_hmm_test
  SOURCES cli_hmm_test.cpp
  LIBS intentscope::hmm intentscope_test_support nlohmann_json::nlohmann_json)
target_compile_definitions(cli_hmm_test PRIVATE INTENTSCOPE_CLI="$<TARGET_FILE:intentscope-cli>")
add_dependencies(cli_hmm_test intentscope-cli)
intentscope_add_test(cli_info_test
  SOURCES cli_info_test.cpp
  LIBS intentscope::study intentscope_test_support)
target_compile_definitions(cli_info_test PRIVATE INTENTSCOPE_CLI="$<TARGET_FILE:intentscope-cli>")
add_dependencies(cli_info_test intentscope-cli)
intentscope_add_test(cli_spline_test
  SOURCES cli_spline_test.cpp
  LIBS intentscope_test_support nlohmann_json::nlohmann_json)
target_compile_definitions(cli_spline_test PRIVATE INTENTSCOPE_CLI="$<TARGET_FILE:intentscope-cli>")
add_dependencies(cli_spline_test intentscope-cli)
intentscope_add_test(cli_features_test
  SOURCES cli_features_test.cpp
  LIBS intentscope_test_support)
target_compile_definitions(cli_features_test PRIVATE INTENTSCOPE_CLI="$<TARGET_FILE:intentscope-cli>")
add_dependencies(cli_features_test intentscope-cli)
intentscope_add_test(cli_intent_test
  SOURCES cli_intent_test.cpp
  LIBS intentscope_test_support nlohmann_json::nlohmann_json)
target_compile_definitions(cli_intent_test PRIVATE INTENTSCOPE_CLI="$<TARGET_FILE:intentscope-cli>")
add_dependencies(cli_intent_test intentscope-cli)
