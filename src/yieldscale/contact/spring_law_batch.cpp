// Per-width versions of spring_f_over_r (spring_law_batch.hpp) and the run-time dispatch.
// The AVX2 and AVX-512 versions are functions with a target attribute in this ordinary
// translation unit (no -m flags: nothing else here, and no header's inline function, is built for
// a wider ISA, so no such code can leak into the rest of the program). Only intrinsics are used
// inside them, and no FMA is enabled for the AVX2 version nor written in the AVX-512 one.
#include "yieldscale/contact/spring_law_batch.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <initializer_list>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#define YS_X86 1
#endif

namespace ys::contact {
namespace {

// One pair, the kernel's scalar arithmetic.
inline double one_pair(double r2, double d2, double inv_d, double K, double& min_ratio) {
  const bool contact = r2 < d2;
  const double r = std::sqrt(contact ? r2 : 1.0);
  if (!contact) return 0.0;
  const double ratio = r * inv_d;
  if (ratio < min_ratio) min_ratio = ratio;
  return K * (1.0 / r - inv_d);
}

double tail(const double* r2, const double* d2, const double* inv_d, double K, double* f,
            std::size_t q, std::size_t n, double min_ratio) {
  for (; q < n; ++q) f[q] = one_pair(r2[q], d2[q], inv_d[q], K, min_ratio);
  return min_ratio;
}

// The smallest of a vector register's lanes, stored to v[0, n).
double lane_min(const double* v, int n) {
  double m = v[0];
  for (int l = 1; l < n; ++l) m = v[l] < m ? v[l] : m;
  return m;
}

#if defined(YS_X86)
double batch_sse2(const double* r2, const double* d2, const double* inv_d, double K, double* f,
                  std::size_t n) {
  const __m128d Kv = _mm_set1_pd(K), one = _mm_set1_pd(1.0);
  __m128d mr = one;
  std::size_t q = 0;
  for (; q + 2 <= n; q += 2) {
    const __m128d x = _mm_loadu_pd(r2 + q), id = _mm_loadu_pd(inv_d + q);
    const __m128d contact = _mm_cmplt_pd(x, _mm_loadu_pd(d2 + q));
    const __m128d r = _mm_sqrt_pd(_mm_or_pd(_mm_and_pd(contact, x), _mm_andnot_pd(contact, one)));
    const __m128d ir = _mm_div_pd(one, r);
    _mm_storeu_pd(f + q, _mm_and_pd(contact, _mm_mul_pd(Kv, _mm_sub_pd(ir, id))));
    mr = _mm_min_pd(mr, _mm_or_pd(_mm_and_pd(contact, _mm_mul_pd(r, id)),
                                  _mm_andnot_pd(contact, one)));
  }
  double lanes[2];
  _mm_storeu_pd(lanes, mr);
  return tail(r2, d2, inv_d, K, f, q, n, lane_min(lanes, 2));
}

__attribute__((target("avx2"))) double batch_avx2(const double* r2, const double* d2,
                                                  const double* inv_d, double K, double* f,
                                                  std::size_t n) {
  const __m256d Kv = _mm256_set1_pd(K), one = _mm256_set1_pd(1.0);
  __m256d mr = one;
  std::size_t q = 0;
  for (; q + 4 <= n; q += 4) {
    const __m256d x = _mm256_loadu_pd(r2 + q), id = _mm256_loadu_pd(inv_d + q);
    const __m256d contact = _mm256_cmp_pd(x, _mm256_loadu_pd(d2 + q), _CMP_LT_OQ);
    const __m256d r = _mm256_sqrt_pd(_mm256_blendv_pd(one, x, contact));
    const __m256d ir = _mm256_div_pd(one, r);
    _mm256_storeu_pd(f + q, _mm256_and_pd(contact, _mm256_mul_pd(Kv, _mm256_sub_pd(ir, id))));
    mr = _mm256_min_pd(mr, _mm256_blendv_pd(one, _mm256_mul_pd(r, id), contact));
  }
  double lanes[4];
  _mm256_storeu_pd(lanes, mr);
  return tail(r2, d2, inv_d, K, f, q, n, lane_min(lanes, 4));
}

// GCC 12's AVX-512 intrinsics pass _mm512_undefined_pd() as the masked-off source, which
// -Wmaybe-uninitialized reports at every caller (GCC bug 105593, fixed in GCC 13).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
__attribute__((target("avx512f"))) double batch_avx512(const double* r2, const double* d2,
                                                       const double* inv_d, double K, double* f,
                                                       std::size_t n) {
  const __m512d Kv = _mm512_set1_pd(K), one = _mm512_set1_pd(1.0), zero = _mm512_setzero_pd();
  __m512d mr = one;
  std::size_t q = 0;
  for (; q + 8 <= n; q += 8) {
    const __m512d x = _mm512_loadu_pd(r2 + q), id = _mm512_loadu_pd(inv_d + q);
    const __mmask8 contact = _mm512_cmp_pd_mask(x, _mm512_loadu_pd(d2 + q), _CMP_LT_OQ);
    const __m512d r = _mm512_sqrt_pd(_mm512_mask_blend_pd(contact, one, x));
    const __m512d ir = _mm512_div_pd(one, r);
    _mm512_storeu_pd(f + q, _mm512_mask_blend_pd(contact, zero,
                                                 _mm512_mul_pd(Kv, _mm512_sub_pd(ir, id))));
    mr = _mm512_min_pd(mr, _mm512_mask_blend_pd(contact, one, _mm512_mul_pd(r, id)));
  }
  double lanes[8];
  _mm512_storeu_pd(lanes, mr);
  return tail(r2, d2, inv_d, K, f, q, n, lane_min(lanes, 8));
}
#pragma GCC diagnostic pop
#endif

using Batch = double (*)(const double*, const double*, const double*, double, double*,
                         std::size_t);

double batch_scalar(const double* r2, const double* d2, const double* inv_d, double K, double* f,
                    std::size_t n) {
  return tail(r2, d2, inv_d, K, f, 0, n, 1.0);
}

Batch batch_of(SimdWidth w) {
#if defined(YS_X86)
  switch (w) {
    case SimdWidth::avx512: return batch_avx512;
    case SimdWidth::avx2: return batch_avx2;
    case SimdWidth::sse2: return batch_sse2;
  }
#endif
  (void)w;
  return batch_scalar;
}

// The widest the CPU runs, or YS_SIMD (sse2, avx2, avx512: benchmarks and tests of the narrower
// paths; results are the same) when the CPU runs that one.
SimdWidth widest() {
  SimdWidth w = SimdWidth::sse2;
  if (simd_supported(SimdWidth::avx512)) w = SimdWidth::avx512;
  else if (simd_supported(SimdWidth::avx2)) w = SimdWidth::avx2;
  if (const char* env = std::getenv("YS_SIMD")) {
    for (SimdWidth c : {SimdWidth::sse2, SimdWidth::avx2, SimdWidth::avx512})
      if (std::strcmp(env, simd_name(c)) == 0) {
        if (simd_supported(c)) return c;
        std::fprintf(stderr, "yieldscale: YS_SIMD=%s: this CPU lacks it, using %s\n", env,
                     simd_name(w));
        return w;
      }
    std::fprintf(stderr, "yieldscale: YS_SIMD=%s: expected sse2, avx2 or avx512, using %s\n", env,
                 simd_name(w));
  }
  return w;
}

}  // namespace

bool simd_supported(SimdWidth w) {
#if defined(YS_X86)
  __builtin_cpu_init();
  switch (w) {
    case SimdWidth::avx512: return __builtin_cpu_supports("avx512f");
    case SimdWidth::avx2: return __builtin_cpu_supports("avx2");
    case SimdWidth::sse2: return true;
  }
#endif
  return w == SimdWidth::sse2;
}

SimdWidth simd_width() {
  static const SimdWidth w = widest();
  return w;
}

const char* simd_name(SimdWidth w) {
  switch (w) {
    case SimdWidth::avx512: return "avx512";
    case SimdWidth::avx2: return "avx2";
    case SimdWidth::sse2: return "sse2";
  }
  return "?";
}

double spring_f_over_r(const double* r2, const double* d2, const double* inv_d, double K,
                       double* f, std::size_t n) {
  static const Batch batch = batch_of(simd_width());
  return batch(r2, d2, inv_d, K, f, n);
}

double spring_f_over_r_at(SimdWidth w, const double* r2, const double* d2, const double* inv_d,
                          double K, double* f, std::size_t n) {
  return batch_of(w)(r2, d2, inv_d, K, f, n);
}

}  // namespace ys::contact
