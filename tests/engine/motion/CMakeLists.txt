intentscope_add_test(motion_test
  SOURCES bhattacharyya_test.cpp constant_velocity_kalman_test.cpp hobby_spline_test.cpp
          tpa_extractor_test.cpp tpa_study_test.cpp
  LIBS intentscope::motion intentscope::sim intentscope::study intentscope::scene intentscope_test_support intentscope_allocation_counter fmt::fmt)
