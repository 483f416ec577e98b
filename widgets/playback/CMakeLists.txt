# The playback bar and its clock.
target_sources(intentscope_widgets PRIVATE
  playback_bar.cpp
  playback_bar.h
  playback_clock.cpp
  playback_clock.h
  trial_time.cpp
  trial_time.h
)
