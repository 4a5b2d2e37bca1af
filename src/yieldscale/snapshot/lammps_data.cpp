#include "yieldscale/snapshot/lammps_data.hpp"

#include <algorithm>
#include <numbers>

#include "yieldscale/measure/packing_fraction.hpp"
#include "yieldscale/snapshot/common.hpp"

namespace ys::snapshot {

template <int D>
void write_lammps_data(const std::string& path, const System<D>& sys,
                       const dynamics::Plate<D>* plate) {
  using detail::real;
  const double L = sys.box.L;
  double dmin = 0.0;
  for (std::size_t i = 0; i < sys.n_grains; ++i)
    dmin = i == 0 ? sys.diameter[i] : std::min(dmin, sys.diameter[i]);
  // y extent from the particles themselves (no assumption on the wall and plate lattices): one
  // largest diameter of room below the lowest and above the highest particle.
  double ylo = 0.0, yhi = 0.0;
  for (std::size_t i = 0; i < sys.size(); ++i) {
    const double lo = sys.pos[i][1] - sys.diameter[i], hi = sys.pos[i][1] + sys.diameter[i];
    ylo = i == 0 ? lo : std::min(ylo, lo);
    yhi = i == 0 ? hi : std::max(yhi, hi);
  }
  std::string out = fmt::format(
      "LAMMPS data file (yieldscale snapshot, dim {}, L {}, plate_x {}, plate_y {}; atom_style "
      "sphere; density = m / (pi d^3 / 6) in 2D too)\n\n{} atoms\n4 atom types\n\n",
      D, real(L), real(plate ? plate->x[0] : 0.0), real(plate ? plate->x[1] : 0.0), sys.size());
  Box<D> box = sys.box;
  if (box.sheared) {  // periodic_shear: a triclinic box, the y edge tilted by (xy, 0, yz)
    box.fold_tilt();
    ylo = 0.0;
    yhi = box.H;
  }
  out += fmt::format("0 {} xlo xhi\n{} {} ylo yhi\n", real(L), real(ylo), real(yhi));
  out += D == 3 ? fmt::format("0 {} zlo zhi\n", real(L)) : std::string("-0.5 0.5 zlo zhi\n");
  if (box.sheared) {
    if (box.tilt_z != 0.0)
      throw io::ConfigError(fmt::format(
          "LAMMPS data '{}': the cell's y edge has a z tilt ({}), which a LAMMPS triclinic box "
          "cannot hold (its b vector lies in the xy plane)",
          path, real(box.tilt_z)));
    out += fmt::format("{} 0 0 xy xz yz\n", real(box.tilt_x));
  }
  out += "\nAtoms # sphere\n\n";
  for (std::size_t i = 0; i < sys.size(); ++i) {
    Vec<D> x = sys.pos[i];
    box.wrap(x);
    const double d = sys.diameter[i];
    const int type = sys.kind[i] == Kind::wall    ? 3
                     : sys.kind[i] == Kind::plate ? 4
                     : d > dmin                   ? 2
                                                  : 1;
    // read_data sets m = density * (4/3) pi r^3 whatever the dimension (LAMMPS 29 Sep 2021, the
    // Debian 12 package 20220106): the density of a disk is per sphere volume as well.
    // Plate particles carry the plate's mass shared among them (the engine integrates the plate
    // as one body of mass plate.mass; in LAMMPS a fix rigid body sums its atoms' masses).
    const double m = plate && sys.kind[i] == Kind::plate && sys.n_plate() > 0
                         ? plate->mass / static_cast<double>(sys.n_plate())
                         : sys.mass[i];
    const double density = m / measure::sphere_volume(3, d);
    out += fmt::format("{} {} {} {} {} {} {}\n", i + 1, type, real(d), real(density), real(x[0]),
                       real(x[1]), D == 3 ? real(x[D == 3 ? 2 : 0]) : std::string("0"));
  }
  out += "\nVelocities\n\n";
  for (std::size_t i = 0; i < sys.size(); ++i) {
    const Vec<D>& v = sys.vel[i];
    out += fmt::format("{} {} {} {} 0 0 0\n", i + 1, real(v[0]), real(v[1]),
                       D == 3 ? real(v[D == 3 ? 2 : 0]) : std::string("0"));
  }
  detail::write_text(path, out);
}

void write_lammps_data(const std::string& path, const protocol::Packing& k, const Params& p) {
  auto go = [&]<int D>() {
    const geometry::Built<D> b = protocol::build_packing<D>(p, k, 0.0);
    write_lammps_data<D>(path, b.system, b.plate ? &*b.plate : nullptr);
  };
  if (k.dim == 2) {
    go.template operator()<2>();
  } else if (k.dim == 3) {
    go.template operator()<3>();
  } else {
    throw io::ConfigError(fmt::format("LAMMPS data '{}': dim {} is not 2 or 3", path, k.dim));
  }
}

template void write_lammps_data<2>(const std::string&, const System<2>&, const dynamics::Plate<2>*);
template void write_lammps_data<3>(const std::string&, const System<3>&, const dynamics::Plate<3>*);

}  // namespace ys::snapshot
