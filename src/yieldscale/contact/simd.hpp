// Small vector types over which a contact law is written once (contact/linear_spring.hpp,
// contact/hertz_spring.hpp) and instantiated at every width the engine runs: double (the
// reference loop, scalar tails), D2 = __m128d (SSE2: the fused pass A), D4 = __m256d (AVX2) and
// D8 = __m512d (AVX-512: the batched law stage, contact/spring_law_batch.cpp).
//
// A law may use: construction from a double (broadcast), + - * /, sqrt, max, min. Each is one
// correctly rounded IEEE operation at every width (no multiply-add is ever contracted: we write
// no FMA and build without -ffast-math or -mfma), so every width gives bitwise the numbers of the
// scalar law, which is what the engine-against-reference test checks (tests/contact).
// max and min follow the x86 rule at every width, including double: max(a, b) = a > b ? a : b,
// min(a, b) = a < b ? a : b (the second operand when either is NaN).
// The kernel itself also uses load, store, the comparison a < b (a mask) and select(mask, a, b).
//
// Why our own types and not std::experimental::simd (GCC 12 has it): its native ABI follows the
// translation unit's -m flags, so using AVX2 or AVX-512 at run time would need TUs built with
// -mavx2 / -mavx512f, where every inline function they emit (std::min, a law's scalar member...)
// could be the copy the linker keeps for the whole program (an illegal instruction on a CPU
// without them). Here the AVX2 and AVX-512 operations carry their own target attribute, the
// program is built for the baseline, and only functions that also carry the attribute (the
// batched stage, after the run-time check) can inline them.
//
// The D4 / D8 operations are plain inline functions (not always_inline): a law's member template
// instantiated for D4 is itself baseline code, so GCC may inline the operations into it only once
// it is inlined into a target function; the batched stage is marked flatten for that
// (spring_law_batch.cpp; tests/perf times it).
#pragma once
#include <cmath>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#define YS_SIMD_X86 1
#endif

