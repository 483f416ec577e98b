intentscope_engine_module(study
  SOURCES study.cpp labels.cpp
  DEPENDS intentscope::scene intentscope::common)
