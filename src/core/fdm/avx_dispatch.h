// LINEA_FDM_AVX: whether the FDM kernels also have AVX versions, chosen at run time on processors that have it.
#pragma once

// The kernels' reference is Eigen's SSE2 code (two doubles per packet); an
// AVX version keeps each lane's operations and their order (four lanes per
// instruction instead of two, and no fused multiply-add, which would round
// differently), so it computes the same values bit for bit with fewer
// instructions. Built only where the baseline is SSE2 without AVX; a build
// for AVX itself (-mavx) has Eigen's wider packets as its reference.
#if defined(__GNUC__) && defined(__x86_64__) && defined(__SSE2__) && !defined(__AVX__)
#define LINEA_FDM_AVX 1
#define LINEA_FDM_TARGET_AVX __attribute__((target("avx")))
#else
#define LINEA_FDM_AVX 0
#define LINEA_FDM_TARGET_AVX
#endif

namespace linea::fdm {

// True where the AVX versions may run (the processor and the system support it).
inline bool avx_available() {
#if LINEA_FDM_AVX
  return __builtin_cpu_supports("avx");
#else
  return false;
#endif
}

}  // namespace linea::fdm
