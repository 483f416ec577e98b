qt_add_executable(intentscope main.cpp)
target_link_libraries(intentscope PRIVATE intentscope::widgets Qt6::Widgets)
intentscope_set_warnings(intentscope)
install(TARGETS intentscope RUNTIME DESTINATION bin)
# Desktop integration: the launcher entry and its icon (the same SVG the
# window uses, compiled into the program from resources/icons).
install(FILES ${PROJECT_SOURCE_DIR}/packaging/intentscope.desktop DESTINATION share/applications)
install(FILES ${PROJECT_SOURCE_DIR}/resources/icons/intentscope.svg DESTINATION share/icons/hicolor/scalable/apps)
