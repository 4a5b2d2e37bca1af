#include "yieldscale/geometry/periodic_shear.hpp"

namespace ys::geometry {

template <int D>
System<D> assemble_periodic(const Params& p, const std::vector<Vec<D>>& grains,
                            const std::vector<double>& diameters, const PlateAt& at,
                            dynamics::Plate<D>& cell) {
  System<D> sys;
  sys.box.L = p.L;
  sys.box.sheared = true;
  sys.box.H = at.y;
  sys.box.tilt_x = at.x;
  if constexpr (D == 3) sys.box.tilt_z = at.z;
  sys.box.fold_tilt();
  add_grains<D>(sys, p, grains, diameters);
  sys.wall_begin = sys.plate_begin = sys.size();  // no wall, no plate particles
  const double area = p.boundary_area();
  cell = dynamics::Plate<D>{};
  cell.x[0] = at.x;
  cell.x[1] = at.y;
  if constexpr (D == 3) cell.x[2] = at.z;
  cell.area = area;
  cell.mass = area;          // M = m L^(d-1), as the walled plate's
  cell.drag = p.B() * area;  // B_cell = B L^(d-1): the cell relaxes at the grains' rate B/m
  return sys;
}

template System<2> assemble_periodic<2>(const Params&, const std::vector<Vec<2>>&,
                                        const std::vector<double>&, const PlateAt&,
                                        dynamics::Plate<2>&);
template System<3> assemble_periodic<3>(const Params&, const std::vector<Vec<3>>&,
                                        const std::vector<double>&, const PlateAt&,
                                        dynamics::Plate<3>&);

}  // namespace ys::geometry
