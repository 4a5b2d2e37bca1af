#include "yieldscale/geometry/simple_shear.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>

#include "yieldscale/geometry/placement_grid.hpp"

namespace ys::geometry {

std::vector<double> grain_diameters(const Params& p, Rng& rng) {
  const long n = p.n_grains();
  const long n_small =
      p.riverbed() ? n / 2 : std::lround(p.small_fraction * static_cast<double>(n));
  std::vector<double> d(static_cast<std::size_t>(n), p.ratio());
  for (long i = 0; i < n_small; ++i) d[static_cast<std::size_t>(i)] = 1.0;
  for (std::size_t i = d.size(); i > 1; --i) std::swap(d[i - 1], d[rng.below(i)]);  // Fisher-Yates
  return d;
}

namespace {
double grain_volume(int dim, double diameter) {
  return dim == 2 ? std::numbers::pi / 4.0 * diameter * diameter
                  : std::numbers::pi / 6.0 * diameter * diameter * diameter;
}
}  // namespace

double sparse_plate_height(const Params& p, const std::vector<double>& diameters) {
  double v = 0.0;
  for (double d : diameters) v += grain_volume(p.dim, d);
  const double area = std::pow(static_cast<double>(p.L), p.dim - 1);
  return std::ceil(v / (area * p.prep_phi)) + 2.0;
}

// Random candidates, each accepted when it overlaps no grain placed so far under any of the
// periodic images (x, and z in 3D); the candidates that could overlap are found with a cell grid
// (placement_grid.hpp), the test itself is the one the O(N^2) search applied to every placed
// grain, so the placements are bitwise those of that search (tests/geometry).
template <int D>
std::vector<Vec<D>> place_sparse(const Params& p, const std::vector<double>& diameters,
                                 double plate_y, Rng& rng) {
  const double L = p.L;
  std::vector<Vec<D>> placed;
  placed.reserve(diameters.size());
  const int n_img = D == 2 ? 3 : 9;
  const double d_max =
      diameters.empty() ? 1.0 : *std::max_element(diameters.begin(), diameters.end());
  PlacementGrid<D> grid(L, 0.0, plate_y, d_max, diameters.size());
  for (std::size_t i = 0; i < diameters.size(); ++i) {
    const double r = 0.5 * diameters[i];
    bool ok = false;
    for (int attempt = 0; attempt < 100000 && !ok; ++attempt) {
      Vec<D> x{};
      x[0] = rng.uniform(0.0, L);
      x[1] = rng.uniform(0.5 + r, plate_y - 0.5 - r);
      if constexpr (D == 3) x[2] = rng.uniform(0.0, L);
      ok = grid.for_near(x, [&](std::uint32_t k, const std::array<int, 2>& image) {
        const double dij = r + 0.5 * diameters[k];
        for (int c = 0; c < n_img; ++c) {
          if (image[0] != 2 && c % 3 - 1 != image[0]) continue;  // cannot overlap (grid)
          if (D == 3 && image[1] != 2 && c / 3 - 1 != image[1]) continue;
          Vec<D> d = placed[k] - x;
          d[0] += L * (c % 3 - 1);
          if constexpr (D == 3) d[2] += L * (c / 3 - 1);
          if (norm2(d) < dij * dij) return false;
        }
        return true;
      });
      if (ok) {
        grid.insert(x, static_cast<std::uint32_t>(placed.size()));
        placed.push_back(x);
      }
    }
    if (!ok)
      throw std::runtime_error(fmt::format(
          "could not place grain {} of {} without overlap (prep_phi = {:g} too dense?)", i,
          diameters.size(), p.prep_phi));
  }
  return placed;
}

template <int D>
System<D> assemble(const Params& p, const std::vector<Vec<D>>& grains,
                   const std::vector<double>& diameters, double plate_x, double plate_y,
                   dynamics::Plate<D>& plate, double plate_z) {
  System<D> sys;
  sys.box.L = p.L;
  const auto n = grains.size();
  const double B = p.B();
  for (std::size_t i = 0; i < n; ++i) {
    const double d = diameters[i];
    const double m = std::pow(d, D);  // m_i = (D_i/D)^d
    const double b = p.drag_scaling == "mass" ? B * m : p.drag_scaling == "diameter" ? B * d : B;
    Vec<D> x = grains[i];
    sys.box.wrap(x);
    sys.add(x, d, m, b, Kind::grain);
  }
  sys.n_grains = n;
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

template std::vector<Vec<2>> place_sparse<2>(const Params&, const std::vector<double>&, double,
                                             Rng&);
template std::vector<Vec<3>> place_sparse<3>(const Params&, const std::vector<double>&, double,
                                             Rng&);
template System<2> assemble<2>(const Params&, const std::vector<Vec<2>>&,
                               const std::vector<double>&, double, double, dynamics::Plate<2>&,
                               double);
template System<3> assemble<3>(const Params&, const std::vector<Vec<3>>&,
                               const std::vector<double>&, double, double, dynamics::Plate<3>&,
                               double);

}  // namespace ys::geometry
