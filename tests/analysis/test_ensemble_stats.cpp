#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "yieldscale/analysis/numerics/rng.hpp"
#include "yieldscale/analysis/stats/ensemble_stats.hpp"
#include "yieldscale/analysis/stats/exponential_gof.hpp"

namespace ys::analysis {
namespace {

TEST(EnsembleStats, MeanSemMedian) {
  const MeanSem m = mean_sem({1, 2, 3, 4});
  EXPECT_DOUBLE_EQ(m.mean, 2.5);
  EXPECT_NEAR(m.sem, std::sqrt(5.0 / 3.0) / 2.0, 1e-15);
  EXPECT_TRUE(std::isnan(mean_sem({1.0}).sem));
  EXPECT_DOUBLE_EQ(median({3, 1, 2}), 2.0);
  EXPECT_DOUBLE_EQ(median({4, 1, 2, 3}), 2.5);
  // A NaN (sorting it is undefined behaviour) gives NaN, wherever it is.
  for (int at = 0; at < 4; ++at) {
    std::vector<double> v{4, 1, 2, 3};
    v[at] = std::nan("");
    EXPECT_TRUE(std::isnan(median(v))) << at;
  }
}

TEST(EnsembleStats, MleFormula) {
  // sum = 1 + 2 + 10 + 10 = 23, n_ms = 2.
  const MeanSem m = exponential_mle({1, 2, 10, 10}, {false, false, true, true});
  EXPECT_DOUBLE_EQ(m.mean, 11.5);
  EXPECT_DOUBLE_EQ(m.sem, 11.5 / std::sqrt(2.0));
  EXPECT_EQ(m.n, 2);
  EXPECT_TRUE(std::isnan(exponential_mle({10}, {true}).mean));
}

TEST(EnsembleStats, RobustMleErrorFormula) {
  // mean 11.5; residuals 1 - 11.5, 2 - 11.5, 10, 10: sum of squares 400.5, / n_ms^2 = 4,
  // times N/(N-1) = 4/3: variance 133.5.
  const MeanSem m = exponential_mle_robust({1, 2, 10, 10}, {false, false, true, true});
  EXPECT_DOUBLE_EQ(m.mean, 11.5);
  EXPECT_NEAR(m.sem, std::sqrt(133.5), 1e-12);
  EXPECT_EQ(m.n, 2);
  EXPECT_TRUE(std::isnan(exponential_mle_robust({10}, {true}).mean));
  EXPECT_TRUE(std::isnan(exponential_mle_robust({3}, {false}).sem));
  // Nothing censored: the paper's e_i, the sample standard deviation over sqrt(N).
  const std::vector<double> g{0.3, 1.7, 0.05, 2.4, 0.9};
  EXPECT_NEAR(exponential_mle_robust(g, std::vector<bool>(g.size(), false)).sem, mean_sem(g).sem,
              1e-15);
}

// The robust error follows the spread of the values, the Fisher error mean/sqrt(n_ms) does not:
// for exponential values they agree; for a peaked (sum of 4 exponentials, CV 1/2) and a broad
// (mixture, CV > 1) distribution the robust one matches the sample sd/sqrt(N) and the Fisher one
// is off by the CV.
TEST(EnsembleStats, RobustMleErrorTracksTheSpreadNotTheModel) {
  ResampleRng rng(11);
  const int n = 4000;
  std::vector<double> expo(n), peaked(n), broad(n);
  for (int i = 0; i < n; ++i) {
    expo[i] = rng.exponential(1.0);
    double s = 0.0;
    for (int k = 0; k < 4; ++k) s += rng.exponential(0.25);
    peaked[i] = s;
    broad[i] = i % 10 == 0 ? rng.exponential(5.0) : rng.exponential(0.5);
  }
  const std::vector<bool> none(n, false);
  for (const auto* g : {&expo, &peaked, &broad}) {
    const MeanSem robust = exponential_mle_robust(*g, none);
    const MeanSem fisher = exponential_mle(*g, none);
    const MeanSem plain = mean_sem(*g);
    EXPECT_NEAR(robust.sem, plain.sem, 1e-12);
    EXPECT_DOUBLE_EQ(robust.mean, fisher.mean);
  }
  const double ratio_expo =
      exponential_mle_robust(expo, none).sem / exponential_mle(expo, none).sem;
  const double ratio_peaked =
      exponential_mle_robust(peaked, none).sem / exponential_mle(peaked, none).sem;
  const double ratio_broad =
      exponential_mle_robust(broad, none).sem / exponential_mle(broad, none).sem;
  EXPECT_NEAR(ratio_expo, 1.0, 0.06);
  EXPECT_NEAR(ratio_peaked, 0.5, 0.04);  // CV of a sum of 4 exponentials
  EXPECT_GT(ratio_broad, 1.6);           // mixture: mean 0.95, E[g^2] = 5.45, CV = 2.13/0.95 = 2.2
}

// Exponential samples of mean 1 censored at 2 (13.5% censored): the censored MLE recovers the
// mean; the naive mean of min(g, 2) is biased to E[min(g, 2)] = 1 - e^-2 = 0.865.
TEST(EnsembleStats, CensoredMleRecoversMeanNaiveIsBiasedLow) {
  ResampleRng rng(7);
  const int draws = 400, n = 200;
  double sum_mle = 0, sum2_mle = 0, sum_naive = 0;
  int within = 0;
  for (int d = 0; d < draws; ++d) {
    std::vector<double> g(n);
    std::vector<bool> c(n);
    for (int i = 0; i < n; ++i) {
      const double x = rng.exponential(1.0);
      c[i] = x >= 2.0;
      g[i] = std::min(x, 2.0);
    }
    const MeanSem m = exponential_mle(g, c);
    sum_mle += m.mean;
    sum2_mle += m.mean * m.mean;
    sum_naive += mean_sem(g).mean;
    within += std::abs(m.mean - 1.0) < 3.0 * m.sem ? 1 : 0;
  }
  const double avg = sum_mle / draws;
  const double se_avg = std::sqrt((sum2_mle / draws - avg * avg) / draws);
  EXPECT_NEAR(avg, 1.0, 3.0 * se_avg);
  EXPECT_GE(within, static_cast<int>(0.98 * draws));
  const double naive = sum_naive / draws;
  EXPECT_NEAR(naive, 1.0 - std::exp(-2.0), 0.01);
  EXPECT_LT(naive, 0.9);
}

TEST(ExponentialGof, AcceptsExponentialRejectsUniform) {
  ResampleRng rng(11);
  std::vector<double> e(300), u(300);
  for (auto& x : e) x = rng.exponential(2.0);
  for (auto& x : u) x = 0.5 + rng.uniform();
  const std::vector<bool> none(300, false);
  const GofResult ge = exponential_gof(e, none, 200, 1);
  const GofResult gu = exponential_gof(u, none, 200, 1);
  EXPECT_GT(ge.p_value, 0.01);
  EXPECT_LT(ge.statistic, 0.1);
  EXPECT_LT(gu.p_value, 0.01);
  EXPECT_GT(gu.statistic, 0.2);
  // Reproducible from the seed.
  EXPECT_EQ(exponential_gof(e, none, 200, 1).p_value, ge.p_value);
}

}  // namespace
}  // namespace ys::analysis
