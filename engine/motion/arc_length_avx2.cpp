// Compiled with -mavx2 (CMakeLists.txt), without -mfma. Includes nothing but
// the kernels (see arc_length_kernels.h); the CPU check lives in
// hobby_spline.cpp, so no AVX2 code runs unless it passed.

#include "engine/motion/arc_length_avx2.h"

#if defined(INTENTSCOPE_MOTION_AVX2)

#include "engine/motion/arc_length_kernels.h"

namespace intentscope::motion::avx2 {

void ArcLengthTables(const double* segments, long n, double* tables) {
  arc_length_kernels::Tables<arc_length_kernels::Lanes4>(segments, n, tables);
}

double SampleByArcLength8(const double* segment, const double* table, double* points, double* tangents) {
  return arc_length_kernels::Sample<arc_length_kernels::Lanes4, 8>(segment, table, points, tangents);
}

}  // namespace intentscope::motion::avx2

#else  // not x86-64: never called (Available() is false), only linked

namespace intentscope::motion::avx2 {
void ArcLengthTables(const double*, long, double*) {}
double SampleByArcLength8(const double*, const double*, double*, double*) { return 0.0; }
}  // namespace intentscope::motion::avx2

#endif
