// A contact law's f/r over a contiguous batch of pairs, the divider-bound stage of the engine's
// pass A (contact/pair_kernel.hpp gathers the separations, this stage turns r^2 into f/r):
//   f[q] = r2[q] < d2[q] ? law.f_over_r(sqrt(r2[q]), inv_d[q]) : +0,
// returning the smallest sqrt(r2[q]) inv_d[q] over the contacts (1 if none; NaN r^2 count as no
// contact, as in the kernel). The batch is contiguous, so it runs at a wide vector width (AVX-512,
// AVX2 or SSE2). The stage is written once (spring_law_batch.cpp) over the vector types of
// contact/simd.hpp, and so is the law: sqrt, division, subtraction, multiplication, max and min
// are correctly rounded IEEE operations at every width and no multiply-add is contracted, so
// every width gives bitwise the same numbers (tests/contact).
//
// The width is an explicit argument. simd_default() is what a new kernel uses: the widest the
// CPU runs, or the environment variable YS_SIMD = sse2 | avx2 | avx512 (a user override, read
// once; a width the CPU lacks falls back to the widest with a message); tests and benchmarks set
// a kernel's width directly (PairKernel::set_simd, ShearSim::set_simd).
#pragma once
#include <cstddef>

namespace ys::contact {

// Widths compiled into the engine.
enum class SimdWidth { sse2, avx2, avx512 };

bool simd_supported(SimdWidth w);
SimdWidth simd_widest();   // the widest this CPU runs
SimdWidth simd_default();  // YS_SIMD if set and supported, else simd_widest()
SimdWidth simd_width();    // = simd_default() (the name earlier code used)
const char* simd_name(SimdWidth w);

// The batch at width w (simd_supported(w) must hold). Defined for the laws instantiated in
// spring_law_batch.cpp (each alternative of contact::ContactLaw).
template <class Law>
double law_f_over_r(SimdWidth w, const Law& law, const double* r2, const double* d2,
                    const double* inv_d, double* f, std::size_t n);

// The linear spring's batch (LinearSpring{K}) at width w, and at simd_default().
double spring_f_over_r_at(SimdWidth w, const double* r2, const double* d2, const double* inv_d,
                          double K, double* f, std::size_t n);
double spring_f_over_r(const double* r2, const double* d2, const double* inv_d, double K, double* f,
                       std::size_t n);

}  // namespace ys::contact
