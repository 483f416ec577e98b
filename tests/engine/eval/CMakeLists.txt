intentscope_add_test(eval_test
  SOURCES metrics_test.cpp folds_test.cpp dataset_test.cpp other_layout_test.cpp
  LIBS intentscope::eval intentscope::sim intentscope_test_support fmt::fmt)
