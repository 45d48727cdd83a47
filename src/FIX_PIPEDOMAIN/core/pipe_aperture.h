// A pipe's aperture from its two ends and its bond's compression (Eqs. 3, 4 with the contact
// term of fix pipedomain), one pipe at a time and two at a time. The pair is what the fluid
// update runs: each pipe is a chain of dependent operations (two loads of positions, a square
// root, a division) that the processor can overlap for only a few pipes at once; in the two
// lanes of one SSE2 register two chains advance per instruction. Both give the same doubles:
// every operation is the same IEEE operation in the same order, and the minima and maxima
// are picked with the same operands first, so NaN and -0.0 come out as in std::min and
// std::max (tested bit for bit: tests/test_seepage.cpp).
#ifndef PIPEDOMAIN_PIPE_APERTURE_H
#define PIPEDOMAIN_PIPE_APERTURE_H

#include "seepage_law.h"

#include <algorithm>
#include <cmath>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace pipedomain {

// What a pipe's aperture is computed from: the vector from its first end to its second, its
// unloaded length L = R1 + R2, its bond's compression (>= 0; 0 without a bond) and its law.
struct PipeLoad {
  double dx, dy, length, compression;
  const ApertureLaw *law;
};

// One pipe. The contact stiffness kn (0: off) adds kn (L - d) where the ends overlap.
inline double pipe_aperture(const PipeLoad &p, double kn)
{
  const double dist = std::sqrt(p.dx * p.dx + p.dy * p.dy);
  const double force = kn == 0.0 ? p.compression
                                 : p.compression + kn * std::max(0.0, p.length - dist);
  return p.law->aperture(force, dist - p.length);
}

// Two pipes: out[i] is pipe_aperture(p[i], kn), the same doubles.
inline void pipe_aperture_pair(const PipeLoad &p0, const PipeLoad &p1, double kn, double out[2])
{
#if defined(__SSE2__)
  // lane 0 is p0, lane 1 is p1 (_mm_set_pd takes the high lane first)
  const __m128d zero = _mm_setzero_pd();
  const __m128d dx = _mm_set_pd(p1.dx, p0.dx), dy = _mm_set_pd(p1.dy, p0.dy);
  const __m128d len = _mm_set_pd(p1.length, p0.length);
  const __m128d dist = _mm_sqrt_pd(_mm_add_pd(_mm_mul_pd(dx, dx), _mm_mul_pd(dy, dy)));
  __m128d force = _mm_set_pd(p1.compression, p0.compression);
  // std::max(0.0, x) is (0.0 < x) ? x : 0.0, which _mm_max_pd(x, 0.0) is (NaN gives 0.0)
  if (kn != 0.0)
    force = _mm_add_pd(force, _mm_mul_pd(_mm_set1_pd(kn), _mm_max_pd(_mm_sub_pd(len, dist), zero)));
  const __m128d gap = _mm_sub_pd(dist, len);
  const ApertureLaw &l0 = *p0.law, &l1 = *p1.law;
  const __m128d a0 = _mm_set_pd(l1.a0, l0.a0), f0 = _mm_set_pd(l1.f0, l0.f0);
  const __m128d open = _mm_add_pd(a0, _mm_mul_pd(_mm_set_pd(l1.lambda, l0.lambda), gap));
  const __m128d shut = _mm_div_pd(_mm_mul_pd(a0, f0), _mm_add_pd(force, f0));
  const __m128d compressed = _mm_cmpgt_pd(force, zero); // ApertureLaw: by_law[force > 0.0]
  const __m128d a = _mm_or_pd(_mm_and_pd(compressed, shut), _mm_andnot_pd(compressed, open));
  // std::max(a, 0.0) is (a < 0.0) ? 0.0 : a, which _mm_max_pd(0.0, a) is (NaN stays NaN);
  // std::min(m, amax) is (amax < m) ? amax : m, which _mm_min_pd(amax, m) is
  const __m128d capped = _mm_min_pd(_mm_set_pd(l1.amax, l0.amax), _mm_max_pd(zero, a));
  _mm_storeu_pd(out, capped);
#else
  out[0] = pipe_aperture(p0, kn);
  out[1] = pipe_aperture(p1, kn);
#endif
}

} // namespace pipedomain

#endif
