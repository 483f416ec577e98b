intentscope_add_test(gaze_test
  SOURCES convex_shape_test.cpp outline_test.cpp gaussian_cap_test.cpp aoi_renderer_test.cpp aoi_tracker_test.cpp trial_poses_test.cpp
          no_allocation_test.cpp
  LIBS intentscope::gaze intentscope::sim intentscope_test_support intentscope_allocation_counter fmt::fmt)
