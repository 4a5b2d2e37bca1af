// The cell/Verlet list must hold exactly the pairs (and periodic images) of the all-pairs list
// (Cabana habit), in 2D and 3D, including small boxes where several images of a pair interact.
#include <gtest/gtest.h>

#include <algorithm>
#include <tuple>

#include "yieldscale/contact/linear_spring.hpp"
#include "yieldscale/contact/pair_forces.hpp"
#include "yieldscale/core/rng.hpp"
#include "yieldscale/neighbor/brute_force.hpp"
#include "yieldscale/neighbor/verlet_list.hpp"

namespace ys {
namespace {

template <int D>
System<D> random_system(double L, double height, int n_grains, int n_wall, std::uint64_t seed) {
  System<D> s;
  s.box.L = L;
  Rng rng(seed);
  auto rnd = [&]() {
    Vec<D> x{};
    x[0] = rng.uniform(0, L);
    x[1] = rng.uniform(0, height);
    if constexpr (D == 3) x[2] = rng.uniform(0, L);
    return x;
  };
  for (int i = 0; i < n_grains; ++i)
    s.add(rnd(), rng.uniform() < 0.5 ? 1.0 : 1.4, 1, 1, Kind::grain);
  s.n_grains = n_grains;
  s.wall_begin = s.size();
  for (int i = 0; i < n_wall; ++i) s.add(rnd(), 1.0, 1, 1, Kind::wall);
  s.plate_begin = s.size();
  for (int i = 0; i < n_wall; ++i) s.add(rnd(), 1.0, 1, 1, Kind::plate);
  return s;
}

template <int D>
std::vector<std::tuple<std::uint32_t, std::uint32_t, int>> pairs(
    const neighbor::NeighborList<D>& nl) {
  std::vector<std::tuple<std::uint32_t, std::uint32_t, int>> v;
  for (std::uint32_t i = 0; i + 1 < nl.offset.size(); ++i)
    for (auto k = nl.offset[i]; k < nl.offset[i + 1]; ++k) v.emplace_back(i, nl.j[k], nl.image[k]);
  std::sort(v.begin(), v.end());
  return v;
}

template <int D>
void expect_same_as_brute_force(System<D> s, double cutoff, double pair_skin = -1.0) {
  for (auto& p : s.pos) s.box.wrap(p);
  neighbor::NeighborList<D> a, b;
  neighbor::CellList<D> cells;
  cells.build(s, cutoff, a, pair_skin);
  neighbor::build_brute_force(s, cutoff, b, pair_skin);
  const auto pa = pairs(a), pb = pairs(b);
  EXPECT_GT(pb.size(), 0u);
  EXPECT_EQ(pa, pb);
}

template <class T>
class NeighborTest : public ::testing::Test {};
using Dims = ::testing::Types<std::integral_constant<int, 2>, std::integral_constant<int, 3>>;
TYPED_TEST_SUITE(NeighborTest, Dims);

TYPED_TEST(NeighborTest, CellListEqualsBruteForce) {
  constexpr int D = TypeParam::value;
  for (double L : {2.0, 3.0, 4.5, 10.0}) {
    const int n = D == 2 ? static_cast<int>(L * L * 2) : static_cast<int>(L * L * L);
    expect_same_as_brute_force(random_system<D>(L, 8.0, n, 5, 42 + static_cast<int>(L)), 1.6);
  }
}

// With the per-pair cutoff (D_ij + skin, the Verlet list's rule) the cell list again equals brute
// force, every listed pair is within its own D_ij + skin, every pair within it is listed, and the
// list is shorter than with the uniform cutoff D_max + skin (small-small pairs need 1 + skin).
TYPED_TEST(NeighborTest, PerPairCutoff) {
  constexpr int D = TypeParam::value;
  const double skin = 0.15, cutoff = 1.4 + skin;
  for (double L : {2.0, 4.5, 10.0}) {
    const int n = D == 2 ? static_cast<int>(L * L * 2) : static_cast<int>(L * L * L);
    System<D> s = random_system<D>(L, 8.0, n, 5, 17 + static_cast<int>(L));
    expect_same_as_brute_force(s, cutoff, skin);
    for (auto& p : s.pos) s.box.wrap(p);
    neighbor::NeighborList<D> per, uni;
    neighbor::build_brute_force(s, cutoff, per, skin);
    neighbor::build_brute_force(s, cutoff, uni);
    const auto have = pairs(per);
    std::size_t in_range = 0;
    for (const auto& t : pairs(uni)) {
      const auto [i, j, c] = t;
      const double r = std::sqrt(norm2(s.pos[j] + uni.shift[c] - s.pos[i]));
      const double rc = 0.5 * (s.diameter[i] + s.diameter[j]) + skin;
      const bool listed = std::binary_search(have.begin(), have.end(), t);
      EXPECT_EQ(listed, r < rc) << i << " " << j << " r " << r << " rc " << rc;
      in_range += r < rc;
    }
    EXPECT_EQ(in_range, have.size());
    EXPECT_LT(per.n_pairs(), uni.n_pairs()) << "L " << L;
  }
}

// After random displacements below half the skin the old list still contains every contact;
// above it the Verlet list rebuilds and again equals brute force.
TYPED_TEST(NeighborTest, VerletListAfterDisplacements) {
  constexpr int D = TypeParam::value;
  const double skin = 0.3;
  System<D> s = random_system<D>(6.0, 6.0, D == 2 ? 60 : 200, 0, 7);
  neighbor::VerletList<D> vl(1.4, skin);
  vl.rebuild(s);
  Rng rng(99);
  for (double amp : {0.4 * skin / std::sqrt(D), 2.0 * skin}) {
    for (auto& p : s.pos)
      for (int a = 0; a < D; ++a) p[a] += rng.uniform(-amp, amp) / std::sqrt(double(D));
    const bool rebuilt = vl.update(s);
    EXPECT_EQ(rebuilt, amp > 0.5 * skin / std::sqrt(D) * std::sqrt(D) * 0.9) << "amp " << amp;
    // Every pair in contact now must be in the list (contact range 1.4 without skin).
    neighbor::NeighborList<D> ref;
    System<D> wrapped = s;
    neighbor::build_brute_force(s, 1.4, ref);
    auto have = pairs(vl.list());
    for (const auto& t : pairs(ref)) {
      const auto [i, j, c] = t;
      const Vec<D> d = s.pos[j] + ref.shift[c] - s.pos[i];
      const double dij = 0.5 * (s.diameter[i] + s.diameter[j]);
      if (norm2(d) < dij * dij)
        EXPECT_TRUE(std::binary_search(have.begin(), have.end(), t)) << i << " " << j;
    }
  }
}

// Forces from the cell list equal forces from the brute-force list.
TYPED_TEST(NeighborTest, ForcesMatchBruteForce) {
  constexpr int D = TypeParam::value;
  System<D> s = random_system<D>(5.0, 5.0, D == 2 ? 40 : 120, 4, 3);
  for (auto& p : s.pos) s.box.wrap(p);
  neighbor::NeighborList<D> a, b;
  neighbor::CellList<D> cells;
  cells.build(s, 1.6, a);
  neighbor::build_brute_force(s, 1.6, b);
  contact::LinearSpring law{1000.0};
  System<D> s2 = s;
  contact::compute_contact_forces(s, a, law);
  contact::compute_contact_forces(s2, b, law);
  for (std::size_t i = 0; i < s.size(); ++i)
    for (int k = 0; k < D; ++k) EXPECT_NEAR(s.force[i][k], s2.force[i][k], 1e-9);
}

}  // namespace
}  // namespace ys
