# End-to-end tests of the executables, run as a user would run them.
# intentscope_add_cli_test(<name> [libs...]): <name>.cpp, with the path of the
# built intentscope-cli in INTENTSCOPE_CLI, and INTENTSCOPE_CLI_FIGURES 1 when
# it renders the report's figures to PNG and PDF (it needs Qt for that: not
# in the sanitizer build).
function(intentscope_add_cli_test name)
  intentscope_add_test(${name} SOURCES ${name}.cpp LIBS intentscope_test_support ${ARGN})
  if(INTENTSCOPE_BUILD_GUI)
    set(_figures 1)
  else()
    set(_figures 0)
  endif()
  target_compile_definitions(${name} PRIVATE INTENTSCOPE_CLI="$<TARGET_FILE:intentscope-cli>"
                             INTENTSCOPE_CLI_FIGURES=${_figures})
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
