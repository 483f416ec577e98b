# Analysis in the desktop tool (issue 20): the evaluation run off the GUI
# thread, its options dialog, and the Analysis dock over the report's figures.
target_sources(intentscope_widgets PRIVATE
  analysis_panel.cpp
  analysis_panel.h
  compare_dialog.cpp
  compare_dialog.h
  compare_panel.cpp
  compare_panel.h
  compare_runner.cpp
  compare_runner.h
  evaluate_dialog.cpp
  evaluate_dialog.h
  evaluation_runner.cpp
  evaluation_runner.h
  figure_view.cpp
  figure_view.h
)
