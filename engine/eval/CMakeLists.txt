intentscope_engine_module(eval
  SOURCES metrics.cpp folds.cpp svg_figure.cpp dataset.cpp evaluation.cpp report.cpp
  DEPENDS intentscope::intent fmt::fmt nlohmann_json::nlohmann_json)
