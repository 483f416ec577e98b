intentscope_add_test(common_test
  SOURCES atomic_file_test.cpp input_error_test.cpp engine_is_qt_free_test.cpp json_file_test.cpp parallel_for_test.cpp
          read_file_test.cpp sha256_test.cpp xxhash64_test.cpp
  LIBS intentscope::common intentscope_test_support)
