intentscope_add_test(study_model_test
  SOURCES labels_test.cpp study_io_test.cpp label_rules_test.cpp label_edits_test.cpp
  LIBS intentscope::study intentscope::sim intentscope_test_support)

# ELAN round trips on a small simulated study (hence the simulator).
intentscope_add_test(study_eaf_test
  SOURCES eaf_io_test.cpp
  LIBS intentscope::study intentscope::sim intentscope_test_support)

# Label versions beside a study (labels/<name>.csv and labels/manifest.json).
intentscope_add_test(study_versions_test
  SOURCES label_versions_test.cpp
  LIBS intentscope::study intentscope_test_support nlohmann_json::nlohmann_json)
