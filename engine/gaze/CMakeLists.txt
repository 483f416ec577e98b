intentscope_engine_module(gaze
  SOURCES gaussian_cap.cpp convex_shape.cpp outline.cpp viewed_object.cpp scanline.cpp
          aoi_renderer.cpp aoi_tracker.cpp trial_poses.cpp
  DEPENDS intentscope::study intentscope::scene intentscope::common
  PRIVATE_DEPENDS fmt::fmt)
