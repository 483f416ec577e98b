intentscope_add_test(scene_test
  SOURCES scene_test.cpp
  LIBS intentscope::scene intentscope_test_support nlohmann_json::nlohmann_json)
