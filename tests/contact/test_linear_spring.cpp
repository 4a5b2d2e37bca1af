// The contact law against analytic values (PROTOCOL.md: F = K (1 - r/D_ij), zero beyond contact),
// F = -dU/dr numerically, and Newton's third law through the pair loop, in 2D and 3D.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "yieldscale/contact/linear_spring.hpp"
#include "yieldscale/contact/pair_kernel.hpp"
#include "yieldscale/contact/pair_forces.hpp"
#include "yieldscale/neighbor/brute_force.hpp"

namespace ys {
namespace {

TEST(LinearSpring, AnalyticValues) {
  const contact::LinearSpring law{1000.0};
  struct Case { double r, dij, f, u; };
  // f = K (1 - r/dij), u = K dij/2 (1 - r/dij)^2, worked by hand.
  const Case cases[] = {{0.99, 1.0, 10.0, 0.05},      {0.9, 1.0, 100.0, 5.0},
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
  a[0] = 0.2; a[1] = 2.0;
  b[0] = 4.3; b[1] = 2.5;  // image at x = -0.7: separation (-0.9, 0.5[, 0.3])
  c[0] = 2.5; c[1] = 2.0;
  if constexpr (D == 3) { a[2] = 1.0; b[2] = 1.3; c[2] = 1.0; }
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
  d[0] = -0.9; d[1] = 0.5;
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
