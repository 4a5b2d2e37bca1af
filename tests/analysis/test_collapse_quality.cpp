#include <gtest/gtest.h>

#include "synthetic.hpp"
#include "yieldscale/analysis/fit/collapse_quality.hpp"
#include "yieldscale/analysis/stats/nu_j.hpp"

namespace ys::analysis {
namespace {

TEST(CollapseQuality, SmallestAtTruthAndMinimiserNearTruth) {
  const testing::Truth t{0.3, 1.2, 0.8};
  const auto pts = testing::synth_points(t, 21);
  const double s_true = hh_quality(pts, t.sigma_c, t.nu, t.b);
  EXPECT_LT(s_true, 2.0);  // ~1 for a collapse consistent with the errors
  EXPECT_GT(hh_quality(pts, 1.05 * t.sigma_c, t.nu, t.b), s_true);
  EXPECT_GT(hh_quality(pts, 0.95 * t.sigma_c, t.nu, t.b), s_true);
  EXPECT_GT(hh_quality(pts, t.sigma_c, 1.3 * t.nu, t.b), s_true);
  EXPECT_GT(hh_quality(pts, t.sigma_c, t.nu, t.b + 0.2), s_true);

  ScalingParams start = testing::truth_params(t);
  start.sigma_c *= 1.03;
  start.nu *= 1.2;
  start.beta_over_nu -= 0.1;
  const HHResult r = minimise_hh(pts, start);
  ASSERT_TRUE(r.converged);
  EXPECT_LE(r.S, s_true);
  EXPECT_NEAR(r.sigma_c, t.sigma_c, 0.02 * t.sigma_c);
  EXPECT_NEAR(r.nu, t.nu, 0.2 * t.nu);
  EXPECT_NEAR(r.beta_over_nu, t.b, 0.15);
  // Errors are null (NaN) only when the Hessian is not positive definite.
  if (std::isfinite(r.sigma_c_err)) {
    EXPECT_GT(r.sigma_c_err, 0.0);
    EXPECT_GT(r.nu_err, 0.0);
  }
}

TEST(NuJ, FixedAndFittedPhiJ) {
  const std::vector<double> L{4, 6, 8, 12, 16, 24};
  std::vector<double> phi, sem(L.size(), 1e-4);
  const double noise[6] = {0.5, -1.0, 0.3, 0.8, -0.4, 0.2};  // in units of sem
  for (std::size_t i = 0; i < L.size(); ++i) {
    phi.push_back(0.643 - 0.1 * std::pow(L[i], -1.25) + noise[i] * sem[i]);
  }
  const NuJResult fixed = fit_nu_j(L, phi, sem, 0.643);
  ASSERT_TRUE(fixed.ok);
  EXPECT_NEAR(fixed.nu_J, 0.8, 3.0 * fixed.nu_J_err);
  EXPECT_NEAR(fixed.nu_J, 0.8, 0.05);
  const NuJResult fitted = fit_nu_j(L, phi, sem, std::nullopt);
  ASSERT_TRUE(fitted.ok);
  EXPECT_TRUE(fitted.phi_J_fitted);
  EXPECT_NEAR(fitted.phi_J, 0.643, 0.002);
  EXPECT_NEAR(fitted.nu_J, 0.8, 3.0 * fitted.nu_J_err);
  // phi_J below the data or too few sizes: no fit.
  EXPECT_FALSE(fit_nu_j(L, phi, sem, 0.6).ok);
  EXPECT_FALSE(fit_nu_j({4, 8}, {0.6, 0.62}, {1e-3, 1e-3}, 0.643).ok);
}

}  // namespace
}  // namespace ys::analysis
