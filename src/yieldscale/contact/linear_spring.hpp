// Purely repulsive linear spring between frictionless grains (O'Hern et al., PRE 68, 011306
// (2003); Clark et al., App. A, Eq. for F^c_ij):
//   F_ij = K (1 - r_ij/D_ij) theta(1 - r_ij/D_ij) r_hat_ij,   U_ij = (K D_ij / 2) (1 - r_ij/D_ij)^2
// with D_ij the mean diameter and the force on i pointing away from j. The paper also writes
// K (D_ij/r_ij - 1); docs/protocol.md fixes the linear-in-overlap form used here, and
// tests/contact pins it. Grain-grain, grain-wall and grain-plate contacts all use this law.
#pragma once

namespace ys::contact {

struct LinearSpring {
  double K = 1000.0;  // kappa p D^(d-1); p = D = 1 in simulation units

  // Force magnitude divided by r, so that F_vec = -f_over_r * (x_j - x_i) on i.
  // Requires r2 < dij^2 and r2 > 0.
  double force_over_r(double r, double dij) const { return K * (1.0 / r - 1.0 / dij); }

  // The same with 1/r and 1/D_ij given (the engine caches 1/D_ij per pair at neighbour rebuilds,
  // contact/pair_kernel.hpp): bitwise force_over_r(r, dij) when inv_r = 1/r, inv_dij = 1/dij.
  double force_over_r_inv(double inv_r, double inv_dij) const { return K * (inv_r - inv_dij); }

  double force(double r, double dij) const { return r < dij ? K * (1.0 - r / dij) : 0.0; }

  double energy(double r, double dij) const {
    if (r >= dij) return 0.0;
    const double s = 1.0 - r / dij;
    return 0.5 * K * dij * s * s;
  }
};

}  // namespace ys::contact
