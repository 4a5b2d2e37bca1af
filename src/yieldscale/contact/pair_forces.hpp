// The pair loop, written once for every contact law satisfying PairLaw (HOOMD PotentialPair
// habit). Walks the half neighbour list, applies Newton's third law, and reports the deepest
// overlap so the protocol can stop a trial whose overlap exceeds half a diameter.
// The separation is formed as (x_j - x_i) + shift: image-0 pairs (most of them) add an exact
// zero, and the result is bitwise antisymmetric in (i, j).
#pragma once
#include <cmath>
#include <concepts>

#include "yieldscale/contact/contact_law.hpp"
#include "yieldscale/contact/simd.hpp"
#include "yieldscale/neighbor/neighbor_list.hpp"

namespace ys::contact {

// A contact law (contact/linear_spring.hpp is the model): F/r written once as a member template
// f_over_r(r, 1/D_ij) over double and the vector types of contact/simd.hpp (so that the engine's
// kernel instantiates it at every width, contact/pair_kernel.hpp), force_over_r(r, D_ij) =
// f_over_r(r, 1/D_ij), and the pair energy.
template <class Law>
concept PairLaw = requires(const Law& law, double r, double dij) {
  { law.template f_over_r<double>(r, 1.0 / dij) } -> std::same_as<double>;
#if defined(__SSE2__)
  { law.template f_over_r<simd::D2>(simd::D2(r), simd::D2(dij)) } -> std::same_as<simd::D2>;
#endif
  { law.force_over_r(r, dij) } -> std::convertible_to<double>;
  { law.energy(r, dij) } -> std::convertible_to<double>;
};

struct ContactStats {
  double min_gap_ratio = 1.0;  // min over contacts of r_ij / D_ij (1 if no contact)
  double energy = 0.0;         // only when requested
  std::size_t n_contacts = 0;
};

// Row i of the half list: adds the pair forces to frc[j] (j > i) and returns the force on i
// from its row. After the call frc[i] + result is i's final force, since rows before i have all
// been done (ShearSim fuses the second half kick there). min_ratio2 takes min(r^2 / D_ij^2).
// Only contacts evaluate the law (its sqrt and divisions dominate the step).
template <bool WithEnergy = false, int D, PairLaw Law>
inline Vec<D> row_force(std::size_t i, const Vec<D>* pos, const double* dia, Vec<D>* frc,
                        const neighbor::NeighborList<D>& nl, const Law& law, double& min_ratio2,
                        ContactStats* st = nullptr) {
  const Vec<D> pi = pos[i];
  const double di = dia[i];
  Vec<D> fi{};
  for (std::uint32_t k = nl.offset[i]; k < nl.offset[i + 1]; ++k) {
    const std::uint32_t j = nl.j[k];
    const Vec<D> d = (pos[j] - pi) + nl.shift[nl.image[k]];
    const double r2 = norm2(d);
    const double dij = 0.5 * (di + dia[j]);
    if (r2 >= dij * dij) continue;
    const double r = std::sqrt(r2);
    const Vec<D> f = d * law.f_over_r(r, 1.0 / dij);  // force on j (= force_over_r(r, dij))
    fi -= f;
    frc[j] += f;
    const double ratio2 = r2 / (dij * dij);
    if (ratio2 < min_ratio2) min_ratio2 = ratio2;
    if constexpr (WithEnergy) {
      st->energy += law.energy(r, dij);
      ++st->n_contacts;
    }
  }
  return fi;
}

// Overwrites sys.force with the contact forces of the current positions.
template <bool WithEnergy = false, int D, PairLaw Law>
ContactStats compute_contact_forces(System<D>& sys, const neighbor::NeighborList<D>& nl,
                                    const Law& law) {
  ContactStats st;
  const std::size_t n = sys.size();
  for (std::size_t i = 0; i < n; ++i) sys.force[i] = Vec<D>{};
  double min_ratio2 = 1.0;
  Vec<D>* frc = sys.force.data();
  for (std::size_t i = 0; i < n; ++i)
    frc[i] += row_force<WithEnergy>(i, sys.pos.data(), sys.diameter.data(), frc, nl, law,
                                    min_ratio2, &st);
  st.min_gap_ratio = std::sqrt(min_ratio2);
  return st;
}

// The same for the law chosen at run time (contact_law; ShearSim::law()).
template <bool WithEnergy = false, int D>
ContactStats compute_contact_forces(System<D>& sys, const neighbor::NeighborList<D>& nl,
                                    const ContactLaw& law) {
  return std::visit([&](const auto& l) { return compute_contact_forces<WithEnergy>(sys, nl, l); },
                    law);
}

}  // namespace ys::contact
