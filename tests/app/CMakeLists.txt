# End-to-end tests of the executables, run as a user would run them.
# intentscope_add_cli_test(<name> [libs...]): <name>.cpp, with the path of the
# built intentscope-cli in INTENTSCOPE_CLI.
function(intentscope_add_cli_test name)
  intentscope_add_test(${name} SOURCES ${name}.cpp LIBS intentscope_test_support ${ARGN})
  target_compile_definitions(${name} PRIVATE INTENTSCOPE_CLI="$<TARGET_FILE:intentscope-cli>")
  add_dependencies(${name} intentscope-cli)
endfunction()

intentscope_add_cli_test(cli_test)
intentscope_add_cli_test(cli_hmm_test intentscope::hmm nlohmann_json::nlohmann_json)
intentscope_add_cli_test(cli_info_test intentscope::study)
intentscope_add_cli_test(cli_spline_test nlohmann_json::nlohmann_json)
intentscope_add_cli_test(cli_features_test)
intentscope_add_cli_test(cli_intent_test intentscope::common nlohmann_json::nlohmann_json)
intentscope_add_cli_test(cli_demo_test)
intentscope_add_cli_test(cli_labels_test intentscope::study)
intentscope_add_cli_test(cli_import_test fmt::fmt)
