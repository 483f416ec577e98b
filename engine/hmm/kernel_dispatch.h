#pragma once

// Which implementation of GaussianHmm's hot loops (the emission kernel, the
// vector exp and the fused window score) runs. The project builds for
// baseline x86-64 (SSE2); avx2_kernels.cpp is compiled with -mavx2 -mfma and
// is only ever called after this switch has found AVX2 and FMA on the running
// CPU (libgcc's __builtin_cpu_supports, which also checks that the OS saves
// the YMM registers).
//
// Chosen once, on first use: kAvx2Fma if supported, unless the environment
// variable INTENTSCOPE_HMM_KERNEL is "generic". Both kernels compute the same
// formulas; FMA rounds once where SSE2 rounds twice, so results agree to
// rounding (scores ~1e-14 relative, tested to 1e-12), not bit for bit: a model
// fitted on an AVX2 machine and on an older one can differ in the last bits.

namespace intentscope::hmm {

enum class Kernel { kGeneric, kAvx2Fma };

Kernel ActiveKernel();
bool KernelSupported(Kernel kernel);

/// Switches the kernel for the whole process (tests, benchmarks). Returns
/// false and changes nothing if this CPU cannot run `kernel`. Call it while
/// no other thread is using a GaussianHmm.
bool SelectKernel(Kernel kernel);

}  // namespace intentscope::hmm
