// Snapshots of a packing as extended XYZ (OVITO, ASE), written and read back exactly.
//
// Line 1: number of particles (grains, wall, plate). Line 2 (comment):
//   Lattice="L 0 0 0 Ly 0 0 0 Lz" Origin="0 ylo zlo"
//   Properties=species:S:1:radius:R:1:masses:R:1:pos:R:3:velo:R:3:force:R:3:kind:I:1:class:S:1
//   pbc="T F T" dim=.. L=.. step=.. time=.. strain=.. plate_x=.. plate_y=.. plate_z=..
//   plate_vx=.. plate_vy=.. plate_vz=.. outcome=ms n_grains=.. <params key=value ...>
// step, time, strain: the stage's step count, simulated time and strain (the geometry's: gamma,
// or the riverbed's delta) when the frame was taken, as in the same row of the --thermo CSV (0
// for a stored packing); plate_x/y/z its position (plate_y is its height above the wall
// centres), plate_vx/vy/vz its velocity (all 0 without a plate: riverbed).
// The cell holds every particle whole: ylo is the bottom of the lowest particle (the wall disks
// reach below y = 0), ylo + Ly the top of the highest (at least plate_y + 1); Lz = L, zlo = 0 in
// 3D, Lz = 1, zlo = -0.5 in 2D (z = 0 for every particle; pos keeps three columns, the OVITO
// convention). species: stand-in chemical symbols, since ASE and OVITO type particles by element
// (S small grain, La large grain, W wall, Pt plate); class names them (small, large, wall,
// plate); kind: 0 grain, 1 wall, 2 plate. masses: the engine's masses in units of m (grains
// (D_i/D)^d: 1 and 1.96 in 2D, 1 and 1.728 in 3D; a plate particle the plate's mass m L^(d-1)
// over its particle count; wall particles, which never move, 1): ASE's Atoms.get_masses() returns
// this column, not the stand-in elements' masses.
// Reals in the shortest form that reads back as the same double (0.7, not 0.69999999999999996);
// positions are wrapped into [0, L) along the periodic axes. Several frames may follow one
// another in one file (a trajectory, append = true). Files written before the masses column
// (and before the class column) still read. extxyz is a trivial text format, so this is plain
// C++.
#pragma once
#include <string>

#include <nlohmann/json.hpp>

#include "yieldscale/core/system.hpp"
#include "yieldscale/dynamics/plate.hpp"
#include "yieldscale/io/params.hpp"
#include "yieldscale/protocol/trial.hpp"

namespace ys::snapshot {

// The System as it is (velocities and forces as stored in sys). outcome: the stage outcome the
// snapshot belongs to ("ms", "censored", "failed", "running"); read_snapshot restores it as
// Packing::prep. append: add the frame at the end of path (a multi-frame trajectory).
// plate: null for a geometry without one (riverbed; plate_x = plate_y = plate_z = 0 then).
// at: the stage's step, time and strain the frame belongs to.
template <int D>
void write_extxyz(const std::string& path, const System<D>& sys, const dynamics::Plate<D>* plate,
                  const Params& p, const std::string& outcome = "ms", bool append = false,
                  const protocol::FrameInfo& at = {});
template <int D>
void write_extxyz(const std::string& path, const System<D>& sys, const dynamics::Plate<D>& plate,
                  const Params& p, const std::string& outcome = "ms", bool append = false,
                  const protocol::FrameInfo& at = {}) {
  write_extxyz<D>(path, sys, &plate, p, outcome, append, at);
}

// A stored Packing: the system is assembled as its geometry builds it (protocol::build_packing),
// velocities are zero and the force column holds the contact forces of the configuration.
void write_extxyz(const std::string& path, const protocol::Packing& k, const Params& p);

// Reads an extxyz written above (its first frame) back into a Packing (dim, L, grain positions and diameters,
// plate_x, plate_y bitwise; prep.outcome from "outcome", default ms; for any other outcome
// prep.reason says which: "running" (a trajectory frame) reads as censored). If params is non-null it
// receives the remaining comment keys (the yieldscale params) as JSON. Malformed files throw
// io::ConfigError naming the file and line.
protocol::Packing read_snapshot(const std::string& path, nlohmann::json* params = nullptr);

extern template void write_extxyz<2>(const std::string&, const System<2>&,
                                     const dynamics::Plate<2>*, const Params&, const std::string&,
                                     bool, const protocol::FrameInfo&);
extern template void write_extxyz<3>(const std::string&, const System<3>&,
                                     const dynamics::Plate<3>*, const Params&, const std::string&,
                                     bool, const protocol::FrameInfo&);

}  // namespace ys::snapshot
