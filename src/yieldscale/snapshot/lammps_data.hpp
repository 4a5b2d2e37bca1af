// LAMMPS data file of a packing (read_data; atom_style sphere: id type diameter density x y z),
// for cross-checks and for running the same packing in LAMMPS (bench/lammps).
//   types: 1 small grain, 2 large grain (diameter > the smallest grain diameter), 3 wall, 4 plate;
//   density = m / (pi d^3 / 6) in 2D and 3D: LAMMPS read_data (atom_style sphere) sets the mass
//   to density * (4/3) pi r^3 in either dimension (checked with LAMMPS 29 Sep 2021 update 2, the
//   Debian 12 package 20220106, by tests/io/test_lammps_crosscheck.cpp), so the LAMMPS masses
//   equal the engine's (m = d^d for grains; a plate particle has the plate's mass M = m L^(d-1)
//   divided by the number of plate particles, so a rigid body of them has mass M). A LAMMPS that read 2D densities per area would need
//   `set type N mass M` after read_data.
//   box: x in [0, L], y from one largest diameter below the lowest particle to one above the
//   highest (use boundary p f p), z in [0, L] (3D) or [-0.5, 0.5] (2D, every z = 0). A
//   Velocities section follows (id vx vy vz 0 0 0).
// Atom id = engine index + 1. Reals with %.17g. A trivial text format: plain C++.
#pragma once
#include <string>

#include "yieldscale/core/system.hpp"
#include "yieldscale/dynamics/plate.hpp"
#include "yieldscale/io/params.hpp"
#include "yieldscale/protocol/trial.hpp"

namespace ys::snapshot {

// plate: null for a geometry without one (riverbed).
template <int D>
void write_lammps_data(const std::string& path, const System<D>& sys,
                       const dynamics::Plate<D>* plate);
template <int D>
void write_lammps_data(const std::string& path, const System<D>& sys,
                       const dynamics::Plate<D>& plate) {
  write_lammps_data<D>(path, sys, &plate);
}

// A stored Packing, assembled as its geometry builds it (protocol::build_packing; velocities zero).
void write_lammps_data(const std::string& path, const protocol::Packing& k, const Params& p);

extern template void write_lammps_data<2>(const std::string&, const System<2>&,
                                          const dynamics::Plate<2>*);
extern template void write_lammps_data<3>(const std::string&, const System<3>&,
                                          const dynamics::Plate<3>*);

}  // namespace ys::snapshot
