// Purely repulsive Hertzian contact between frictionless grains (contact_law = "hertz"), in the
// normalisation of O'Hern et al., PRE 68, 011306 (2003), V(r) = (eps/alpha) (1 - r/D_ij)^alpha
// with alpha = 5/2 and eps = K D_ij, the same normalisation the linear spring has at alpha = 2
// (contact/linear_spring.hpp):
//   F_ij = K (1 - r_ij/D_ij)^(3/2) theta(1 - r_ij/D_ij) r_hat_ij,
//   U_ij = (2/5) K D_ij (1 - r_ij/D_ij)^(5/2),   F = -dU/dr.
// K has the units of a force, as for the linear law (Params::K() = kappa, p = D_small = 1): at
// the relative overlap s = 1 - r/D_ij the linear law gives K s, this one K s^(3/2) (softer at
// the small overlaps of a packing at pressure p << K: s ~ (p/K)^(2/3) instead of p/K).
// dt is the linear law's (dt_frac * pi sqrt(m/2K)); the Hertzian contact is softer at every
// overlap s < 1, so its contact time is longer and that dt stays stable.
// Written once for every width (contact/simd.hpp), like the linear law.
#pragma once

#include <cmath>

#include "yieldscale/contact/simd.hpp"

namespace ys::contact {

struct HertzSpring {
  static constexpr const char* name = "hertz";
  double K = 1000.0;

  // F/r = K s sqrt(s) / r with s = 1 - r/D_ij, for a contact (0 < r < D_ij). s is clamped at 0:
  // r (1/D_ij) can round to just above 1 when r is within an ulp of D_ij, and sqrt would then
  // give NaN.
  template <class V>
  V f_over_r(V r, V inv_dij) const {
    using simd::max;
    using simd::sqrt;
    const V s = max(V(1.0) - r * inv_dij, V(0.0));
    return V(K) * s * sqrt(s) / r;
  }

  double force_over_r(double r, double dij) const { return f_over_r(r, 1.0 / dij); }

  double force(double r, double dij) const {
    if (r >= dij) return 0.0;
    const double s = 1.0 - r / dij;
    return K * s * std::sqrt(s);
  }

  double energy(double r, double dij) const {
    if (r >= dij) return 0.0;
    const double s = 1.0 - r / dij;
    return 0.4 * K * dij * s * s * std::sqrt(s);
  }
};

}  // namespace ys::contact
