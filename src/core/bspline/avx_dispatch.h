// LINEA_AVX: whether the evaluation and FDM kernels also have AVX versions, chosen at run time where the processor has it.
#pragma once

// The kernels' reference is Eigen's SSE2 code (two doubles per packet); an
// AVX version keeps each lane's operations and their order (four lanes per
// instruction instead of two, and no fused multiply-add, which would round
// differently), so it computes the same values bit for bit with fewer
// instructions. Built only where the baseline is SSE2 without AVX; a build
// for AVX itself (-mavx) has Eigen's wider packets as its reference.
#if defined(__GNUC__) && defined(__x86_64__) && defined(__SSE2__) && !defined(__AVX__)
#define LINEA_AVX 1
#define LINEA_TARGET_AVX __attribute__((target("avx")))
#else
#define LINEA_AVX 0
#define LINEA_TARGET_AVX
#endif

namespace linea::bspline {

// True where the AVX versions may run (the processor and the system support it).
inline bool avx_available() {
#if LINEA_AVX
  return __builtin_cpu_supports("avx");
#else
  return false;
#endif
}

}  // namespace linea::bspline
