#pragma once

// AVX2 builds of the arc-length kernels (arc_length_kernels.h, four lanes),
// used by ArcLengthTables / SampleByArcLength when Available(). Same results
// as the SSE2 build, bit for bit: no FMA (a fused multiply-add rounds once
// where the scalar code rounds twice).

namespace intentscope::motion::avx2 {

/// The CPU has AVX2 and INTENTSCOPE_HMM_KERNEL is not "generic" (the same
/// switch as the HMM kernels); decided once.
bool Available();

void ArcLengthTables(const double* segments, long n, double* tables);
double SampleByArcLength8(const double* segment, const double* table, double* points, double* tangents);

}  // namespace intentscope::motion::avx2
