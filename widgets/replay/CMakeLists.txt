# A trial's features and scores, computed off the GUI thread for the views,
# and the choice of the hand they are shown for. The timelines below it
# include nothing of this folder (tests/widgets/widget_layers_test.cpp).
target_sources(intentscope_widgets PRIVATE
  feature_series.cpp
  feature_series.h
  hand_selection.cpp
  hand_selection.h
  hand_selector.cpp
  hand_selector.h
  replay_session.cpp
  replay_session.h
  trial_analysis_cache.cpp
  trial_analysis_cache.h
  trial_features.cpp
  trial_features.h
  trial_scores.cpp
  trial_scores.h
)
