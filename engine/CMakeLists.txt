# The engine: Qt-free C++20 on Eigen. One static library per folder
# (intentscope_<folder>), all gathered in intentscope_engine.
intentscope_add_subdirectories()

add_library(intentscope_engine INTERFACE)
add_library(intentscope::engine ALIAS intentscope_engine)
get_property(_modules GLOBAL PROPERTY INTENTSCOPE_ENGINE_MODULES)
target_link_libraries(intentscope_engine INTERFACE ${_modules})
