#include <gtest/gtest.h>

#include <cmath>

#include "yieldscale/analysis/procedure/window_rule.hpp"

namespace ys::analysis {
namespace {

// Points on sizes 8, 16, 32 with Sigma in [0.08, 0.14]; the rule only reads L and sigma.
std::vector<ScalingPoint> grid() {
  std::vector<ScalingPoint> pts;
  for (int L : {8, 16, 32})
    for (double s : {0.08, 0.10, 0.12, 0.14}) pts.push_back({L, s, 0.0, 0.1});
  return pts;
}

ScanEntry window(double x_max, int L_min, std::vector<std::size_t> sel, double sc, double nu,
                 double b, double err = 0.01, double chi2_per_n = 1.0) {
  ScanEntry e;
  e.x_max = x_max;
  e.L_min = L_min;
  e.selected = std::move(sel);
  e.settled = true;
  e.fit.converged = true;
  e.fit.n_points = static_cast<int>(e.selected.size());
  e.fit.dof = e.fit.n_points - kScalingParams;
  e.fit.chi2 = chi2_per_n * e.fit.dof;
  e.fit.p = {sc, nu, b, {0, 0, 0, 0}};
  e.fit.err = {err, 10 * err, 10 * err, {0, 0, 0, 0}};
  return e;
}

std::vector<std::size_t> all_of(int n) {
  std::vector<std::size_t> v;
  for (int i = 0; i < n; ++i) v.push_back(static_cast<std::size_t>(i));
  return v;
}

TEST(WindowRule, RejectionReasons) {
  // 12 points of 3 sizes: dof 5 < 7 with the default rule; with min_dof 1 acceptable.
  const auto pts = grid();
  const SigmaRange range = sigma_range(pts);
  EXPECT_DOUBLE_EQ(range.lo, 0.08);
  EXPECT_DOUBLE_EQ(range.hi, 0.14);
  WindowRule loose;
  loose.min_dof = 1;
  const ScanEntry ok = window(0.3, 8, all_of(12), 0.11, 1.8, 0.57);
  EXPECT_EQ(rejection(ok, pts, range, loose), "");
  EXPECT_EQ(rejection(ok, pts, range, WindowRule{}), "dof = 5 < 7");
  // Two sizes (L >= 16: 8 points): rejected for the sizes, whatever its chi2/n.
  const ScanEntry two = window(0.3, 16, {4, 5, 6, 7, 8, 9, 10, 11}, 0.11, 1.8, 0.57);
  EXPECT_EQ(rejection(two, pts, range, loose), "2 sizes < 3");
  ScanEntry unsettled = ok;
  unsettled.settled = false;
  EXPECT_EQ(rejection(unsettled, pts, range, loose), "point selection did not settle");
  EXPECT_EQ(rejection(window(0.3, 8, all_of(12), 0.11, 1.8, 0.57, 0.01, 3.0), pts, range, loose),
            "chi2/n = 3 >= 2.5");
  // Runaways: Sigma_c outside the sampled range, nu = 2428 (issue #13), beta/nu = 40.
  EXPECT_EQ(rejection(window(0.3, 8, all_of(12), 0.2, 1.8, 0.57), pts, range, loose)
                .rfind("runaway: Sigma_c", 0),
            0u);
  EXPECT_EQ(rejection(window(0.3, 8, all_of(12), 0.11, 2428, 0.57), pts, range, loose)
                .rfind("runaway: nu", 0),
            0u);
  EXPECT_EQ(rejection(window(0.3, 8, all_of(12), 0.11, 1.8, 40), pts, range, loose)
                .rfind("runaway: beta/nu", 0),
            0u);
  ScanEntry nan_err = ok;
  nan_err.fit.err.nu = kNaN;
  EXPECT_EQ(rejection(nan_err, pts, range, loose), "fit errors not finite");
}

TEST(WindowRule, HeadlineIsTheLargestConsistentWindow) {
  const auto pts = grid();
  WindowRule rule;
  rule.min_dof = 1;
  // L_min = 8: X_max 0.2 (10 points), 0.3 (12 points); L_min = 16 has 2 sizes (rejected).
  std::vector<ScanEntry> scan{window(0.2, 8, all_of(10), 0.130, 1.80, 0.57, 0.02),
                              window(0.3, 8, all_of(12), 0.100, 1.85, 0.58, 0.01),
                              window(0.2, 16, {4, 5, 6, 7, 8, 9, 10, 11}, 0.1, 1.8, 0.5),
                              window(0.3, 16, {4, 5, 6, 7, 8, 9, 10, 11}, 0.1, 1.8, 0.5)};
  WindowChoice c = choose_window(scan, pts, rule);
  EXPECT_EQ(c.accepted, (std::vector<std::size_t>{0, 1}));
  ASSERT_TRUE(c.headline.has_value());
  EXPECT_EQ(*c.headline, 1u);  // more dof, agrees with its neighbour
  EXPECT_TRUE(c.consistent);
  // Systematic part from the fit errors: Sigma_c differs by d = 0.03 where the nested windows'
  // difference has variance s^2 = 0.02^2 - 0.01^2 = 3e-4: sys^2 = d^2 - s^2 = 6e-4. nu and
  // beta/nu differ by less than their s (0.05 < sqrt(0.03)): nothing.
  auto sys = systematic_spread(scan, c);
  EXPECT_NEAR(sys[0], std::sqrt(6e-4), 1e-12);
  EXPECT_DOUBLE_EQ(sys[1], 0.0);
  EXPECT_DOUBLE_EQ(sys[2], 0.0);
  // With the bootstrap's spread of the difference instead (s = 0.01): sys^2 = 9e-4 - 1e-4.
  std::vector<std::array<double, 3>> spread(scan.size(), {kNaN, kNaN, kNaN});
  spread[0] = {0.01, kNaN, kNaN};
  sys = systematic_spread(scan, c, spread);
  EXPECT_NEAR(sys[0], std::sqrt(8e-4), 1e-12);

  scan[0].fit.p.sigma_c = 0.110;
  scan[1].fit.p.sigma_c = 0.112;
  scan[0].fit.err.sigma_c = scan[1].fit.err.sigma_c = 0.01;
  // The widest window runs away: the other has no acceptable neighbour, so it is the headline
  // but not consistent (a warning says so). Then the two disagree: the one with the most dof.
  scan[1].fit.p.sigma_c = 0.0601;  // outside the sampled range: runaway
  c = choose_window(scan, pts, rule);
  EXPECT_EQ(c.accepted, (std::vector<std::size_t>{0}));
  EXPECT_EQ(*c.headline, 0u);
  EXPECT_FALSE(c.consistent);  // no acceptable neighbour
  EXPECT_DOUBLE_EQ(systematic_spread(scan, c)[0], 0.0);
  scan[1].fit.p.sigma_c = 0.135;  // inside the range, 2.5 errors away from 0.110
  c = choose_window(scan, pts, rule);
  EXPECT_EQ(c.accepted.size(), 2u);
  EXPECT_FALSE(c.consistent);
  EXPECT_EQ(*c.headline, 1u);

  // Nested windows whose difference is only noise add nothing: |d| <= sqrt(|e_w^2 - e_h^2|).
  scan[1].fit.p.sigma_c = 0.110 + 0.005;
  scan[0].fit.err.sigma_c = 0.01;
  scan[1].fit.err.sigma_c = std::sqrt(0.01 * 0.01 + 0.005 * 0.005 * 1.01);
  c = choose_window(scan, pts, rule);
  ASSERT_TRUE(c.consistent);
  EXPECT_NEAR(systematic_spread(scan, c)[0], 0.0, 1e-12);
}

}  // namespace
}  // namespace ys::analysis
