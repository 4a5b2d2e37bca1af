// The contact law against analytic values (docs/protocol.md: F = K (1 - r/D_ij), zero beyond contact),
// F = -dU/dr numerically, and Newton's third law through the pair loop, in 2D and 3D.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "yieldscale/contact/linear_spring.hpp"
#include "yieldscale/contact/pair_forces.hpp"
#include "yieldscale/contact/pair_kernel.hpp"
#include "yieldscale/contact/spring_law_batch.hpp"
#include "yieldscale/neighbor/brute_force.hpp"

namespace ys {
namespace {

TEST(LinearSpring, AnalyticValues) {
  const contact::LinearSpring law{1000.0};
  struct Case {
    double r, dij, f, u;
  };
  // f = K (1 - r/dij), u = K dij/2 (1 - r/dij)^2, worked by hand.
  const Case cases[] = {{0.99, 1.0, 10.0, 0.05},
                        {0.9, 1.0, 100.0, 5.0},
                        {1.1, 1.2, 1000.0 / 12.0, 1000.0 * 1.2 / 2.0 / 144.0},
                        {0.7, 1.4, 500.0, 0.5 * 1000.0 * 1.4 * 0.25}};
  for (const auto& c : cases) {
    EXPECT_NEAR(law.force(c.r, c.dij), c.f, 1e-9 * c.f) << c.r << " " << c.dij;
    EXPECT_NEAR(law.energy(c.r, c.dij), c.u, 1e-9 * c.u);
    EXPECT_NEAR(law.force_over_r(c.r, c.dij) * c.r, c.f, 1e-9 * c.f);
  }
  EXPECT_EQ(law.force(1.0, 1.0), 0.0);
  EXPECT_EQ(law.force(1.3, 1.2), 0.0);
  EXPECT_EQ(law.energy(1.5, 1.4), 0.0);
}

TEST(LinearSpring, ForceIsMinusEnergyDerivative) {
  const contact::LinearSpring law{1000.0};
  for (double dij : {1.0, 1.1, 1.2, 1.4})
    for (double x : {0.6, 0.8, 0.95, 0.999}) {
      const double r = x * dij, h = 1e-6;
      const double dUdr = (law.energy(r + h, dij) - law.energy(r - h, dij)) / (2 * h);
      EXPECT_NEAR(-dUdr, law.force(r, dij), 1e-6 * law.force(r, dij) + 1e-9);
    }
}

template <class T>
class PairLoopTest : public ::testing::Test {};
using Dims = ::testing::Types<std::integral_constant<int, 2>, std::integral_constant<int, 3>>;
TYPED_TEST_SUITE(PairLoopTest, Dims);

// Two grains across the periodic boundary: force along the separation, equal and opposite,
// magnitude K (1 - r/D_ij); a third grain out of range feels nothing.
TYPED_TEST(PairLoopTest, NewtonThirdLawAcrossBoundary) {
  constexpr int D = TypeParam::value;
  System<D> s;
  s.box.L = 5.0;
  Vec<D> a{}, b{}, c{};
  a[0] = 0.2;
  a[1] = 2.0;
  b[0] = 4.3;
  b[1] = 2.5;  // image at x = -0.7: separation (-0.9, 0.5[, 0.3])
  c[0] = 2.5;
  c[1] = 2.0;
  if constexpr (D == 3) {
    a[2] = 1.0;
    b[2] = 1.3;
    c[2] = 1.0;
  }
  s.add(a, 1.0, 1, 1, Kind::grain);
  s.add(b, 1.4, 1, 1, Kind::grain);
  s.add(c, 1.0, 1, 1, Kind::grain);
  s.n_grains = 3;
  s.wall_begin = s.plate_begin = 3;
  neighbor::NeighborList<D> nl;
  neighbor::build_brute_force(s, 1.6, nl);
  const contact::LinearSpring law{1000.0};
  const auto st = contact::compute_contact_forces<true>(s, nl, law);
  Vec<D> d{};
  d[0] = -0.9;
  d[1] = 0.5;
  if constexpr (D == 3) d[2] = 0.3;
  const double r = norm(d), dij = 1.2, f = 1000.0 * (1.0 - r / dij);
  ASSERT_LT(r, dij);
  for (int k = 0; k < D; ++k) {
    EXPECT_NEAR(s.force[0][k], -f * d[k] / r, 1e-10);  // on 0, pointing away from 1
    EXPECT_NEAR(s.force[0][k] + s.force[1][k], 0.0, 1e-12);
    EXPECT_EQ(s.force[2][k], 0.0);
  }
  EXPECT_EQ(st.n_contacts, 1u);
  EXPECT_NEAR(st.energy, law.energy(r, dij), 1e-12);
  EXPECT_NEAR(st.min_gap_ratio, r / dij, 1e-12);
}

}  // namespace
}  // namespace ys

