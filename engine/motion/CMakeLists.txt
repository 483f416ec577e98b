intentscope_engine_module(motion
  SOURCES constant_velocity_kalman.cpp hobby_spline.cpp tpa_extractor.cpp
  DEPENDS intentscope::scene intentscope::common)
