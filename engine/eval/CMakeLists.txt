intentscope_engine_module(eval
  SOURCES metrics.cpp folds.cpp svg_figure.cpp dataset.cpp evaluation.cpp
  DEPENDS intentscope::intent fmt::fmt)
