intentscope_engine_module(eval
  SOURCES metrics.cpp folds.cpp svg_figure.cpp dataset.cpp segment_training.cpp evaluation.cpp report.cpp
  DEPENDS intentscope::intent intentscope::features fmt::fmt nlohmann_json::nlohmann_json)
