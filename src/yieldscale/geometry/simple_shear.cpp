#include "yieldscale/geometry/simple_shear.hpp"

#include <cmath>

namespace ys::geometry {

template <int D>
System<D> assemble(const Params& p, const std::vector<Vec<D>>& grains,
                   const std::vector<double>& diameters, double plate_x, double plate_y,
                   dynamics::Plate<D>& plate, double plate_z) {
  System<D> sys;
  sys.box.L = p.L;
  const double B = p.B();
  add_grains<D>(sys, p, grains, diameters);
  // A square lattice of small particles at height y, n = Params::lattice_count(s) per periodic
  // direction, spacing a = L/n <= s (s = 1: the touching lattice, x = ix + 0.5 exactly as before
  // the spacing keys).
  auto lattice_layer = [&](double s, double y, double xoff, double zoff, Kind k) {
    const int nx = p.lattice_count(s), nz = D == 3 ? nx : 1;
    const double a = static_cast<double>(p.L) / nx;
    for (int iz = 0; iz < nz; ++iz)
      for (int ix = 0; ix < nx; ++ix) {
        Vec<D> x{};
        x[0] = (ix + 0.5) * a + xoff;
        x[1] = y;
        if constexpr (D == 3) x[2] = (iz + 0.5) * a + zoff;
        sys.box.wrap(x);
        sys.add(x, 1.0, 1.0, B, k);
      }
  };
  sys.wall_begin = sys.size();
  lattice_layer(p.wall_spacing_effective(), 0.0, 0.0, 0.0, Kind::wall);
  sys.plate_begin = sys.size();
  lattice_layer(p.plate_spacing_effective(), plate_y, plate_x, plate_z, Kind::plate);
  const double area = p.boundary_area();
  plate = dynamics::Plate<D>{};
  plate.x[0] = plate_x;
  plate.x[1] = plate_y;
  if constexpr (D == 3) plate.x[2] = plate_z;
  plate.area = area;
  plate.mass = area;      // M = m L^(d-1), whatever the particle count
  plate.drag = B * area;  // B_plate = B L^(d-1)
  return sys;
}

template System<2> assemble<2>(const Params&, const std::vector<Vec<2>>&,
                               const std::vector<double>&, double, double, dynamics::Plate<2>&,
                               double);
template System<3> assemble<3>(const Params&, const std::vector<Vec<3>>&,
                               const std::vector<double>&, double, double, dynamics::Plate<3>&,
                               double);

}  // namespace ys::geometry
