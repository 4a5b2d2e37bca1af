#include <gtest/gtest.h>

#include <cmath>

#include "synthetic.hpp"
#include "yieldscale/analysis/fit/nu_profile.hpp"

namespace ys::analysis {
namespace {

// Exact model values (no noise, e = 0.05): the profile's minimum is the truth, chi2 ~ 0 there,
// and a nu far from it costs many units of chi2. nu = 2 and Sigma_c = 0.11 are grid nodes
// (0.25 * 32^(42/70) = 2; Sigma_c is the middle of the symmetric X range).
TEST(NuProfile, ExactDataMinimumAtTheTruth) {
  const testing::Truth t{0.11, 2.0, 0.57};
  const ScalingParams p = testing::truth_params(t);
  std::vector<ScalingPoint> pts;
  for (int L : t.sizes) {
    for (double X : t.X) {
      const double sigma = t.sigma_c * (1.0 + X);
      pts.push_back({L, sigma, scaling_model(p, L, sigma), 0.05});
    }
  }
  const NuProfile prof = nu_profile(pts);
  ASSERT_TRUE(prof.ok);
  EXPECT_EQ(prof.dof, static_cast<int>(pts.size()) - kScalingParams);
  ASSERT_EQ(prof.nu.size(), 71u);
  EXPECT_NEAR(prof.nu_best, 2.0, 1e-9);
  EXPECT_LT(prof.chi2_min, 1e-12);
  EXPECT_DOUBLE_EQ(prof.scale, 1.0);
  const std::size_t k = 42;
  EXPECT_NEAR(prof.sigma_c[k], 0.11, 1e-12);
  EXPECT_NEAR(prof.beta_over_nu[k], 0.57, 1e-9);
  EXPECT_NEAR(prof.sigma_c_lo, 0.11 * 0.75, 1e-15);
  EXPECT_NEAR(prof.sigma_c_hi, 0.11 * 1.25, 1e-15);
  // The one-sigma range brackets the truth, closely (exact data, 5 % errors, 5 sizes).
  ASSERT_TRUE(std::isfinite(prof.nu_lo));
  ASSERT_TRUE(std::isfinite(prof.nu_hi));
  EXPECT_LT(prof.nu_lo, 2.0);
  EXPECT_GT(prof.nu_hi, 2.0);
  EXPECT_GT(prof.nu_lo, 1.5);
  EXPECT_LT(prof.nu_hi, 2.7);
  EXPECT_GT(nu_profile_at(pts, prof, 1.0).delta, 25.0);
  EXPECT_NEAR(nu_profile_at(pts, prof, 2.0).delta, 0.0, 1e-9);
  // Sigma_c is found inside the window, not at an edge.
  EXPECT_NEAR(prof.sigma_c_best, 0.11, 1e-12);
  EXPECT_EQ(prof.sigma_c_edge, 0);
  EXPECT_EQ(nu_profile_at(pts, prof, 2.0).sigma_c_edge, 0);
}

// A window whose points all lie above the true Sigma_c (X = 0.04-0.25): the chi2 wants Sigma_c
// below the points, the profile keeps it inside their range, and says that it sits at the lower
// edge (at the minimum and at the true nu).
TEST(NuProfile, SigmaCOutsideTheWindowIsFlaggedAtTheEdge) {
  const testing::Truth t{0.11, 2.0, 0.57};
  const ScalingParams p = testing::truth_params(t);
  std::vector<ScalingPoint> pts;
  for (int L : t.sizes) {
    for (double X : t.X) {
      if (X < 0.0) continue;
      const double sigma = t.sigma_c * (1.0 + X);
      pts.push_back({L, sigma, scaling_model(p, L, sigma), 0.05});
    }
  }
  const NuProfile prof = nu_profile(pts);
  ASSERT_TRUE(prof.ok);
  EXPECT_NEAR(prof.sigma_c_lo, 0.11 * 1.04, 1e-15);
  EXPECT_EQ(prof.sigma_c_edge, -1);
  EXPECT_DOUBLE_EQ(prof.sigma_c_best, prof.sigma_c_lo);
  const NuProfileAt at = nu_profile_at(pts, prof, 2.0);
  EXPECT_EQ(at.sigma_c_edge, -1);
  EXPECT_DOUBLE_EQ(at.sigma_c, prof.sigma_c_lo);
}

// Exponential ensembles (200 trials a point): the one-standard-deviation range of nu covers the
// truth in about 68 % of data sets; 20 seeds, binomial sd 2.1: at least 9 of 20, and the profile
// never claims a range that excludes the truth by a wide margin (Delta < 9 at the truth).
TEST(NuProfile, IntervalCoversTheTruthOnNoisyData) {
  const testing::Truth t{0.11, 1.8, 0.57};
  int covered = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const std::vector<ScalingPoint> pts = testing::synth_points(t, seed);
    const NuProfile prof = nu_profile(pts);
    ASSERT_TRUE(prof.ok);
    const double d = nu_profile_at(pts, prof, t.nu).delta;
    EXPECT_LT(d, 9.0) << "seed " << seed;
    const bool lo_ok = !std::isfinite(prof.nu_lo) || prof.nu_lo <= t.nu;
    const bool hi_ok = !std::isfinite(prof.nu_hi) || prof.nu_hi >= t.nu;
    covered += lo_ok && hi_ok ? 1 : 0;
  }
  EXPECT_GE(covered, 9);
}

TEST(NuProfile, TooFewPointsOrOneSizeIsNotOk) {
  std::vector<ScalingPoint> pts;
  for (int i = 0; i < 7; ++i) pts.push_back({8 + 4 * (i % 2), 0.1 + 0.01 * i, 1.0, 0.1});
  EXPECT_FALSE(nu_profile(pts).ok);  // dof 0
  std::vector<ScalingPoint> one;
  for (int i = 0; i < 12; ++i) one.push_back({8, 0.1 + 0.01 * i, 1.0 + 0.1 * i, 0.1});
  EXPECT_FALSE(nu_profile(one).ok);  // one size
  EXPECT_TRUE(std::isnan(nu_profile_at(one, nu_profile(one), 1.0).delta));
}

}  // namespace
}  // namespace ys::analysis
