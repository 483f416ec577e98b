add_subdirectory(cli)
if(INTENTSCOPE_BUILD_GUI)
  add_subdirectory(gui)
endif()
