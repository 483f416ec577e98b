intentscope_add_test(gaze_test
  SOURCES gaze_ray_pattern_test.cpp aoi_renderer_test.cpp aoi_tracker_test.cpp trial_poses_test.cpp
  LIBS intentscope::gaze intentscope_test_support)