// The MS residual's running maximum (pass B): the largest value, and NaN once any value was NaN
// (so a blown-up grain is never hidden behind a finite maximum), whatever the order.
TEST(PairKernel, ResidualMaximumKeepsNaN) {
  using K = ys::contact::PairKernel<2>;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(K::max_nan_sticky(0.0, 3.0), 3.0);
  EXPECT_EQ(K::max_nan_sticky(3.0, 0.0), 3.0);
  EXPECT_EQ(K::max_nan_sticky(1e-300, 4.9e-324), 1e-300);
  EXPECT_EQ(K::max_nan_sticky(2.0, inf), inf);
  EXPECT_TRUE(std::isnan(K::max_nan_sticky(nan, 5.0)));
  EXPECT_TRUE(std::isnan(K::max_nan_sticky(5.0, nan)));
  EXPECT_TRUE(std::isnan(K::max_nan_sticky(inf, -nan)));
  double m = 0.0;
  for (double v : {0.5, nan, 7.0, 0.0, inf}) m = K::max_nan_sticky(m, v);
  EXPECT_TRUE(std::isnan(m));
}

// The batched law stage (contact/spring_law_batch.hpp) at every width this CPU runs gives the
// bits of the scalar law, f = K (1/sqrt(r2) - 1/D) for r2 < D^2 and +0 otherwise, with the
// smallest r/D over contacts; on batches of every length around the vector widths (tails),
// with contacts, non-contacts, r2 exactly D^2 (no contact) and NaN (no contact).
TEST(SpringLawBatch, EveryWidthGivesTheScalarBits) {
  using ys::contact::SimdWidth;
  const double K = 1234.5;
  std::vector<double> r2, d2, inv_d;
  std::uint64_t state = 12345;
  auto uniform = [&state] {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(state >> 11) * 0x1.0p-53;
  };
  for (int q = 0; q < 40; ++q) {
    const double dij = q % 3 == 0 ? 1.0 : q % 3 == 1 ? 1.2 : 1.4;
    d2.push_back(dij * dij);
    inv_d.push_back(1.0 / dij);
    const double r = dij * (0.8 + 0.4 * uniform());
    r2.push_back(q == 7 ? dij * dij : q == 11 ? std::numeric_limits<double>::quiet_NaN() : r * r);
  }
  int checked = 0;
  for (SimdWidth w : {SimdWidth::sse2, SimdWidth::avx2, SimdWidth::avx512}) {
    if (!ys::contact::simd_supported(w)) continue;
    ++checked;
    for (std::size_t n = 0; n <= 19; ++n)
      for (std::size_t start : {std::size_t{0}, std::size_t{1}, std::size_t{21}}) {
        std::vector<double> f(n, -1.0);
        const double mr = ys::contact::spring_f_over_r_at(w, r2.data() + start, d2.data() + start,
                                                          inv_d.data() + start, K, f.data(), n);
        double want_mr = 1.0;
        for (std::size_t q = 0; q < n; ++q) {
          const std::size_t k = start + q;
          const bool contact = r2[k] < d2[k];
          const double want = contact ? K * (1.0 / std::sqrt(r2[k]) - inv_d[k]) : 0.0;
          if (contact) want_mr = std::min(want_mr, std::sqrt(r2[k]) * inv_d[k]);
          EXPECT_EQ(std::bit_cast<std::uint64_t>(f[q]), std::bit_cast<std::uint64_t>(want))
              << ys::contact::simd_name(w) << " n=" << n << " q=" << q;
        }
        EXPECT_EQ(mr, want_mr) << ys::contact::simd_name(w) << " n=" << n;
      }
  }
  EXPECT_GE(checked, 1);
  // The dispatcher's choice is one of the supported widths.
  EXPECT_TRUE(ys::contact::simd_supported(ys::contact::simd_width()));
}
