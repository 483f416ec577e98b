intentscope_engine_module(eval
  SOURCES metrics.cpp folds.cpp svg_figure.cpp chart.cpp dataset.cpp segment_training.cpp model_test.cpp evaluation.cpp
          report.cpp comparison.cpp
  DEPENDS intentscope::intent intentscope::features nlohmann_json::nlohmann_json  # report.h
  PRIVATE_DEPENDS fmt::fmt)
