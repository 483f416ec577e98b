intentscope_engine_module(hmm
  SOURCES gaussian_hmm.cpp kmeans.cpp hmm_json.cpp
  DEPENDS intentscope::common fmt::fmt nlohmann_json::nlohmann_json)
# No code here reads floating-point exception flags; without -ftrapping-math
# GCC can if-convert the selects in vector_exp.h and vectorise it (values are
# unchanged: this flag permits no value-changing transformation).
set_source_files_properties(gaussian_hmm.cpp PROPERTIES COMPILE_OPTIONS -fno-trapping-math)
