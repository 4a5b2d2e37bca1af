// All-pairs reference half list: every pair and periodic image within the cutoff (and, with
// pair_skin >= 0, within D_ij + pair_skin). O(N^2); tests compare the cell list against it
// (Cabana habit).
#pragma once
#include "yieldscale/neighbor/neighbor_list.hpp"

namespace ys::neighbor {

template <int D>
void build_brute_force(const System<D>& sys, double cutoff, NeighborList<D>& nl,
                       double pair_skin = -1.0) {
  const std::size_t n = sys.size();
  nl.cutoff = cutoff;
  nl.pair_skin = pair_skin;
  nl.set_shifts(sys.box);
  nl.offset.assign(n + 1, 0);
  nl.j.clear();
  nl.image.clear();
  const double rc2 = cutoff * cutoff;
  for (std::size_t i = 0; i < n; ++i) {
    nl.offset[i] = static_cast<std::uint32_t>(nl.j.size());
    for (std::size_t k = i + 1; k < n; ++k) {
      if (!interacting(sys.kind[i], sys.kind[k])) continue;
      for (int c = 0; c < NeighborList<D>::n_codes; ++c) {
        if (!NeighborList<D>::valid_code(sys.box, c)) continue;
        const Vec<D> d = sys.pos[k] + nl.shift[c] - sys.pos[i];
        const double dij = pair_skin >= 0.0 ? 0.5 * (sys.diameter[i] + sys.diameter[k]) : 0.0;
        if (within(norm2(d), rc2, dij, pair_skin)) {
          nl.j.push_back(static_cast<std::uint32_t>(k));
          nl.image.push_back(static_cast<std::uint8_t>(c));
        }
      }
    }
  }
  nl.offset[n] = static_cast<std::uint32_t>(nl.j.size());
}

}  // namespace ys::neighbor
