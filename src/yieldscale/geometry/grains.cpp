#include "yieldscale/geometry/grains.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "yieldscale/core/sphere.hpp"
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

double sparse_plate_height(const Params& p, const std::vector<double>& diameters) {
  double v = 0.0;
  for (double d : diameters) v += sphere_volume(p.dim, d);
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
      throw std::runtime_error(
          fmt::format("could not place grain {} of {} without overlap (prep_phi = {:g} too dense?)",
                      i, diameters.size(), p.prep_phi));
  }
  return placed;
}

template <int D>
void add_grains(System<D>& sys, const Params& p, const std::vector<Vec<D>>& grains,
                const std::vector<double>& diameters) {
  const double B = p.B();
  for (std::size_t i = 0; i < grains.size(); ++i) {
    const double d = diameters[i];
    const double m = std::pow(d, D);  // m_i = (D_i/D)^d
    const double b = p.drag_scaling == "mass" ? B * m : p.drag_scaling == "diameter" ? B * d : B;
    Vec<D> x = grains[i];
    sys.box.wrap(x);
    sys.add(x, d, m, b, Kind::grain);
  }
  sys.n_grains = grains.size();
}

template std::vector<Vec<2>> place_sparse<2>(const Params&, const std::vector<double>&, double,
                                             Rng&);
template std::vector<Vec<3>> place_sparse<3>(const Params&, const std::vector<double>&, double,
                                             Rng&);
template void add_grains<2>(System<2>&, const Params&, const std::vector<Vec<2>>&,
                            const std::vector<double>&);
template void add_grains<3>(System<3>&, const Params&, const std::vector<Vec<3>>&,
                            const std::vector<double>&);

}  // namespace ys::geometry
