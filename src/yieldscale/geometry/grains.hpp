// The grains of every geometry: bidisperse diameters, the sparse random start and their masses
// and drags (docs/protocol.md "Protocol (one trial)" step 1).
#pragma once
#include <vector>

#include "yieldscale/core/rng.hpp"
#include "yieldscale/core/system.hpp"
#include "yieldscale/io/params.hpp"

namespace ys::geometry {

// Exactly round(small_fraction N) small grains (D = 1) and the rest large, in random order.
// Riverbed: exactly floor(N/2) small grains (PROTOCOL.md: N/2 small, N/2 large; small_fraction
// is not used), the rest large.
std::vector<double> grain_diameters(const Params& p, Rng& rng);

// Sparse random non-overlapping grain centres between the wall and a plate (or lid) at plate_y.
template <int D>
std::vector<Vec<D>> place_sparse(const Params& p, const std::vector<double>& diameters,
                                 double plate_y, Rng& rng);

// Plate (or lid) height for the sparse start: grain volume / (L^(d-1) prep_phi) plus clearance.
double sparse_plate_height(const Params& p, const std::vector<double>& diameters);

// Adds the grains (wrapped into the box) to sys with m_i = D_i^d and the drag rule of
// Params::drag_scaling (B_i = B, B D_i or B m_i); sets n_grains.
template <int D>
void add_grains(System<D>& sys, const Params& p, const std::vector<Vec<D>>& grains,
                const std::vector<double>& diameters);

extern template void add_grains<2>(System<2>&, const Params&, const std::vector<Vec<2>>&,
                                   const std::vector<double>&);
extern template void add_grains<3>(System<3>&, const Params&, const std::vector<Vec<3>>&,
                                   const std::vector<double>&);

extern template std::vector<Vec<2>> place_sparse<2>(const Params&, const std::vector<double>&,
                                                    double, Rng&);
extern template std::vector<Vec<3>> place_sparse<3>(const Params&, const std::vector<double>&,
                                                    double, Rng&);

}  // namespace ys::geometry
