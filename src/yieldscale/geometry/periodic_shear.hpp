// Wall-free simple shear (docs/protocol.md "Wall-free simple shear (periodic_shear)"): N = L^d
// bidisperse grains in a periodic cell of width L (x, and z in 3D) and height H with
// Lees-Edwards images (core/box.hpp: the image one period up sits at x + tilt). No wall, no plate
// particles. The cell's tilt and height are dynamical, integrated as the walled geometry's plate
// is (protocol::ShearSim: dynamics::Plate as the cell, M = L^(d-1), B_cell = B L^(d-1), load
// tau along x and p along -y per area L^(d-1)); the force on it is -dU/d(tilt, H), the force the
// grains exert across the y boundary. Preparation compresses the sparse start under p on the
// height alone (the width stays L, the tilt is free at tau = 0); the strain is the tilt's change
// over the mean height, gamma = d(tilt) / ((H0 + H)/2), as the plate's in simple_shear.hpp.
#pragma once
#include <optional>
#include <vector>

#include "yieldscale/geometry/geometry.hpp"
#include "yieldscale/geometry/grains.hpp"

namespace ys::geometry {

// The grains in a sheared box of height h and tilt (tilt_x, tilt_z); the cell's state in `cell`
// (at rest, no load).
template <int D>
System<D> assemble_periodic(const Params& p, const std::vector<Vec<D>>& grains,
                            const std::vector<double>& diameters, const PlateAt& at,
                            dynamics::Plate<D>& cell);

extern template System<2> assemble_periodic<2>(const Params&, const std::vector<Vec<2>>&,
                                               const std::vector<double>&, const PlateAt&,
                                               dynamics::Plate<2>&);
extern template System<3> assemble_periodic<3>(const Params&, const std::vector<Vec<3>>&,
                                               const std::vector<double>&, const PlateAt&,
                                               dynamics::Plate<3>&);

// The geometry type (geometry.hpp).
template <int D>
struct PeriodicShear {
  static constexpr int dim = D;
  static constexpr const char* strain_key = "gamma_ms";
  static constexpr bool records_flow_profile = false;  // no wall to measure slip against

  // Preparation: height h0 (the sparse start's lid), load p only.
  static Built<D> prepare(const Params& p, const std::vector<Vec<D>>& grains,
                          const std::vector<double>& diameters, double h0) {
    return at_load(p, grains, diameters, PlateAt{0.0, h0, 0.0}, 0.0);
  }
  // Shear stage: tau = Sigma p (p = 1) on the stored packing's cell.
  static Built<D> shear(const Params& p, const std::vector<Vec<D>>& grains,
                        const std::vector<double>& diameters, const PlateAt& at, double sigma) {
    return at_load(p, grains, diameters, at, sigma * 1.0);
  }
  // The cell's height: the measurement volume is the whole cell.
  static double height(const System<D>&, const std::optional<dynamics::Plate<D>>& cell) {
    return cell->x[1];
  }
  static double strain(const std::optional<dynamics::Plate<D>>& cell, double /*mean_dx*/, double x0,
                       double y0) {
    return (cell->x[0] - x0) / (0.5 * (y0 + cell->x[1]));
  }

 private:
  static Built<D> at_load(const Params& p, const std::vector<Vec<D>>& grains,
                          const std::vector<double>& diameters, const PlateAt& at, double tau) {
    Built<D> b;
    dynamics::Plate<D> cell;
    b.system = assemble_periodic<D>(p, grains, diameters, at, cell);
    cell.set_load(tau, 1.0, p.boundary_area());
    b.plate = cell;
    return b;
  }
};

}  // namespace ys::geometry
