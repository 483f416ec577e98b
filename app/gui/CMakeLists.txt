qt_add_executable(intentscope main.cpp)
target_link_libraries(intentscope PRIVATE intentscope::widgets Qt6::Widgets)
intentscope_set_warnings(intentscope)
install(TARGETS intentscope RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# Desktop integration (docs/PACKAGING.md): the launcher entry, its icon (the
# same SVG the window uses, compiled into the program from resources/icons)
# with PNG renderings for launchers that do not read SVG, the AppStream
# metadata software centres show, and the man page.
install(FILES ${PROJECT_SOURCE_DIR}/packaging/intentscope.desktop
        DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES ${PROJECT_SOURCE_DIR}/packaging/io.github.intentscope.Intentscope.metainfo.xml
        DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
install(FILES ${PROJECT_SOURCE_DIR}/resources/icons/intentscope.svg
        DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
intentscope_add_icon_pngs(${PROJECT_SOURCE_DIR}/resources/icons/intentscope.svg intentscope 48 128)
intentscope_add_man_page(intentscope "replay and analyse pick/place intention studies")