namespace ys::contact::simd {

// Scalar: the reference loop's and every tail's arithmetic.
inline double sqrt(double x) { return std::sqrt(x); }
inline double max(double a, double b) { return a > b ? a : b; }
inline double min(double a, double b) { return a < b ? a : b; }
inline double select(bool m, double a, double b) { return m ? a : b; }

#if defined(__SSE2__)
struct D2 {
  static constexpr int lanes = 2;
  __m128d v;
  D2() = default;
  D2(__m128d x) : v(x) {}              // NOLINT: implicit by design
  D2(double x) : v(_mm_set1_pd(x)) {}  // NOLINT
  static D2 load(const double* p) { return _mm_loadu_pd(p); }
  void store(double* p) const { _mm_storeu_pd(p, v); }
};
struct M2 {  // mask: all-ones lanes where true
  __m128d m;
};
inline D2 operator+(D2 a, D2 b) { return _mm_add_pd(a.v, b.v); }
inline D2 operator-(D2 a, D2 b) { return _mm_sub_pd(a.v, b.v); }
inline D2 operator*(D2 a, D2 b) { return _mm_mul_pd(a.v, b.v); }
inline D2 operator/(D2 a, D2 b) { return _mm_div_pd(a.v, b.v); }
inline D2 sqrt(D2 a) { return _mm_sqrt_pd(a.v); }
inline D2 max(D2 a, D2 b) { return _mm_max_pd(a.v, b.v); }
inline D2 min(D2 a, D2 b) { return _mm_min_pd(a.v, b.v); }
inline M2 operator<(D2 a, D2 b) { return {_mm_cmplt_pd(a.v, b.v)}; }
inline D2 select(M2 m, D2 a, D2 b) {
  return _mm_or_pd(_mm_and_pd(m.m, a.v), _mm_andnot_pd(m.m, b.v));
}
// select(m, a, +0): one AND (a non-contact's force is +0).
inline D2 select_zero(M2 m, D2 a) { return _mm_and_pd(m.m, a.v); }
#endif

#if defined(YS_SIMD_X86)
#define YS_AVX2 __attribute__((target("avx2")))
struct D4 {
  static constexpr int lanes = 4;
  __m256d v;
  D4() = default;
  YS_AVX2 D4(__m256d x) : v(x) {}                 // NOLINT
  YS_AVX2 D4(double x) : v(_mm256_set1_pd(x)) {}  // NOLINT
  YS_AVX2 static D4 load(const double* p) { return _mm256_loadu_pd(p); }
  YS_AVX2 void store(double* p) const { _mm256_storeu_pd(p, v); }
};
struct M4 {
  __m256d m;
};
YS_AVX2 inline D4 operator+(D4 a, D4 b) { return _mm256_add_pd(a.v, b.v); }
YS_AVX2 inline D4 operator-(D4 a, D4 b) { return _mm256_sub_pd(a.v, b.v); }
YS_AVX2 inline D4 operator*(D4 a, D4 b) { return _mm256_mul_pd(a.v, b.v); }
YS_AVX2 inline D4 operator/(D4 a, D4 b) { return _mm256_div_pd(a.v, b.v); }
YS_AVX2 inline D4 sqrt(D4 a) { return _mm256_sqrt_pd(a.v); }
YS_AVX2 inline D4 max(D4 a, D4 b) { return _mm256_max_pd(a.v, b.v); }
YS_AVX2 inline D4 min(D4 a, D4 b) { return _mm256_min_pd(a.v, b.v); }
YS_AVX2 inline M4 operator<(D4 a, D4 b) { return {_mm256_cmp_pd(a.v, b.v, _CMP_LT_OQ)}; }
YS_AVX2 inline D4 select(M4 m, D4 a, D4 b) { return _mm256_blendv_pd(b.v, a.v, m.m); }
YS_AVX2 inline D4 select_zero(M4 m, D4 a) { return _mm256_and_pd(m.m, a.v); }
#undef YS_AVX2

// GCC 12's AVX-512 intrinsics pass _mm512_undefined_pd() as the masked-off source, which
// -Wmaybe-uninitialized reports at every caller (GCC bug 105593, fixed in GCC 13).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#define YS_AVX512 __attribute__((target("avx512f")))
struct D8 {
  static constexpr int lanes = 8;
  __m512d v;
  D8() = default;
  YS_AVX512 D8(__m512d x) : v(x) {}                 // NOLINT
  YS_AVX512 D8(double x) : v(_mm512_set1_pd(x)) {}  // NOLINT
  YS_AVX512 static D8 load(const double* p) { return _mm512_loadu_pd(p); }
  YS_AVX512 void store(double* p) const { _mm512_storeu_pd(p, v); }
};
struct M8 {
  __mmask8 m;
};
YS_AVX512 inline D8 operator+(D8 a, D8 b) { return _mm512_add_pd(a.v, b.v); }
YS_AVX512 inline D8 operator-(D8 a, D8 b) { return _mm512_sub_pd(a.v, b.v); }
YS_AVX512 inline D8 operator*(D8 a, D8 b) { return _mm512_mul_pd(a.v, b.v); }
YS_AVX512 inline D8 operator/(D8 a, D8 b) { return _mm512_div_pd(a.v, b.v); }
YS_AVX512 inline D8 sqrt(D8 a) { return _mm512_sqrt_pd(a.v); }
YS_AVX512 inline D8 max(D8 a, D8 b) { return _mm512_max_pd(a.v, b.v); }
YS_AVX512 inline D8 min(D8 a, D8 b) { return _mm512_min_pd(a.v, b.v); }
YS_AVX512 inline M8 operator<(D8 a, D8 b) { return {_mm512_cmp_pd_mask(a.v, b.v, _CMP_LT_OQ)}; }
YS_AVX512 inline D8 select(M8 m, D8 a, D8 b) { return _mm512_mask_blend_pd(m.m, b.v, a.v); }
YS_AVX512 inline D8 select_zero(M8 m, D8 a) { return _mm512_maskz_mov_pd(m.m, a.v); }
#undef YS_AVX512
#pragma GCC diagnostic pop
#endif

}  // namespace ys::contact::simd
