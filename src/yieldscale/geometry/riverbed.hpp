// The 2D riverbed geometry (docs/protocol.md "Riverbed geometry (2D)"; paper App. A.2): x periodic
// with length L, the same rough fixed bottom wall of L small particles at y = 0 as simple shear,
// no top boundary (no plate), N = 5L grains, floor(N/2) small (D = 1) and the rest large (ratio
// 1.4), m_i = D_i^2. The sparse start reuses geometry::place_sparse below a virtual lid at
// geometry::sparse_plate_height (no particle there). Gravity g' = 1 and the fluid force
// B_i v0 y_i/H act on every grain (dynamics::BodyForce); the preparation sediments at
// Sigma' = 0. The strain measure is delta, the mean unwrapped x displacement of the grains
// (units D); the height is the bed's (bed_height).
#pragma once
#include <optional>
#include <vector>

#include "yieldscale/geometry/geometry.hpp"
#include "yieldscale/geometry/grains.hpp"

namespace ys::geometry {

// Grains and wall in one System, zero plate particles.
System<2> assemble_riverbed(const Params& p, const std::vector<Vec<2>>& grains,
                            const std::vector<double>& diameters);

// Bed height (the y_initial / y_final of a riverbed trial): the top of the highest grain,
// max_i (y_i + D_i/2), above the wall centres.
double bed_height(const System<2>& sys);

// The geometry type (geometry.hpp).
struct Riverbed {
  static constexpr int dim = 2;
  static constexpr const char* strain_key = "delta_ms";
  static constexpr bool records_flow_profile = false;

  // Preparation: sedimentation under gravity alone (Sigma' = 0).
  static Built<2> prepare(const Params& p, const std::vector<Vec<2>>& grains,
                          const std::vector<double>& diameters, double /*h0*/) {
    return at_sigma(p, grains, diameters, 0.0);
  }
  // Shear stage: the fluid force of Sigma' on the stored bed (a bed has no plate to place).
  static Built<2> shear(const Params& p, const std::vector<Vec<2>>& grains,
                        const std::vector<double>& diameters, const PlateAt& /*at*/, double sigma) {
    return at_sigma(p, grains, diameters, sigma);
  }
  static double height(const System<2>& sys, const std::optional<dynamics::Plate<2>>&) {
    return bed_height(sys);
  }
  // delta: the mean unwrapped grain x displacement since the stage began.
  static double strain(const std::optional<dynamics::Plate<2>>&, double mean_dx, double, double) {
    return mean_dx;
  }

 private:
  static Built<2> at_sigma(const Params& p, const std::vector<Vec<2>>& grains,
                           const std::vector<double>& diameters, double sigma) {
    Built<2> b;
    b.system = assemble_riverbed(p, grains, diameters);
    b.body = dynamics::BodyForce::riverbed(sigma / p.B(), p.riverbed_H(), p.riverbed_y0());
    return b;
  }
};

}  // namespace ys::geometry
