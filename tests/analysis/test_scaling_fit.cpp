#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "synthetic.hpp"
#include "yieldscale/analysis/scaling_fit.hpp"

namespace ys::analysis {
namespace {

TEST(ScalingFit, ModelByHand) {
  // L = 10, Sigma = 0.2, Sigma_c = 0.1, nu = 1: x = 1; poly = 0.5 - 1 + 0.2 + 0.1 = -0.2;
  // -(beta/nu) log L = -0.5 log 10.
  const ScalingParams p{0.1, 1.0, 0.5, {0.5, -1.0, 0.2, 0.1}};
  EXPECT_NEAR(scaling_model(p, 10, 0.2), -0.2 - 0.5 * std::log(10.0), 1e-12);
}

TEST(ScalingFit, Chi2PerDofByHand) {
  const ScalingParams p{0.1, 1.5, 0.6, {0.2, -0.8, 0.1, 0.0}};
  const double r[6] = {1.0, -1.0, 2.0, 0.0, 0.5, -0.5};  // chi2 = 6.5
  const double e[6] = {0.1, 0.2, 0.05, 0.3, 0.1, 0.02};
  std::vector<ScalingPoint> pts;
  for (int i = 0; i < 6; ++i) {
    const int L = 8 + 4 * (i % 2);
    const double sigma = 0.08 + 0.01 * i;
    pts.push_back({L, sigma, scaling_model(p, L, sigma) + r[i] * e[i], e[i]});
  }
  EXPECT_NEAR(scaling_chi2(pts, p), 6.5, 1e-10);
  EXPECT_NEAR(reduced_chi2(6.5, 6, 3), 6.5 / 3.0, 1e-15);  // n = points - params
  EXPECT_TRUE(std::isnan(reduced_chi2(6.5, 6, 6)));        // n = 0
  EXPECT_TRUE(std::isnan(reduced_chi2(6.5, 6, 7)));
}

TEST(ScalingFit, TooFewPointsDoesNotFit) {
  std::vector<ScalingPoint> pts{{8, 0.1, 1.0, 0.1}, {16, 0.11, 1.2, 0.1}, {16, 0.12, 1.3, 0.1}};
  const ScalingFit f = fit_scaling(pts, grid_start(pts));
  EXPECT_FALSE(f.converged);
  EXPECT_EQ(f.dof, -4);
}

// Recovery and coverage on synthetic data for three parameter sets (one near the paper's 2D
// shear values, two far from it). 20 repetitions each; the 2-sigma interval of a well-specified
// LM fit should cover the truth ~95% of the time, we require >= 70% per parameter and set so
// that a test failure means a real error in the fit or its errors, not bad luck
// (P(<= 13 of 20 | p = 0.95) ~ 1e-5). Bias: Sigma_c and nu must be within 3% on average;
// beta/nu is only determined to ~20-60% per fit by this design (log L spans 1.4), so its mean
// bias must be consistent with zero: below 3 (mean error)/sqrt(reps).
TEST(ScalingFit, SyntheticRecoveryAndCoverage) {
  const testing::Truth sets[] = {{0.11, 1.8, 0.57}, {0.3, 1.2, 0.8}, {0.05, 2.2, 0.4}};
  const int reps = 20;
  std::uint64_t seed = 100;
  for (const auto& t : sets) {
    int cover[3] = {0, 0, 0}, converged = 0;
    double rel[3] = {0, 0, 0}, err_sum[3] = {0, 0, 0};
    for (int k = 0; k < reps; ++k) {
      const auto pts = testing::synth_points(t, seed++);
      const ScalingFit f = fit_scaling(pts, grid_start(pts));
      if (!f.converged) continue;
      ++converged;
      const double est[3] = {f.p.sigma_c, f.p.nu, f.p.beta_over_nu};
      const double err[3] = {f.err.sigma_c, f.err.nu, f.err.beta_over_nu};
      const double tru[3] = {t.sigma_c, t.nu, t.b};
      for (int j = 0; j < 3; ++j) {
        cover[j] += std::abs(est[j] - tru[j]) <= 2.0 * err[j] ? 1 : 0;
        rel[j] += (est[j] - tru[j]) / tru[j];
        err_sum[j] += err[j] / tru[j];
      }
    }
    ASSERT_EQ(converged, reps);
    std::printf(
        "truth (%g, %g, %g): 2-sigma coverage Sc %d/%d nu %d/%d b %d/%d; mean rel. "
        "bias %.4f %.4f %.4f\n",
        t.sigma_c, t.nu, t.b, cover[0], reps, cover[1], reps, cover[2], reps, rel[0] / reps,
        rel[1] / reps, rel[2] / reps);
    for (int j = 0; j < 3; ++j) EXPECT_GE(cover[j], 14) << "parameter " << j;
    EXPECT_LT(std::abs(rel[0] / reps), 0.03);
    EXPECT_LT(std::abs(rel[1] / reps), 0.03);
    EXPECT_LT(std::abs(rel[2] / reps), 3.0 * err_sum[2] / reps / std::sqrt(1.0 * reps));
  }
}

}  // namespace
}  // namespace ys::analysis
