// ShearSim with 1, 2 and 3 threads gives bitwise the same positions, velocities, forces, plate
// and residuals (contact/pair_kernel.hpp: every addition happens in the same order for any
// thread count), on a periodic bulk with many neighbour rebuilds and on shear steps from an MS
// packing in 2D and 3D.
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <numbers>

#include "bulk_system.hpp"
#include "yieldscale/protocol/trial.hpp"

namespace ys {
namespace {

// Idle threads sleep instead of spinning (the test may run beside other jobs on two cores).
const bool passive = [] { return setenv("OMP_WAIT_POLICY", "passive", 0) == 0; }();

template <int D>
bool same_bits(const std::vector<Vec<D>>& a, const std::vector<Vec<D>>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(Vec<D>)) == 0;
}

template <int D>
void expect_identical(const protocol::ShearSim<D>& a, const protocol::ShearSim<D>& b) {
  EXPECT_TRUE(same_bits(a.system().pos, b.system().pos));
  EXPECT_TRUE(same_bits(a.system().vel, b.system().vel));
  EXPECT_TRUE(same_bits(a.system().force, b.system().force));
  EXPECT_EQ(std::memcmp(&a.plate()->x, &b.plate()->x, sizeof(Vec<D>)), 0);
  const double ra = a.grain_residual(), rb = b.grain_residual();
  EXPECT_EQ(std::memcmp(&ra, &rb, sizeof ra), 0);
  EXPECT_EQ(a.min_gap_ratio(), b.min_gap_ratio());
  EXPECT_EQ(a.verlet().n_builds(), b.verlet().n_builds());
}

// The 3D periodic bulk (N = 1001: odd pair and particle counts, uneven thread chunks) from a
// random start, so the first steps rebuild the list often.
Params bulk_params() {
  Params p;
  p.dim = 3;
  p.Gamma = 100.0;
  return p;
}
protocol::ShearSim<3> bulk_sim(const Params& p) {
  const long n = 1001;
  const double v_mean = 0.5 * std::numbers::pi / 6.0 * (1.0 + std::pow(p.ratio(), 3));
  const double L = std::cbrt(static_cast<double>(n) * v_mean / 0.64);
  return protocol::ShearSim<3>(p, bulk_system(n, L, p), dynamics::Plate<3>{});
}

// An MS packing of side L, and two shear sims from it set up by setup(a, b), stepped 3000 times
// (mid(b) after 1500), then compared bit for bit.
template <int D, class Setup, class Mid>
void shear_pair(int L, unsigned seed, Setup setup, Mid mid) {
  Params p;
  p.dim = D;
  p.L = L;
  p.seed = seed;
  p.f_tol = 1e-3;
  const protocol::Packing k = protocol::prepare(p);
  ASSERT_EQ(k.prep.outcome, protocol::Outcome::ms) << k.prep.reason;
  auto a = protocol::make_sim<D>(p, k, 0.1);
  auto b = protocol::make_sim<D>(p, k, 0.1);
  setup(a, b);
  for (int s = 0; s < 3000; ++s) {
    a.step();
    b.step();
    if (s == 1500) mid(b);
  }
  expect_identical(a, b);
}

TEST(Threads, BulkBitwiseIdentical) {
  const Params p = bulk_params();
  auto s1 = bulk_sim(p), s2 = bulk_sim(p), s3 = bulk_sim(p);
  s2.set_threads(2);
  s3.set_threads(3);
  for (int s = 0; s < 200; ++s) {
    s1.step();
    s2.step();
    s3.step();
  }
  EXPECT_GT(s1.verlet().n_builds(), 5);  // the random start relaxes: rebuilds are exercised
  expect_identical(s1, s2);
  expect_identical(s1, s3);
}

template <int D>
void shear_case(int L) {
  shear_pair<D>(
      L, 77, [](auto&, auto& b) { b.set_threads(2); },
      [](auto& b) { b.set_threads(3); });  // changing the count mid-run changes nothing either
}

TEST(Threads, Shear2DBitwiseIdentical) { shear_case<2>(6); }
TEST(Threads, Shear3DBitwiseIdentical) { shear_case<3>(5); }

// Pass A's two paths (contact/pair_kernel.hpp: fused SSE2 loop, or batched with the law at the
// CPU's widest width) give bitwise the same trajectory: bulk with rebuilds, shear in 2D and 3D.
TEST(PassA, BatchedAndFusedBitwiseIdentical) {
  const Params p = bulk_params();
  auto a = bulk_sim(p), b = bulk_sim(p);
  a.set_pass_a(contact::PassA::fused);
  b.set_pass_a(contact::PassA::batched);
  ASSERT_FALSE(a.pass_a_batched());
  ASSERT_TRUE(b.pass_a_batched());
  for (int s = 0; s < 200; ++s) {
    a.step();
    b.step();
  }
  EXPECT_GT(a.verlet().n_builds(), 5);
  expect_identical(a, b);
}

template <int D>
void pass_a_shear_case(int L) {
  shear_pair<D>(
      L, 78,
      [](auto& a, auto& b) {
        a.set_pass_a(contact::PassA::fused);
        b.set_pass_a(contact::PassA::batched);
        b.set_threads(2);
      },
      [](auto& b) { b.set_pass_a(contact::PassA::fused); });  // switching mid-run, too
}

TEST(PassA, Shear2DBatchedAndFusedBitwiseIdentical) { pass_a_shear_case<2>(6); }
TEST(PassA, Shear3DBatchedAndFusedBitwiseIdentical) { pass_a_shear_case<3>(5); }

// Every law (contact_law) through the whole engine at every vector width this CPU runs
// (ShearSim::set_simd): the batched stage at each width, the fused loop, and 2 threads, all
// bitwise the same shear trajectory from an MS packing prepared with that law.
template <int D>
void widths_case(const char* law, int L) {
  Params p;
  p.dim = D;
  p.L = L;
  p.seed = 79;
  p.f_tol = 1e-3;
  p.contact_law = law;
  const protocol::Packing k = protocol::prepare(p);
  ASSERT_EQ(k.prep.outcome, protocol::Outcome::ms) << k.prep.reason;
  auto ref = protocol::make_sim<D>(p, k, 0.1);
  ref.set_pass_a(contact::PassA::fused);
  for (int s = 0; s < 1500; ++s) ref.step();
  int checked = 0;
  for (auto w : {contact::SimdWidth::sse2, contact::SimdWidth::avx2, contact::SimdWidth::avx512}) {
    if (!contact::simd_supported(w)) continue;
    SCOPED_TRACE(::testing::Message() << law << " " << contact::simd_name(w));
    auto b = protocol::make_sim<D>(p, k, 0.1);
    b.set_simd(w);
    b.set_pass_a(contact::PassA::batched);
    if (w == contact::SimdWidth::avx2) b.set_threads(2);
    ASSERT_EQ(b.simd(), w);
    ASSERT_TRUE(b.pass_a_batched());
    for (int s = 0; s < 1500; ++s) b.step();
    expect_identical(ref, b);
    ++checked;
  }
  EXPECT_GE(checked, 1);
}

TEST(Widths, Linear2D) { widths_case<2>("linear", 6); }
TEST(Widths, Linear3D) { widths_case<3>("linear", 4); }
TEST(Widths, Hertz2D) { widths_case<2>("hertz", 6); }
TEST(Widths, Hertz3D) { widths_case<3>("hertz", 4); }

}  // namespace
}  // namespace ys
