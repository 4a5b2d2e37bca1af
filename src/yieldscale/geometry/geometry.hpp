// What a geometry gives the engine. A geometry is one type (SimpleShear<D> in simple_shear.hpp,
// Riverbed in riverbed.hpp) with static members
//   dim                       2 or 3
//   strain_key                the name of its strain measure in a trial's JSON ("gamma_ms", "delta_ms")
//   records_flow_profile      whether the shear stage samples protocol::FlowProfile
//   prepare(p, grains, d, h0) the preparation stage's Built (sparse grains below a lid at h0)
//   shear(p, grains, d, at, sigma)  the shear stage's Built from a stored packing (PlateAt: where
//                             its plate sat; the height is the bed's for a geometry without plate)
//   height(sys, plate)        the packing's height above the wall centres: y_initial / y_final and
//                             the height of the measurement volume (measure::compute_microstructure)
//   strain(plate, mean_dx, x0, y0)  the strain measure relative to the start of the stage
// and is listed once in geometries.hpp (visit_geometry), the only place that names them all.
#pragma once
#include <optional>
#include <vector>

#include "yieldscale/core/system.hpp"
#include "yieldscale/dynamics/body_force.hpp"
#include "yieldscale/dynamics/plate.hpp"
#include "yieldscale/io/params.hpp"

namespace ys::geometry {

// One stage's system as a geometry builds it: the particles, the rigid plate if the geometry has
// one (none: no plate particles either), and the body force on every grain (disabled: none).
template <int D>
struct Built {
  System<D> system;
  std::optional<dynamics::Plate<D>> plate;
  dynamics::BodyForce body;
};

// Where a stored packing's plate sat: lattice offsets x and z (3D), height y above the wall
// (Packing::plate_x, plate_y, plate_z).
struct PlateAt {
  double x = 0.0, y = 0.0, z = 0.0;
};

}  // namespace ys::geometry
