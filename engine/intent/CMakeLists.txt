intentscope_engine_module(intent
  SOURCES feature_set.cpp candidates.cpp bimanual.cpp fixation_baseline.cpp
          state_emissions.cpp window_classifier.cpp training.cpp intention_model.cpp
          streaming_predictor.cpp
  DEPENDS intentscope::scene intentscope::study intentscope::hmm intentscope::features fmt::fmt)
