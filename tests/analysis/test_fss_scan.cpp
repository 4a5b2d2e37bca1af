#include <gtest/gtest.h>

#include "synthetic.hpp"
#include "yieldscale/analysis/fit/fss_scan.hpp"

namespace ys::analysis {
namespace {

ScanEntry entry(bool converged, int n_points, double chi2, double sc, double sc_err, double nu,
                double nu_err, double b, double b_err) {
  ScanEntry e;
  e.fit.converged = converged;
  e.fit.n_points = n_points;
  e.fit.dof = n_points - kScalingParams;
  e.fit.chi2 = chi2;
  e.fit.p = {sc, nu, b, {0, 0, 0, 0}};
  e.fit.err = {sc_err, nu_err, b_err, {0, 0, 0, 0}};
  return e;
}

TEST(FssScan, SummaryFollowsTheRules) {
  std::vector<ScanEntry> s{
      entry(true, 15, 12.0, 0.10, 0.01, 1.6, 0.2, 0.50, 0.05),  // chi2/n 1.5: good
      entry(true, 15, 8.8, 0.12, 0.02, 2.0, 0.4, 0.60, 0.07),   // 1.1: good, best
      entry(true, 15, 24.0, 0.30, 0.01, 5.0, 0.1, 2.00, 0.01),  // 3.0: poor
      entry(false, 15, 8.0, 0.20, 0.01, 1.0, 0.1, 1.00, 0.01),  // not converged
      entry(true, 7, 0.0, 0.20, 0.01, 1.0, 0.1, 1.00, 0.01),    // dof 0
      entry(true, 12, 3.0, 0.11, 0.00, 1.8, 0.3, 0.55, 0.06)};  // 0.6: good
  const ScanSummary sum = summarize_scan(s, 2.5);
  EXPECT_EQ(sum.n_good, 3);
  EXPECT_TRUE(s[0].good && s[1].good && s[5].good);
  EXPECT_FALSE(s[2].good || s[3].good || s[4].good);
  // mean of good values; (max - min)/2 + mean one-sigma error.
  EXPECT_NEAR(sum.sigma_c.value, 0.11, 1e-12);
  EXPECT_NEAR(sum.sigma_c.err, 0.01 + 0.01, 1e-12);
  EXPECT_NEAR(sum.nu.value, 1.8, 1e-12);
  EXPECT_NEAR(sum.nu.err, 0.2 + 0.3, 1e-12);
  EXPECT_NEAR(sum.beta_over_nu.value, 0.55, 1e-12);
  EXPECT_NEAR(sum.beta_over_nu.err, 0.05 + 0.06, 1e-12);

  // The threshold is a parameter: at 3.5 the chi2/n = 3 fit joins.
  const ScanSummary loose = summarize_scan(s, 3.5);
  EXPECT_EQ(loose.n_good, 4);
  // A runaway good fit is left out of the summary (issue #13: nu = 2428 +- 1.45e6 had entered it).
  std::vector<ScanEntry> with_runaway = s;
  with_runaway.push_back(entry(true, 15, 15.0, 0.11, 0.01, 2428.0, 1.45e6, 0.55, 0.06));
  std::vector<bool> runaway(with_runaway.size(), false);
  runaway.back() = true;
  const ScanSummary clean = summarize_scan(with_runaway, 2.5, runaway);
  EXPECT_EQ(clean.n_good, 3);
  EXPECT_EQ(clean.n_runaway, 1);
  EXPECT_NEAR(clean.nu.value, 1.8, 1e-12);
  EXPECT_NEAR(clean.nu.err, 0.2 + 0.3, 1e-12);
  // No good fit: null summary.
  std::vector<ScanEntry> bad{s[2], s[3]};
  const ScanSummary none = summarize_scan(bad, 2.5);
  EXPECT_EQ(none.n_good, 0);
  EXPECT_TRUE(std::isnan(none.sigma_c.value));
}

TEST(FssScan, SelectionWindow) {
  std::vector<ScalingPoint> pts{
      {8, 0.08, 0, 1}, {8, 0.1, 0, 1}, {16, 0.12, 0, 1}, {16, 0.131, 0, 1}, {32, 0.1, 0, 1}};
  // X = |Sigma - 0.1|/0.1 <= 0.2, L >= 8: the first three and the last; boundary included.
  EXPECT_EQ(select_points(pts, 0.1, 0.2, 8), (std::vector<std::size_t>{0, 1, 2, 4}));
  EXPECT_EQ(select_points(pts, 0.1, 0.2, 16), (std::vector<std::size_t>{2, 4}));
}

TEST(FssScan, ScanOnSyntheticDataFindsTruth) {
  const testing::Truth t{0.11, 1.8, 0.57};
  const auto pts = testing::synth_points(t, 5);
  ScanOptions opt;
  std::vector<ScanEntry> scan = fss_scan(pts, opt);
  EXPECT_EQ(scan.size(), 4u * 4u);  // 4 X_max x L_min in {8, 12, 16, 24}
  const ScanSummary sum = summarize_scan(scan, opt.good_chi2_max);
  ASSERT_GE(sum.n_good, 4);
  EXPECT_NEAR(sum.sigma_c.value, t.sigma_c, std::max(sum.sigma_c.err, 0.005));
  EXPECT_NEAR(sum.nu.value, t.nu, sum.nu.err);
  EXPECT_NEAR(sum.beta_over_nu.value, t.b, sum.beta_over_nu.err);
}

}  // namespace
}  // namespace ys::analysis
