# A trial's features and scores, computed off the GUI thread for the views.
target_sources(intentscope_widgets PRIVATE
  feature_series.cpp
  feature_series.h
  hand_selection.cpp
  hand_selection.h
  replay_session.cpp
  replay_session.h
  trial_analysis_cache.cpp
  trial_analysis_cache.h
  trial_features.cpp
  trial_features.h
  trial_scores.cpp
  trial_scores.h
)
