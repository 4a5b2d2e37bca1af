// The cell-grid placement of the sparse start (geometry/placement_grid.hpp) gives bitwise the
// placements of the O(N^2) search it replaced: same random draws, same accept/reject decisions.
// The reference below is that search verbatim (simple_shear.cpp before the grid).
#include <bit>

#include <gtest/gtest.h>

#include "yieldscale/core/rng.hpp"
#include "yieldscale/geometry/simple_shear.hpp"

namespace ys {
namespace {

template <int D>
std::vector<Vec<D>> brute_force_place(const Params& p, const std::vector<double>& diameters,
                                      double plate_y, Rng& rng) {
  const double L = p.L;
  std::vector<Vec<D>> placed;
  const int n_img = D == 2 ? 3 : 9;
  for (std::size_t i = 0; i < diameters.size(); ++i) {
    const double r = 0.5 * diameters[i];
    bool ok = false;
    for (int attempt = 0; attempt < 100000 && !ok; ++attempt) {
      Vec<D> x{};
      x[0] = rng.uniform(0.0, L);
      x[1] = rng.uniform(0.5 + r, plate_y - 0.5 - r);
      if constexpr (D == 3) x[2] = rng.uniform(0.0, L);
      ok = true;
      for (std::size_t k = 0; k < placed.size() && ok; ++k) {
        const double dij = r + 0.5 * diameters[k];
        for (int c = 0; c < n_img; ++c) {
          Vec<D> d = placed[k] - x;
          d[0] += L * (c % 3 - 1);
          if constexpr (D == 3) d[2] += L * (c / 3 - 1);
          if (norm2(d) < dij * dij) {
            ok = false;
            break;
          }
        }
      }
      if (ok) placed.push_back(x);
    }
    if (!ok) throw std::runtime_error("could not place");
  }
  return placed;
}

template <int D>
void expect_same_placement(Params p) {
  p.dim = D;
  Rng a(mix_seed({p.seed, static_cast<std::uint64_t>(D), static_cast<std::uint64_t>(p.L), 7}));
  Rng b = a;
  const auto diam = geometry::grain_diameters(p, a);
  const auto diam_b = geometry::grain_diameters(p, b);
  ASSERT_EQ(diam, diam_b);
  const double h = geometry::sparse_plate_height(p, diam);
  std::vector<Vec<D>> grid, ref;
  bool grid_threw = false, ref_threw = false;
  try {
    grid = geometry::place_sparse<D>(p, diam, h, a);
  } catch (const std::runtime_error&) {
    grid_threw = true;
  }
  try {
    ref = brute_force_place<D>(p, diam, h, b);
  } catch (const std::runtime_error&) {
    ref_threw = true;
  }
  ASSERT_EQ(grid_threw, ref_threw) << "L " << p.L << " prep_phi " << p.prep_phi;
  ASSERT_EQ(grid.size(), ref.size());
  for (std::size_t i = 0; i < ref.size(); ++i)
    for (int k = 0; k < D; ++k)
      ASSERT_EQ(std::bit_cast<std::uint64_t>(grid[i][k]), std::bit_cast<std::uint64_t>(ref[i][k]))
          << "grain " << i << " axis " << k << " L " << p.L << " prep_phi " << p.prep_phi;
  EXPECT_EQ(a.next(), b.next()) << "the two searches drew different numbers of random values";
}

TEST(PlaceSparse, GridEqualsBruteForce2D) {
  for (int L : {3, 4, 7, 16, 40})
    for (double phi : {0.25, 0.45}) {
      Params p;
      p.L = L;
      p.prep_phi = phi;
      expect_same_placement<2>(p);
    }
  Params wide;  // large grains twice the small: cells sized by the largest contact distance
  wide.L = 20;
  wide.size_ratio = 2.0;
  wide.prep_phi = 0.4;
  expect_same_placement<2>(wide);
  Params river;  // riverbed: N = 5L
  river.geometry = "riverbed";
  river.L = 30;
  expect_same_placement<2>(river);
}

TEST(PlaceSparse, GridEqualsBruteForce3D) {
  for (int L : {3, 4, 6, 12})
    for (double phi : {0.25, 0.35}) {
      Params p;
      p.L = L;
      p.prep_phi = phi;
      expect_same_placement<3>(p);
    }
}

}  // namespace
}  // namespace ys
