intentscope_engine_module(gaze
  SOURCES gaze_ray_pattern.cpp aoi_renderer.cpp aoi_tracker.cpp trial_poses.cpp
  DEPENDS intentscope::study intentscope::scene intentscope::common)
