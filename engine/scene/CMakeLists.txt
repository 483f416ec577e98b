intentscope_engine_module(scene
  SOURCES scene.cpp scene_json.cpp
  DEPENDS intentscope::common nlohmann_json::nlohmann_json  # scene_json.h
  PRIVATE_DEPENDS fmt::fmt)
