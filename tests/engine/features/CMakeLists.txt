intentscope_add_test(features_test
  SOURCES feature_extractor_test.cpp study_features_test.cpp
  LIBS intentscope::features intentscope::sim intentscope_test_support)
