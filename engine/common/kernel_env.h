#pragma once

// The one environment switch for the engine's SIMD kernels: with
// INTENTSCOPE_HMM_KERNEL=generic every module that has an AVX2 path (hmm,
// intent through hmm::ActiveKernel(), motion) runs its baseline SSE2 code
// instead (docs/HMM.md, "Numerics and speed").

#include <cstdlib>
#include <string_view>

namespace intentscope {

inline bool GenericKernelsRequested() {
  const char* env = std::getenv("INTENTSCOPE_HMM_KERNEL");
  return env != nullptr && std::string_view(env) == "generic";
}

}  // namespace intentscope
