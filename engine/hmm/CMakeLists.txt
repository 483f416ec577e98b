intentscope_engine_module(hmm
  SOURCES gaussian_hmm.cpp kmeans.cpp hmm_json.cpp
  DEPENDS intentscope::common fmt::fmt nlohmann_json::nlohmann_json)
