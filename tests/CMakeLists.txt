# Test tree mirrors the source tree; every subfolder with a CMakeLists.txt is added.
add_library(intentscope_test_support INTERFACE)
target_include_directories(intentscope_test_support INTERFACE ${PROJECT_SOURCE_DIR})
# The counting operator new of the no-allocation tests (allocation_counter.h);
# an object library, so the replacement is linked in whole.
add_library(intentscope_allocation_counter OBJECT support/allocation_counter.cpp)
target_include_directories(intentscope_allocation_counter PUBLIC ${PROJECT_SOURCE_DIR})
intentscope_set_warnings(intentscope_allocation_counter)
intentscope_add_subdirectories()
