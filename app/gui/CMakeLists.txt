qt_add_executable(intentscope main.cpp)
target_link_libraries(intentscope PRIVATE intentscope::widgets Qt6::Widgets)
intentscope_set_warnings(intentscope)
install(TARGETS intentscope RUNTIME DESTINATION bin)
