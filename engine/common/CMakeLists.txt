intentscope_engine_module(common
  SOURCES atomic_file.cpp input_error.cpp version.cpp
  DEPENDS fmt::fmt Threads::Threads)
target_compile_definitions(intentscope_common PRIVATE INTENTSCOPE_VERSION="${PROJECT_VERSION}")
