intentscope_add_test(features_test
  SOURCES feature_extractor_test.cpp study_features_test.cpp
  LIBS intentscope::features intentscope::sim intentscope_test_support)

# The feature cache, and the evaluation data built from it (hence eval).
intentscope_add_test(feature_cache_test
  SOURCES feature_cache_test.cpp
  LIBS intentscope::features intentscope::eval intentscope::sim intentscope_test_support)
