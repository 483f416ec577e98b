intentscope_add_test(eval_test
  SOURCES metrics_test.cpp folds_test.cpp dataset_test.cpp other_layout_test.cpp svg_figure_test.cpp
          report_figures_test.cpp svg_test_support.cpp comparison_test.cpp
  LIBS intentscope::eval intentscope::sim intentscope_test_support fmt::fmt)
