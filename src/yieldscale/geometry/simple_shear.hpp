// Builders for the simple-shear geometry (PROTOCOL.md "Simple-shear geometry"): the rough bottom
// wall of fixed small particles at y = 0 on a square lattice of spacing D, the rigid top plate made
// the same way at height h, and N = L^d bidisperse grains between them.
#pragma once
#include <vector>

#include "yieldscale/core/rng.hpp"
#include "yieldscale/core/system.hpp"
#include "yieldscale/dynamics/plate.hpp"
#include "yieldscale/io/params.hpp"

namespace ys::geometry {

// Exactly round(small_fraction N) small grains (D = 1) and the rest large, in random order.
// Riverbed: exactly floor(N/2) small grains (PROTOCOL.md: N/2 small, N/2 large; small_fraction
// is not used), the rest large.
std::vector<double> grain_diameters(const Params& p, Rng& rng);

// Sparse random non-overlapping grain centres between the wall and a plate at plate_y.
template <int D>
std::vector<Vec<D>> place_sparse(const Params& p, const std::vector<double>& diameters,
                                 double plate_y, Rng& rng);

// Plate height for the sparse start: grain volume / (L^(d-1) prep_phi) plus clearance.
double sparse_plate_height(const Params& p, const std::vector<double>& diameters);

// Grains, wall and plate assembled into one System; the plate's rigid-body state is returned in
// `plate` (at rest, no load). plate_x (and plate_z in 3D) shift the plate lattice.
template <int D>
System<D> assemble(const Params& p, const std::vector<Vec<D>>& grains,
                   const std::vector<double>& diameters, double plate_x, double plate_y,
                   dynamics::Plate<D>& plate, double plate_z = 0.0);

extern template std::vector<Vec<2>> place_sparse<2>(const Params&, const std::vector<double>&,
                                                    double, Rng&);
extern template std::vector<Vec<3>> place_sparse<3>(const Params&, const std::vector<double>&,
                                                    double, Rng&);
extern template System<2> assemble<2>(const Params&, const std::vector<Vec<2>>&,
                                      const std::vector<double>&, double, double,
                                      dynamics::Plate<2>&, double);
extern template System<3> assemble<3>(const Params&, const std::vector<Vec<3>>&,
                                      const std::vector<double>&, double, double,
                                      dynamics::Plate<3>&, double);

}  // namespace ys::geometry
