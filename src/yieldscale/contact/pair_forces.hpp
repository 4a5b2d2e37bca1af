// The pair loop, written once for every contact law satisfying PairLaw (HOOMD PotentialPair
// habit). Walks the half neighbour list, applies Newton's third law, and reports the deepest
// overlap so the protocol can stop a trial whose overlap exceeds half a diameter.
#pragma once
#include <cmath>
#include <concepts>

#include "yieldscale/neighbor/neighbor_list.hpp"

namespace ys::contact {

template <class Law>
concept PairLaw = requires(const Law& law, double r, double dij) {
  { law.force_over_r(r, dij) } -> std::convertible_to<double>;
  { law.energy(r, dij) } -> std::convertible_to<double>;
};

struct ContactStats {
  double min_gap_ratio = 1.0;  // min over contacts of r_ij / D_ij (1 if no contact)
  double energy = 0.0;         // only when requested
  std::size_t n_contacts = 0;
};

// Overwrites sys.force with the contact forces of the current positions.
template <bool WithEnergy = false, int D, PairLaw Law>
ContactStats compute_contact_forces(System<D>& sys, const neighbor::NeighborList<D>& nl,
                                    const Law& law) {
  ContactStats st;
  const std::size_t n = sys.size();
  for (std::size_t i = 0; i < n; ++i) sys.force[i] = Vec<D>{};
  double min_ratio2 = 1.0;
  const Vec<D>* pos = sys.pos.data();
  const double* dia = sys.diameter.data();
  Vec<D>* frc = sys.force.data();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec<D> pi = pos[i];
    const double di = dia[i];
    Vec<D> fi{};
    for (std::uint32_t k = nl.offset[i]; k < nl.offset[i + 1]; ++k) {
      const std::uint32_t j = nl.j[k];
      const Vec<D> d = pos[j] + nl.shift[nl.image[k]] - pi;
      const double r2 = norm2(d);
      const double dij = 0.5 * (di + dia[j]);
      if (r2 >= dij * dij) continue;
      const double r = std::sqrt(r2);
      const Vec<D> f = d * law.force_over_r(r, dij);  // force on j
      fi -= f;
      frc[j] += f;
      const double ratio2 = r2 / (dij * dij);
      if (ratio2 < min_ratio2) min_ratio2 = ratio2;
      if constexpr (WithEnergy) {
        st.energy += law.energy(r, dij);
        ++st.n_contacts;
      }
    }
    frc[i] += fi;
  }
  st.min_gap_ratio = std::sqrt(min_ratio2);
  return st;
}

}  // namespace ys::contact
