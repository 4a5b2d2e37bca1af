// Purely repulsive linear spring between frictionless grains (O'Hern et al., PRE 68, 011306
// (2003); Clark et al., App. A, Eq. for F^c_ij):
//   F_ij = K (1 - r_ij/D_ij) theta(1 - r_ij/D_ij) r_hat_ij,   U_ij = (K D_ij / 2) (1 - r_ij/D_ij)^2
// with D_ij the mean diameter and the force on i pointing away from j. The paper also writes
// K (D_ij/r_ij - 1); docs/protocol.md fixes the linear-in-overlap form used here, and
// tests/contact pins it. Grain-grain, grain-wall and grain-plate contacts all use this law
// (contact_law = "linear", the default; contact/contact_law.hpp).
//
// A contact law is written once, as f_over_r over any of the vector types of contact/simd.hpp
// (double included): the reference loop (contact/pair_forces.hpp), the engine's fused pass A
// and every width of its batched stage (contact/pair_kernel.hpp, spring_law_batch.cpp)
// instantiate this one function (the PairLaw concept, contact/pair_forces.hpp).
#pragma once

#include "yieldscale/contact/simd.hpp"

namespace ys::contact {

struct LinearSpring {
  static constexpr const char* name = "linear";
  double K = 1000.0;  // kappa p D^(d-1); p = D = 1 in simulation units

  // Force magnitude over r, F/r, for a contact (0 < r < D_ij) given r and 1/D_ij (the engine
  // caches 1/D_ij per pair at neighbour rebuilds). V: double or a vector type of simd.hpp.
  template <class V>
  V f_over_r(V r, V inv_dij) const {
    return V(K) * (V(1.0) / r - inv_dij);
  }

  // F/r from r and D_ij, so that F_vec = -force_over_r * (x_j - x_i) on i: f_over_r(r, 1/dij).
  // Requires r2 < dij^2 and r2 > 0.
  double force_over_r(double r, double dij) const { return f_over_r(r, 1.0 / dij); }

  double force(double r, double dij) const { return r < dij ? K * (1.0 - r / dij) : 0.0; }

  double energy(double r, double dij) const {
    if (r >= dij) return 0.0;
    const double s = 1.0 - r / dij;
    return 0.5 * K * dij * s * s;
  }
};

}  // namespace ys::contact
