// The batched law stage (spring_law_batch.hpp), written once over the vector types of
// contact/simd.hpp and instantiated per width and per law, and the choice of the default width.
// The AVX2 and AVX-512 instances are functions with a target attribute in this ordinary
// translation unit (no -m flags: nothing else here, and no header's inline function, is built for
// a wider ISA, so no such code can leak into the rest of the program). They are marked flatten so
// that the law's f_over_r and the vector operations it calls are inlined into them (simd.hpp).
// No FMA is enabled for the AVX2 version nor written in the AVX-512 one.
#include "yieldscale/contact/spring_law_batch.hpp"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <initializer_list>

#include "yieldscale/contact/contact_law.hpp"
#include "yieldscale/contact/simd.hpp"

namespace ys::contact {
namespace {

// The stage at vector type V (double: one pair at a time, also every tail). The law by value: a
// local copy, so its constants are not reloaded after every store to f (which could alias them).
template <class V, class Law>
inline double run(const Law law, const double* r2, const double* d2, const double* inv_d, double* f,
                  std::size_t& q, std::size_t n, double min_ratio) {
  using simd::min;
  using simd::select;
  using simd::sqrt;
  constexpr std::size_t lanes = [] {
    if constexpr (std::is_same_v<V, double>) return 1;
    else return V::lanes;
  }();
  auto load = [](const double* p) {
    if constexpr (std::is_same_v<V, double>) return *p;
    else return V::load(p);
  };
  const V one(1.0);
  V mr(one);
  for (; q + lanes <= n; q += lanes) {
    const V x = load(r2 + q), id = load(inv_d + q);
    const auto contact = x < load(d2 + q);
    const V r = sqrt(select(contact, x, one));  // non-contacts: r = 1 (finite), masked out below
    const V fq = law.f_over_r(r, id);
    mr = min(mr, select(contact, r * id, one));
    if constexpr (std::is_same_v<V, double>) {
      f[q] = contact ? fq : 0.0;
    } else {
      simd::select_zero(contact, fq).store(f + q);
    }
  }
  double lane[lanes];
  if constexpr (std::is_same_v<V, double>) lane[0] = mr;
  else mr.store(lane);
  for (std::size_t l = 0; l < lanes; ++l) min_ratio = lane[l] < min_ratio ? lane[l] : min_ratio;
  return min_ratio;
}

template <class Law>
double batch_scalar(const Law& law, const double* r2, const double* d2, const double* inv_d,
                    double* f, std::size_t n) {
  std::size_t q = 0;
  return run<double>(law, r2, d2, inv_d, f, q, n, 1.0);
}

#if defined(YS_SIMD_X86)
template <class Law>
[[gnu::flatten]] double batch_sse2(const Law& law, const double* r2, const double* d2,
                                   const double* inv_d, double* f, std::size_t n) {
  std::size_t q = 0;
  const double m = run<simd::D2>(law, r2, d2, inv_d, f, q, n, 1.0);
  return run<double>(law, r2, d2, inv_d, f, q, n, m);
}

template <class Law>
[[gnu::flatten]] __attribute__((target("avx2"))) double batch_avx2(const Law& law, const double* r2,
                                                                   const double* d2,
                                                                   const double* inv_d, double* f,
                                                                   std::size_t n) {
  std::size_t q = 0;
  const double m = run<simd::D4>(law, r2, d2, inv_d, f, q, n, 1.0);
  return run<double>(law, r2, d2, inv_d, f, q, n, m);
}

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"  // GCC bug 105593 (simd.hpp)
template <class Law>
[[gnu::flatten]] __attribute__((target("avx512f"))) double batch_avx512(const Law& law,
                                                                        const double* r2,
                                                                        const double* d2,
                                                                        const double* inv_d,
                                                                        double* f, std::size_t n) {
  std::size_t q = 0;
  const double m = run<simd::D8>(law, r2, d2, inv_d, f, q, n, 1.0);
  return run<double>(law, r2, d2, inv_d, f, q, n, m);
}
#pragma GCC diagnostic pop
#endif

SimdWidth from_env() {
  const SimdWidth w = simd_widest();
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
#if defined(YS_SIMD_X86)
  __builtin_cpu_init();
  switch (w) {
    case SimdWidth::avx512:
      return __builtin_cpu_supports("avx512f");
    case SimdWidth::avx2:
      return __builtin_cpu_supports("avx2");
    case SimdWidth::sse2:
      return true;
  }
#endif
  return w == SimdWidth::sse2;
}

SimdWidth simd_widest() {
  if (simd_supported(SimdWidth::avx512)) return SimdWidth::avx512;
  if (simd_supported(SimdWidth::avx2)) return SimdWidth::avx2;
  return SimdWidth::sse2;
}

SimdWidth simd_default() {
  static const SimdWidth w = from_env();
  return w;
}

SimdWidth simd_width() { return simd_default(); }

const char* simd_name(SimdWidth w) {
  switch (w) {
    case SimdWidth::avx512:
      return "avx512";
    case SimdWidth::avx2:
      return "avx2";
    case SimdWidth::sse2:
      return "sse2";
  }
  return "?";
}

template <class Law>
double law_f_over_r(SimdWidth w, const Law& law, const double* r2, const double* d2,
                    const double* inv_d, double* f, std::size_t n) {
#if defined(YS_SIMD_X86)
  switch (w) {
    case SimdWidth::avx512:
      return batch_avx512(law, r2, d2, inv_d, f, n);
    case SimdWidth::avx2:
      return batch_avx2(law, r2, d2, inv_d, f, n);
    case SimdWidth::sse2:
      return batch_sse2(law, r2, d2, inv_d, f, n);
  }
#endif
  (void)w;
  return batch_scalar(law, r2, d2, inv_d, f, n);
}

// One line per law (each alternative of ContactLaw, contact_law.hpp).
template double law_f_over_r<LinearSpring>(SimdWidth, const LinearSpring&, const double*,
                                           const double*, const double*, double*, std::size_t);
template double law_f_over_r<HertzSpring>(SimdWidth, const HertzSpring&, const double*,
                                          const double*, const double*, double*, std::size_t);

double spring_f_over_r_at(SimdWidth w, const double* r2, const double* d2, const double* inv_d,
                          double K, double* f, std::size_t n) {
  return law_f_over_r(w, LinearSpring{K}, r2, d2, inv_d, f, n);
}

double spring_f_over_r(const double* r2, const double* d2, const double* inv_d, double K, double* f,
                       std::size_t n) {
  return law_f_over_r(simd_default(), LinearSpring{K}, r2, d2, inv_d, f, n);
}

}  // namespace ys::contact
