intentscope_add_test(hmm_test
  SOURCES gaussian_hmm_test.cpp hmmlearn_reference_test.cpp hmm_json_test.cpp kmeans_test.cpp
    vector_exp_test.cpp variance_floor_test.cpp kernel_dispatch_test.cpp hmm_coverage_test.cpp
    posteriors_outlier_test.cpp
  LIBS intentscope::hmm intentscope_test_support nlohmann_json::nlohmann_json)
# Every test a second time on the baseline SSE2 kernels: by default the CPU's
# best kernel runs (AVX2 + FMA where it has them, engine/hmm/kernel_dispatch.h).
gtest_discover_tests(hmm_test
  TEST_SUFFIX .generic
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  DISCOVERY_MODE PRE_TEST
  PROPERTIES LABELS unit TIMEOUT 600 ENVIRONMENT INTENTSCOPE_HMM_KERNEL=generic)
