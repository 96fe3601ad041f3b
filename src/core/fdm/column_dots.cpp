// dots_with(): the dot products of many columns with one vector, summed as Eigen sums a dot product.
#include "core/fdm/column_dots.h"

#include <algorithm>

#include "core/bspline/avx_dispatch.h"

#if LINEA_AVX
#include <immintrin.h>
#endif

namespace linea::fdm {

namespace {

using Index = Eigen::Index;

#if LINEA_AVX
// dots_with on AVX (SSE2's two-double packets are the reference, n >= 4):
// one four-lane accumulator holds both of Eigen's packet accumulators (the
// even packets in its low half, the odd ones in its high half), so each
// lane adds the same products in the same order; the halves are then
// joined as Eigen joins its two.
LINEA_TARGET_AVX void dots_with_avx(const double* a, Index stride, Index count,
                                        const double* b, Index n, double* out) {
  const Index end2 = (n / 4) * 4;
  const Index end1 = (n / 2) * 2;
  constexpr int kBlock = 4;
  for (Index first = 0; first < count; first += kBlock) {
    const int width = static_cast<int>(std::min<Index>(kBlock, count - first));
    const double* col[kBlock];
    for (int q = 0; q < kBlock; ++q) col[q] = a + (first + std::min(q, width - 1)) * stride;
    __m256d r[kBlock];
    {
      const __m256d b0 = _mm256_loadu_pd(b);
      for (int q = 0; q < kBlock; ++q) r[q] = _mm256_mul_pd(_mm256_loadu_pd(col[q]), b0);
    }
    for (Index i = 4; i < end2; i += 4) {
      const __m256d bi = _mm256_loadu_pd(b + i);
      for (int q = 0; q < kBlock; ++q)
        r[q] = _mm256_add_pd(r[q], _mm256_mul_pd(_mm256_loadu_pd(col[q] + i), bi));
    }
    for (int q = 0; q < width; ++q) {
      __m128d joined =
          _mm_add_pd(_mm256_castpd256_pd128(r[q]), _mm256_extractf128_pd(r[q], 1));
      if (end1 > end2)
        joined = _mm_add_pd(joined, _mm_mul_pd(_mm_loadu_pd(col[q] + end2), _mm_loadu_pd(b + end2)));
      double sum = _mm_cvtsd_f64(_mm_add_sd(joined, _mm_unpackhi_pd(joined, joined)));
      for (Index i = end1; i < n; ++i) sum = sum + col[q][i] * b[i];
      out[first + q] = sum;
    }
  }
}
#endif

}  // namespace

void dots_with(const double* a, Index stride, Index count, const double* b, Index n,
               double* out) {
  namespace ei = Eigen::internal;
  using Packet = ei::packet_traits<double>::type;
  constexpr Index P = ei::packet_traits<double>::size;
  if (!ei::packet_traits<double>::Vectorizable || n < 2 * P) {
    const Eigen::Map<const Eigen::VectorXd> bv(b, n);
    for (Index q = 0; q < count; ++q)
      out[q] = Eigen::Map<const Eigen::VectorXd>(a + q * stride, n).dot(bv);
    return;
  }
#if LINEA_AVX
  if (bspline::avx_available()) {
    dots_with_avx(a, stride, count, b, n, out);
    return;
  }
#endif
  const Index end2 = (n / (2 * P)) * (2 * P);
  const Index end1 = (n / P) * P;
  constexpr int kBlock = 4;
  for (Index first = 0; first < count; first += kBlock) {
    const int width = static_cast<int>(std::min<Index>(kBlock, count - first));
    const double* col[kBlock];
    for (int q = 0; q < kBlock; ++q) col[q] = a + (first + std::min(q, width - 1)) * stride;
    Packet r0[kBlock], r1[kBlock];
    {
      const Packet b0 = ei::ploadu<Packet>(b), b1 = ei::ploadu<Packet>(b + P);
      for (int q = 0; q < kBlock; ++q) {
        r0[q] = ei::pmul(ei::ploadu<Packet>(col[q]), b0);
        r1[q] = ei::pmul(ei::ploadu<Packet>(col[q] + P), b1);
      }
    }
    for (Index i = 2 * P; i < end2; i += 2 * P) {
      const Packet b0 = ei::ploadu<Packet>(b + i), b1 = ei::ploadu<Packet>(b + i + P);
      for (int q = 0; q < kBlock; ++q) {
        r0[q] = ei::padd(r0[q], ei::pmul(ei::ploadu<Packet>(col[q] + i), b0));
        r1[q] = ei::padd(r1[q], ei::pmul(ei::ploadu<Packet>(col[q] + i + P), b1));
      }
    }
    for (int q = 0; q < width; ++q) {
      Packet r = ei::padd(r0[q], r1[q]);
      if (end1 > end2)
        r = ei::padd(r, ei::pmul(ei::ploadu<Packet>(col[q] + end2), ei::ploadu<Packet>(b + end2)));
      double sum = ei::predux(r);
      for (Index i = end1; i < n; ++i) sum = sum + col[q][i] * b[i];
      out[first + q] = sum;
    }
  }
}

}  // namespace linea::fdm
