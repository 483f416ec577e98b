intentscope_add_test(hmm_test
  SOURCES gaussian_hmm_test.cpp hmmlearn_reference_test.cpp hmm_json_test.cpp kmeans_test.cpp
    vector_exp_test.cpp variance_floor_test.cpp
  LIBS intentscope::hmm intentscope_test_support nlohmann_json::nlohmann_json)
