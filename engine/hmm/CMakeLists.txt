intentscope_engine_module(hmm
  SOURCES gaussian_hmm.cpp gaussian_hmm_fit.cpp hmm_recursions.cpp kmeans.cpp hmm_json.cpp kernel_dispatch.cpp avx2_kernels.cpp
  DEPENDS intentscope::common nlohmann_json::nlohmann_json  # hmm_json.h
  PRIVATE_DEPENDS fmt::fmt)
# No code here reads floating-point exception flags; without -ftrapping-math
# GCC can if-convert the selects in vector_exp.h and vectorise it (values are
# unchanged: this flag permits no value-changing transformation).
set_source_files_properties(gaussian_hmm.cpp gaussian_hmm_fit.cpp hmm_recursions.cpp PROPERTIES COMPILE_OPTIONS -fno-trapping-math)
# The one file built for AVX2 + FMA. The rest of the project stays baseline
# x86-64; GaussianHmm calls into this file only when kernel_dispatch.cpp has
# found both extensions on the running CPU. Elsewhere it compiles to stubs.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  set_source_files_properties(avx2_kernels.cpp PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma")
  target_compile_definitions(intentscope_hmm PRIVATE INTENTSCOPE_HMM_AVX2=1)
endif()
