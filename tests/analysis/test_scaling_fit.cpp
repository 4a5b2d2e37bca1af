#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "synthetic.hpp"
#include "yieldscale/analysis/fit/scaling_fit.hpp"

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

// Noiseless points of the corrected model (errors 0.01): the correction fit started from the
// truth with c = 0 recovers c and every parameter, for omega = 1 and omega = 0.5, and its chi2
// is ~0; the 7-parameter fit of the same points is biased in beta/nu and has chi2 > 4.
TEST(ScalingFit, CorrectionRecoversNoiselessCorrectedModel) {
  const testing::Truth t{0.11, 1.8, 0.57};
  const ScalingParams truth = testing::truth_params(t);
  for (double omega : {1.0, 0.5}) {
    std::vector<ScalingPoint> pts;
    for (int L : t.sizes) {
      for (double X : t.X) {
        const double sigma = t.sigma_c * (1.0 + X);
        pts.push_back({L, sigma, correction_model(truth, 2.0, omega, L, sigma), 0.01});
      }
    }
    const CorrectionFit cf = fit_scaling_correction(pts, truth, omega);
    ASSERT_TRUE(cf.fit.converged) << "omega " << omega;
    EXPECT_EQ(cf.fit.dof, 40 - 8);
    EXPECT_EQ(cf.omega, omega);
    EXPECT_NEAR(cf.c, 2.0, 1e-4) << "omega " << omega;
    EXPECT_NEAR(cf.fit.p.beta_over_nu, 0.57, 1e-5);
    EXPECT_NEAR(cf.fit.p.nu, 1.8, 1e-5);
    EXPECT_NEAR(cf.fit.p.sigma_c, 0.11, 1e-7);
    EXPECT_LT(cf.fit.chi2, 1e-6);
    EXPECT_GT(cf.c_err, 0.0);
    const ScalingFit plain = fit_scaling(pts, truth);
    ASSERT_TRUE(plain.converged);
    EXPECT_GT(plain.chi2, 4.0);                              // the correction is visible
    EXPECT_GT(std::abs(plain.p.beta_over_nu - 0.57), 0.05);  // and biases beta/nu
  }
  // c = 0 points: c = 0 exactly.
  std::vector<ScalingPoint> exact;
  for (int L : t.sizes)
    for (double X : t.X) {
      const double sigma = t.sigma_c * (1.0 + X);
      exact.push_back({L, sigma, scaling_model(truth, L, sigma), 0.01});
    }
  ScalingParams start = truth;  // not the exact minimum: a fit that starts at chi2 = 0 stalls
  start.poly[0] += 0.01;
  start.beta_over_nu += 0.01;
  const CorrectionFit c0 = fit_scaling_correction(exact, start);
  ASSERT_TRUE(c0.fit.converged);
  EXPECT_NEAR(c0.c, 0.0, 1e-5);
  EXPECT_NEAR(c0.fit.p.beta_over_nu, 0.57, 1e-6);
  EXPECT_EQ(c0.omega, 1.0);  // the default
}

// Exact-model ensembles (200 trials a point), three seeds: from the 7-parameter fit, the
// correction fit has c consistent with 0 (|c| < 2 c_err), a chi2 no larger than the plain fit's,
// and a beta/nu error larger than the plain fit's (the correction is degenerate in part with
// beta/nu over L = 8 .. 32).
TEST(ScalingFit, CorrectionIsZeroOnExactModel) {
  const testing::Truth t{0.11, 1.8, 0.57};
  for (std::uint64_t seed : {21u, 22u, 23u}) {
    const auto pts = testing::synth_points(t, seed);
    const ScalingFit plain = fit_scaling(pts, grid_start(pts));
    ASSERT_TRUE(plain.converged);
    const CorrectionFit cf = fit_scaling_correction(pts, plain.p);
    ASSERT_TRUE(cf.fit.converged) << "seed " << seed;
    EXPECT_LT(std::abs(cf.c), 2.0 * cf.c_err) << "seed " << seed << " c = " << cf.c;
    // With 200 trials a point over L = 8 .. 32, c is determined only to a few units (c_err ~
    // 3.5): the correction is nearly degenerate with beta/nu and a0. Neither free nor sharp.
    EXPECT_GT(cf.c_err, 1.0) << "seed " << seed;
    EXPECT_LT(cf.c_err, 6.0) << "seed " << seed;
    EXPECT_LE(cf.fit.chi2, plain.chi2 + 1e-6);
    EXPECT_GT(cf.fit.err.beta_over_nu, plain.err.beta_over_nu);
    EXPECT_NEAR(cf.fit.p.beta_over_nu, 0.57, 3.0 * cf.fit.err.beta_over_nu);
  }
}

TEST(ScalingFit, CorrectionNeedsThreeSizesAndNinePoints) {
  const testing::Truth t{0.11, 1.8, 0.57};
  const ScalingParams truth = testing::truth_params(t);
  std::vector<ScalingPoint> two;  // 16 points, 2 sizes
  for (int L : {8, 16})
    for (double X : t.X) two.push_back({L, t.sigma_c * (1 + X), 0.0, 0.1});
  const CorrectionFit f2 = fit_scaling_correction(two, truth);
  EXPECT_FALSE(f2.fit.converged);
  EXPECT_EQ(f2.fit.dof, 16 - 8);
  std::vector<ScalingPoint> eight(two.begin(), two.begin() + 8);
  eight[7].L = 32;
  eight[6].L = 16;
  EXPECT_FALSE(fit_scaling_correction(eight, truth).fit.converged);  // dof = 0
}

}  // namespace
}  // namespace ys::analysis
