// Builder for the 2D riverbed geometry (docs/protocol.md "Riverbed geometry (2D)"): x periodic with
// length L, the same rough fixed bottom wall of L small particles at y = 0 as simple shear, no top
// boundary (zero plate particles), N = 5L grains, floor(N/2) small (D = 1) and the rest large
// (ratio 1.4), m_i = D_i^2. The sparse start reuses geometry::place_sparse below a virtual lid
// at geometry::sparse_plate_height (no particle there).
#pragma once
#include <vector>

#include "yieldscale/core/system.hpp"
#include "yieldscale/dynamics/plate.hpp"
#include "yieldscale/io/params.hpp"

namespace ys::geometry {

// Grains and wall in one System, zero plate particles. `plate` is returned inert: mass 0
// (DampedVerlet never moves a massless plate), drag 0, no load, at x = 0.
System<2> assemble_riverbed(const Params& p, const std::vector<Vec<2>>& grains,
                            const std::vector<double>& diameters, dynamics::Plate<2>& plate);

// Bed height (the y_initial / y_final of a riverbed trial): the top of the highest grain,
// max_i (y_i + D_i/2), above the wall centres.
double bed_height(const System<2>& sys);

}  // namespace ys::geometry
