# The timelines (Qt Charts) and their models.
target_sources(intentscope_widgets PRIVATE
  feature_curves_model.cpp
  feature_curves_model.h
  likelihood_model.cpp
  likelihood_model.h
  segment_model.cpp
  segment_colors.h
  segment_model.h
  timeline_legend.cpp
  timeline_legend.h
  timeline_panel.cpp
  timeline_panel.h
  timeline_plot.cpp
  timeline_plot.h
  timeline_ticks.cpp
  timeline_ticks.h
)
