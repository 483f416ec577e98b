# intentscope-cli: one file per subcommand (command_<name>.cpp), registered in main.cpp.
file(GLOB _cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(intentscope-cli ${_cli_sources})
target_link_libraries(intentscope-cli PRIVATE intentscope::engine CLI11::CLI11 fmt::fmt
                      nlohmann_json::nlohmann_json Threads::Threads)
intentscope_set_warnings(intentscope-cli)
install(TARGETS intentscope-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The paper's scene, where sim::DefaultScenePath() looks in an installed tree
# (<prefix>/share/intentscope/scenes): simulate and the demo study need it.
install(FILES ${PROJECT_SOURCE_DIR}/resources/scenes/pick-place-12.json
        DESTINATION ${CMAKE_INSTALL_DATADIR}/intentscope/scenes)
intentscope_add_man_page(intentscope-cli "intention estimation from gaze and hand motion, in batch" SUBCOMMANDS)
if(INTENTSCOPE_BUILD_GUI)
  # Only to rasterize the evaluation report's SVG figures to PNG.
  target_link_libraries(intentscope-cli PRIVATE intentscope::figures)
  target_compile_definitions(intentscope-cli PRIVATE INTENTSCOPE_CLI_PNG)
endif()
