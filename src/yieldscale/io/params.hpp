// Every physical and numerical parameter of one trial, with the paper's defaults (docs/protocol.md),
// in the simulation units p = D = m = 1 (so K = kappa, B = Gamma). Set through the key table
// (io/key_table.hpp) from TOML or the command line; never filled field by field by callers that
// skip validation.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <string>

namespace ys {

struct Params {
  std::string geometry = "shear";     // "shear" (simple shear, 2D/3D) | "riverbed" (2D only)
  int dim = 2;                        // 2 or 3
  int L = 10;                         // box edge in small diameters; N = L^d grains (riverbed: 5L)
  double sigma = 0.1;                 // Sigma = tau/p (riverbed: Sigma' = B v0/(m g'))
  double kappa = 1000.0;              // K / (p D^(d-1))
  double Gamma = 5.0;                 // B / sqrt(m p D^(d-2))
  double size_ratio = 0.0;            // D_large/D_small; 0 = the paper's (1.4 in 2D, 1.2 in 3D)
  double small_fraction = 2.0 / 3.0;  // number fraction of small grains
  std::string drag_scaling = "uniform";  // uniform | diameter | mass : B_i = B * (1 | D_i | m_i)
  std::string contact_law = "linear";    // linear | hertz (contact/contact_law.hpp)
  std::string bottom_wall;     // rough: fixed small disks only | no_slip: a grain touching
                               // them has no tangential motion (shear_sim.hpp); unset =
                               // by geometry (bottom_wall_effective)
  double plate_spacing = 0.0;  // centre spacing of the plate's particles, units D; 0 = the
                               // default by dimension (plate_spacing_effective)
  double wall_spacing = 0.0;   // centre spacing of the bottom wall's particles, units D;
                               // 0 = the default by geometry (wall_spacing_effective)
  double fluid_height = 5.0;   // riverbed: H, the height (units D, above the wall centres)
                               // where the fluid velocity is v0 (docs/protocol.md: 5)
  double fluid_origin = 0.0;   // riverbed: y0, the height (units D, above the wall centres)
                               // where the fluid velocity is 0: force B v0 (y - y0)/H, none
                               // below y0 (0: docs/protocol.md; 0.5: the wall disks' tops)
  double f_tol = 1e-5;         // MS tolerance on net forces, units p D^(d-1) (validation.md)
  double dt_frac = 0.05;       // dt = dt_frac * t_c, t_c = pi sqrt(m_eff/K), small pair
  double gamma_max = 10.0;     // censor the shear stage at this strain (riverbed: at
                               // this mean grain displacement delta, units D)
  double sigma_step = 0.0;     // 0: Sigma applied in one step (the default); > 0: the
                               // paper's incremental protocol, Sigma raised from 0 in
                               // steps of this size, each run to MS, strain summed
  double t_max = 1e6;          // censor any stage at this simulated time
  long long max_steps = 0;     // censor any stage after this many steps (0: no limit)
  double max_wall_s = 0.0;     // censor any stage after this wall time (0: no limit;
                               // machine-dependent, so not reproducible)
  std::uint64_t seed = 1;      // campaign seed
  int trial = 0;               // trial index: with (seed, dim, L) fixes the packing
  // periodic_shear: the grains' drag, relative to the lab frame ("lab": -B v, the walled
  // geometries' drag) or to the cell's affine flow ("affine": -B (v - u(y)));
  // docs/protocol.md "Wall-free simple shear".
  std::string grain_drag = "lab";
  double skin = 0.15;      // Verlet skin, units D
  double prep_phi = 0.25;  // packing fraction of the sparse random start

  // Derived quantities (p = 1, D = 1, m = 1).
  double K() const { return kappa; }
  double B() const { return Gamma; }
  double ratio() const { return size_ratio > 0.0 ? size_ratio : (dim == 2 ? 1.4 : 1.2); }
  // The largest contact distance D_ij of a system (the large diameter, at least the small one):
  // the neighbour list's cutoff is this plus the skin.
  double contact_max() const { return ratio() > 1.0 ? ratio() : 1.0; }
  // Binary collision time of two small grains, m_eff = m/2 (docs/protocol.md "Integration").
  double t_c() const { return std::numbers::pi * std::sqrt(0.5 / K()); }
  double dt() const { return dt_frac * t_c(); }
  bool riverbed() const { return geometry == "riverbed"; }
  // Wall-free simple shear (geometry/periodic_shear.hpp): no wall, no plate particles.
  bool periodic_shear() const { return geometry == "periodic_shear"; }
  // Riverbed (docs/protocol.md "Riverbed geometry"): g' = 1, fluid velocity v0 = Sigma'/Gamma' at y = H.
  // H = fluid_height (5 D by default). Only Sigma'/H enters the equations of motion, so a bed
  // run at (Sigma', H) is the bed at (Sigma' 5/H, 5): H relabels the Sigma' axis.
  double riverbed_H() const { return fluid_height; }
  double riverbed_y0() const { return fluid_origin; }
  double v0() const { return sigma / B(); }
  // The bottom boundary in use: the one set, else docs/protocol.md's fixed small disks ("rough") for
  // simple shear and, for the riverbed, those disks with the paper's "no-slip condition for any
  // grain contacting" them (a rough wall alone lets the bed slide: docs/validation.md).
  std::string bottom_wall_effective() const {
    return !bottom_wall.empty() ? bottom_wall : riverbed() ? "no_slip" : "rough";
  }
  bool no_slip_bottom() const { return bottom_wall_effective() == "no_slip"; }
  // Boundary lattices (docs/boundaries.md): the wall's and plate's small particles sit on a
  // square lattice with the fewest particles per periodic direction whose spacing L / count
  // is at most the nominal spacing. The first version of the protocol put them touching (spacing 1):
  // the plate then slides over the grains in flow. The defaults are the measured no-slip
  // designs; spacing 1 is the old geometry (and what databases made before these keys ran).
  double plate_spacing_effective() const {
    return plate_spacing > 0.0 ? plate_spacing : default_plate_spacing(dim);
  }
  double wall_spacing_effective() const {
    return wall_spacing > 0.0 ? wall_spacing : riverbed() ? 1.0 : default_wall_spacing(dim);
  }
  static double default_plate_spacing(int d) { return d == 2 ? 1.8 : 1.35; }
  static double default_wall_spacing(int d) { return d == 2 ? 1.8 : 1.35; }
  // Particles per periodic direction of a boundary lattice of nominal spacing s: the fewest whose
  // spacing L / count is at most s (s = 1: L, the touching lattice).
  int lattice_count(double s) const {
    return std::max(1, static_cast<int>(std::ceil(static_cast<double>(L) / s - 1e-9)));
  }
  // Particles of a system: grains plus the wall's and the plate's lattices (riverbed: its wall
  // of L small disks, no plate).
  long n_particles() const {
    if (riverbed()) return n_grains() + L;
    if (periodic_shear()) return n_grains();
    const long nw = lattice_count(wall_spacing_effective()),
               np = lattice_count(plate_spacing_effective());
    return n_grains() + (dim == 2 ? nw + np : nw * nw + np * np);
  }
  // Area of the plate (and wall), L^(d-1): the plate's mass, drag and load scale with it, not
  // with its particle count (PROTOCOL.md "Simple-shear geometry").
  double boundary_area() const { return dim == 2 ? L : static_cast<double>(L) * L; }
  long n_grains() const {
    if (riverbed()) return 5L * L;  // N = 5L
    long n = 1;
    for (int a = 0; a < dim; ++a) n *= L;
    return n;
  }
};

}  // namespace ys
