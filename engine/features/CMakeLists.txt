intentscope_engine_module(features
  SOURCES feature_table.cpp frame_features.cpp held_object.cpp feature_extractor.cpp study_features.cpp feature_csv.cpp feature_cache.cpp
  DEPENDS intentscope::gaze intentscope::motion intentscope::study intentscope::scene
          intentscope::common
  PRIVATE_DEPENDS fmt::fmt nlohmann_json::nlohmann_json)
