intentscope_engine_module(common
  SOURCES atomic_file.cpp input_error.cpp json_file.cpp read_file.cpp sha256.cpp utc_time.cpp version.cpp xxhash64.cpp
  DEPENDS Threads::Threads  # parallel_for.h starts std::threads
          nlohmann_json::nlohmann_json  # json_file.h
  PRIVATE_DEPENDS fmt::fmt OpenSSL::Crypto)
target_compile_definitions(intentscope_common PRIVATE INTENTSCOPE_VERSION="${PROJECT_VERSION}")
