// The honest intervals of issue #32: no selection in the bootstrap, the profile likelihood, the
// hull, fixed-point windows and the model-light Sigma_c.
#include <gtest/gtest.h>

#include <cmath>

#include "synthetic.hpp"
#include "yieldscale/analysis/fit/fss_scan.hpp"
#include "yieldscale/analysis/fit/profile_likelihood.hpp"
#include "yieldscale/analysis/procedure/bootstrap.hpp"
#include "yieldscale/analysis/procedure/curvature_sigma_c.hpp"
#include "yieldscale/analysis/procedure/headline.hpp"

namespace ys::analysis {
namespace {

std::vector<double> uniform(int n) {  // 0, 1, ..., n-1
  std::vector<double> v;
  for (int i = 0; i < n; ++i) v.push_back(i);
  return v;
}

TEST(SelectionFree, EveryResampleOkIsTheOrderStatisticInterval) {
  const SelectionFree s = selection_free_interval(uniform(100), 100, 0.68);
  ASSERT_TRUE(s.determined);
  EXPECT_EQ(s.lo, 16.0);  // 68 of 100 inside: 16 dropped below, 16 above
  EXPECT_EQ(s.hi, 83.0);
}

TEST(SelectionFree, FailedResamplesWidenTheInterval) {
  // 80 of 100 gave a value: the interval must hold 68 of all 100, so only 12 of the 80 values
  // fall outside it (6 on each side), where dropping the failures would give 54 of 80 inside.
  const SelectionFree s = selection_free_interval(uniform(80), 100, 0.68);
  ASSERT_TRUE(s.determined);
  EXPECT_EQ(s.lo, 6.0);
  EXPECT_EQ(s.hi, 73.0);
  const SelectionFree dropped = selection_free_interval(uniform(80), 80, 0.68);
  EXPECT_GT(s.hi - s.lo, dropped.hi - dropped.lo);
}

TEST(SelectionFree, TooManyFailuresLeaveItNotDetermined) {
  const SelectionFree s = selection_free_interval(uniform(67), 100, 0.68);
  EXPECT_FALSE(s.determined);
  EXPECT_TRUE(std::isnan(s.lo));
  EXPECT_TRUE(selection_free_interval(uniform(68), 100, 0.68).determined);
  EXPECT_FALSE(selection_free_interval(uniform(94), 100, 0.95).determined);
  // A non-finite value is a failure too.
  std::vector<double> v = uniform(68);
  v[3] = std::nan("");
  EXPECT_FALSE(selection_free_interval(v, 100, 0.68).determined);
}

TEST(Uncertainty, FailedResamplesMakeTheHeadlineIntervalNotDetermined) {
  std::vector<double> boot;
  for (int i = 0; i < 120; ++i) boot.push_back(0.1 + 0.001 * (i - 60));
  const Uncertainty ok = combine_uncertainty(0.1, boot, 0.0, 120);
  EXPECT_TRUE(std::isfinite(ok.i68[0]));
  const Uncertainty bad = combine_uncertainty(0.1, boot, 0.0, 200);  // 120 of 200 < 68 %
  EXPECT_TRUE(std::isnan(bad.i68[0]));
  EXPECT_TRUE(std::isnan(bad.err));
}

TEST(Uncertainty, WidenedToTheProfileAndClippedAtThePhysicalBound) {
  std::vector<double> boot;
  for (int i = 0; i <= 100; ++i) boot.push_back(1.0 + 0.002 * (i - 50));  // 0.9 .. 1.1
  Uncertainty u = combine_uncertainty(1.0, boot, 0.0);
  Profile1D p;
  p.i68 = {0.5, 1.05};
  p.i95 = {0.2, 3.0};
  p.open_hi95 = true;
  widen_to_profile(u, p, 0.0);
  EXPECT_DOUBLE_EQ(u.i68[0], 0.5);     // the profile is wider below
  EXPECT_NEAR(u.i68[1], 1.068, 1e-9);  // the bootstrap above
  EXPECT_FALSE(u.open68[0] || u.open68[1]);
  EXPECT_DOUBLE_EQ(u.i95[0], 0.2);
  EXPECT_DOUBLE_EQ(u.i95[1], 3.0);
  EXPECT_TRUE(u.open95[1]);
  Profile1D q;
  q.i68 = {-0.4, 1.2};  // below nu's physical bound
  Uncertainty v = combine_uncertainty(1.0, boot, 0.0);
  widen_to_profile(v, q, 0.0);
  EXPECT_EQ(v.i68[0], 0.0);
  EXPECT_TRUE(v.open68[0]);
}

TEST(Profile, CrossingIsInterpolatedAndOpenAtTheEdge) {
  const std::vector<double> x{0, 1, 2, 3, 4};
  const Crossing c = profile_crossing(x, {4, 2, 0, 0.5, 3}, 1.0);
  EXPECT_DOUBLE_EQ(c.lo, 1.5);
  EXPECT_DOUBLE_EQ(c.hi, 3.2);
  EXPECT_FALSE(c.open_lo || c.open_hi);
  const Crossing d = profile_crossing(x, {0.2, 0, 0.5, 0.9, 0.95}, 1.0);
  EXPECT_TRUE(d.open_lo);
  EXPECT_TRUE(d.open_hi);
  EXPECT_EQ(d.lo, 0.0);
  EXPECT_EQ(d.hi, 4.0);
}

// At a grid node the profile's chi2 with beta/nu free is the 5-parameter linear fit's.
TEST(Profile, NodeChi2MatchesTheFixedSigmaCNuFit) {
  const testing::Truth t{0.11, 1.8, 0.57};
  const auto pts = testing::synth_points(t, 3);
  ProfileOptions opt;
  opt.n_sigma_c = 3;
  opt.n_nu = 3;
  opt.nu_min = 1.0;
  opt.nu_max = 4.0;  // nodes 1, 2, 4
  opt.bn_min = -5.0;
  opt.bn_max = 5.0;
  const ProfileResult r = profile_likelihood(pts, 0.10, 0.12, kNaN, opt);
  ASSERT_TRUE(r.ok);
  ScalingParams p;
  double chi2 = kNaN;
  ASSERT_TRUE(fit_fixed_sigma_c_nu(pts, 0.11, 2.0, p, chi2));
  const double delta = (chi2 - r.chi2_min) / r.scale;
  EXPECT_NEAR(r.delta_sc_nu[1 * 3 + 1], delta, 1e-6 * std::max(1.0, delta));
}

TEST(Profile, ExactModelIntervalHoldsTheTruthAndBoundsSigmaC) {
  const testing::Truth t{0.11, 1.8, 0.57};
  int covered = 0;
  for (std::uint64_t seed : {21u, 22u, 23u, 24u, 25u}) {
    const auto pts = testing::synth_points(t, seed);
    const ProfileResult r = profile_likelihood(pts, 0.08, 0.14, kNaN);
    ASSERT_TRUE(r.ok);
    EXPECT_GE(r.scale, 1.0);
    for (double d : r.sigma_c.delta)
      if (std::isfinite(d)) EXPECT_GE(d, -1e-9);
    // 200 trials a point at 5 sizes: Sigma_c is bounded on both sides well inside the range.
    EXPECT_FALSE(r.sigma_c.open_lo68 || r.sigma_c.open_hi68) << seed;
    EXPECT_LT(r.sigma_c.i95[1] - r.sigma_c.i95[0], 0.03) << seed;
    covered += r.sigma_c.i95[0] <= t.sigma_c && t.sigma_c <= r.sigma_c.i95[1];
  }
  EXPECT_GE(covered, 4);
}

// Noiseless points of the exact model: the curvature in ln L vanishes at Sigma_c (x = 0 at every
// L) and changes sign there, so the crossing is Sigma_c up to the linear interpolation.
TEST(Curvature, NoiselessExactModelCrossesAtSigmaC) {
  const testing::Truth t{0.11, 1.8, 0.57};
  const ScalingParams p = testing::truth_params(t);
  std::vector<PointTrials> pts;
  for (int L : t.sizes) {
    for (double X : {-0.2, -0.1, -0.03, 0.02, 0.1, 0.2}) {
      const double sigma = t.sigma_c * (1.0 + X);
      const double mean = std::exp(-scaling_model(p, L, sigma));
      pts.push_back({L, sigma, {mean, mean}, {false, false}, {0, 1}, {}, 0});
    }
  }
  const auto triples = curvature_triples(pts, Estimator::mean_mle);
  ASSERT_EQ(triples.size(), 3u);
  for (const auto& tr : triples) {
    ASSERT_TRUE(std::isfinite(tr.sigma_c));
    EXPECT_NEAR(tr.sigma_c, t.sigma_c, 0.05 * t.sigma_c * 0.5);  // within the grid's spacing
    EXPECT_LT(tr.kappa.front(), 0.0);
    EXPECT_GT(tr.kappa.back(), 0.0);
  }
  const CurvatureEstimate c = curvature_sigma_c(pts, Estimator::mean_mle, 20, 5);
  EXPECT_EQ(c.L3, 32);
  EXPECT_EQ(c.sigma_c, triples.back().sigma_c);
}

TEST(Curvature, ExponentialTrialsGiveAnIntervalNearTheTruth) {
  const testing::Truth t{0.11, 1.8, 0.57};
  const auto recs = testing::synth_records(t, 8);
  std::vector<PointTrials> pts;
  for (const auto& r : recs) {
    if (pts.empty() || pts.back().L != r.L || pts.back().sigma != r.sigma) {
      pts.push_back({r.L, r.sigma, {}, {}, {}, {}, 0});
    }
    pts.back().gammas.push_back(r.strain);
    pts.back().censored.push_back(false);
    pts.back().trial_ids.push_back(r.trial);
  }
  const CurvatureEstimate c = curvature_sigma_c(pts, Estimator::mean_mle, 100, 9);
  ASSERT_TRUE(c.i95.determined) << c.i95.n_ok;
  EXPECT_LE(c.i95.lo, t.sigma_c);
  EXPECT_GE(c.i95.hi, t.sigma_c);
}

// Every fixed point of a window is one: its fit selects exactly its points.
TEST(FixedPoints, EachSelectsItselfAtItsOwnSigmaC) {
  const testing::Truth t{0.11, 1.8, 0.57};
  const auto pts = testing::synth_points(t, 4);
  ScanOptions so;
  const auto fps = window_fixed_points(pts, 0.15, 8, so);
  ASSERT_FALSE(fps.empty());
  for (const auto& e : fps) {
    EXPECT_TRUE(e.settled);
    EXPECT_EQ(select_points(pts, e.fit.p.sigma_c, 0.15, 8), e.selected);
  }
  for (const auto& e : fss_scan(pts, so)) {
    if (e.settled && e.fit.converged) {
      EXPECT_EQ(select_points(pts, e.fit.p.sigma_c, e.x_max, e.L_min), e.selected)
          << e.x_max << " " << e.L_min;
    }
  }
}

}  // namespace
}  // namespace ys::analysis
