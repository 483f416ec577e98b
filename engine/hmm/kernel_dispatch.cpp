#include "engine/hmm/kernel_dispatch.h"

#include <atomic>

#include "engine/common/kernel_env.h"

namespace intentscope::hmm {
namespace {

bool CpuHasAvx2Fma() {
#if defined(INTENTSCOPE_HMM_AVX2)
  __builtin_cpu_init();  // harmless after startup; required if called from a constructor
  return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
#else
  return false;  // avx2_kernels.cpp is built as stubs
#endif
}

Kernel Detect() {
  if (GenericKernelsRequested()) return Kernel::kGeneric;
  return CpuHasAvx2Fma() ? Kernel::kAvx2Fma : Kernel::kGeneric;
}

std::atomic<Kernel>& Active() {
  static std::atomic<Kernel> kernel{Detect()};
  return kernel;
}

}  // namespace

Kernel ActiveKernel() { return Active().load(std::memory_order_relaxed); }

bool KernelSupported(Kernel kernel) { return kernel == Kernel::kGeneric || CpuHasAvx2Fma(); }

bool SelectKernel(Kernel kernel) {
  if (!KernelSupported(kernel)) return false;
  Active().store(kernel, std::memory_order_relaxed);
  return true;
}

}  // namespace intentscope::hmm
