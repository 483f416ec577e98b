intentscope_engine_module(motion
  SOURCES constant_velocity_kalman.cpp hobby_spline.cpp arc_length_avx2.cpp tpa_extractor.cpp
  DEPENDS intentscope::scene intentscope::common
  PRIVATE_DEPENDS fmt::fmt)
# The one file built for AVX2 (not FMA: fused operations would change the
# rounding). hobby_spline.cpp calls into it only when the running CPU has
# AVX2 (avx2::Available()); elsewhere it is empty.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  set_source_files_properties(arc_length_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2")
  target_compile_definitions(intentscope_motion PRIVATE INTENTSCOPE_MOTION_AVX2=1)
endif()
