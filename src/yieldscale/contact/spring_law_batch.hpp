// The linear spring's f/r over a contiguous batch of pairs, the divider-bound stage of the engine's
// pass A (contact/pair_kernel.hpp gathers the separations, this stage turns r^2 into f/r):
//   f[q] = r2[q] < d2[q] ? K (1 / sqrt(r2[q]) - inv_d[q]) : +0,
// returning the smallest sqrt(r2[q]) inv_d[q] over the contacts (1 if none; NaN r^2 count as no
// contact, as in the kernel). The batch is contiguous, so it runs at the widest vector width the
// CPU has (AVX-512, AVX2 or SSE2, picked once at run time). sqrt, division, subtraction,
// multiplication and min are correctly rounded IEEE operations at every width and no multiply-add
// is contracted, so every width gives bitwise the same numbers (tests/contact).
#pragma once
#include <cstddef>

namespace ys::contact {

// Widths compiled into the engine, widest first; the dispatcher takes the widest the CPU runs.
enum class SimdWidth { sse2, avx2, avx512 };

double spring_f_over_r(const double* r2, const double* d2, const double* inv_d, double K,
                       double* f, std::size_t n);

// The same at a given width (tests compare them; simd_supported(w) must hold).
bool simd_supported(SimdWidth w);
double spring_f_over_r_at(SimdWidth w, const double* r2, const double* d2, const double* inv_d,
                          double K, double* f, std::size_t n);
SimdWidth simd_width();  // the one spring_f_over_r uses
const char* simd_name(SimdWidth w);

}  // namespace ys::contact
