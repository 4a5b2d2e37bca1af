// The simple-shear geometry (docs/protocol.md "Simple-shear geometry", docs/boundaries.md): the
// rough bottom wall of fixed small particles at y = 0, the rigid stress-controlled top plate at
// height h (both square lattices of small particles with gaps, plate_spacing / wall_spacing),
// and N = L^d bidisperse grains between them; 2D and 3D. The strain is the plate's,
// gamma = dx / ((h0 + h)/2); the shear stage samples the displacement profile.
#pragma once
#include <optional>
#include <vector>

#include "yieldscale/geometry/geometry.hpp"
#include "yieldscale/geometry/grains.hpp"

namespace ys::geometry {

// Grains, wall and plate assembled into one System; the plate's rigid-body state is returned in
// `plate` (at rest, no load). plate_x (and plate_z in 3D) shift the plate lattice.
template <int D>
System<D> assemble(const Params& p, const std::vector<Vec<D>>& grains,
                   const std::vector<double>& diameters, double plate_x, double plate_y,
                   dynamics::Plate<D>& plate, double plate_z = 0.0);

extern template System<2> assemble<2>(const Params&, const std::vector<Vec<2>>&,
                                      const std::vector<double>&, double, double,
                                      dynamics::Plate<2>&, double);
extern template System<3> assemble<3>(const Params&, const std::vector<Vec<3>>&,
                                      const std::vector<double>&, double, double,
                                      dynamics::Plate<3>&, double);

// The geometry type (geometry.hpp).
template <int D>
struct SimpleShear {
  static constexpr int dim = D;
  static constexpr const char* strain_key = "gamma_ms";
  static constexpr bool records_flow_profile = true;

  // Preparation: the plate at the sparse start's height h0 under the load p only.
  static Built<D> prepare(const Params& p, const std::vector<Vec<D>>& grains,
                          const std::vector<double>& diameters, double h0) {
    return at_load(p, grains, diameters, PlateAt{0.0, h0, 0.0}, 0.0);
  }
  // Shear stage: tau = Sigma p (p = 1) on the plate of a stored packing.
  static Built<D> shear(const Params& p, const std::vector<Vec<D>>& grains,
                        const std::vector<double>& diameters, const PlateAt& at, double sigma) {
    return at_load(p, grains, diameters, at, sigma * 1.0);
  }
  static double height(const System<D>&, const std::optional<dynamics::Plate<D>>& plate) {
    return plate->x[1];
  }
  // gamma = dx / ((y0 + y)/2) relative to the plate's start (x0, y0) (docs/protocol.md step 3).
  static double strain(const std::optional<dynamics::Plate<D>>& plate, double /*mean_dx*/,
                       double x0, double y0) {
    return (plate->x[0] - x0) / (0.5 * (y0 + plate->x[1]));
  }

 private:
  static Built<D> at_load(const Params& p, const std::vector<Vec<D>>& grains,
                          const std::vector<double>& diameters, const PlateAt& at, double tau) {
    Built<D> b;
    dynamics::Plate<D> plate;
    b.system = assemble<D>(p, grains, diameters, at.x, at.y, plate, at.z);
    plate.set_load(tau, 1.0, p.boundary_area());
    b.plate = plate;
    return b;
  }
};

}  // namespace ys::geometry
