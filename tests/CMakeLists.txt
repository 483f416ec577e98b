# Test tree mirrors the source tree; every subfolder with a CMakeLists.txt is added.
add_library(intentscope_test_support INTERFACE)
target_include_directories(intentscope_test_support INTERFACE ${PROJECT_SOURCE_DIR})
intentscope_add_subdirectories()
