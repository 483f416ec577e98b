intentscope_add_test(sim_test
  SOURCES simulate_test.cpp determinism_test.cpp minimum_jerk_test.cpp demo_study_test.cpp
  LIBS intentscope::sim intentscope_test_support)
