intentscope_add_test(study_model_test
  SOURCES labels_test.cpp study_io_test.cpp
  LIBS intentscope::study intentscope_test_support)
