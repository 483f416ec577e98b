intentscope_add_test(study_model_test
  SOURCES labels_test.cpp study_io_test.cpp label_rules_test.cpp label_edits_test.cpp
  LIBS intentscope::study intentscope::sim intentscope_test_support)

# ELAN round trips on a small simulated study (hence the simulator).
intentscope_add_test(study_eaf_test
  SOURCES eaf_io_test.cpp
  LIBS intentscope::study intentscope::sim intentscope_test_support)
