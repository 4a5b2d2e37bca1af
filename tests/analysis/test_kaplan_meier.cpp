#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "yieldscale/analysis/stats/kaplan_meier.hpp"

namespace ys::analysis {
namespace {

// Hand-computed: values 1, 2+, 3, 3, 4+, 5 (+ = censored).
// t=1: 6 at risk, 1 event -> S = 5/6; t=3: 4 at risk, 2 events -> S = 5/12; t=5: S = 0.
TEST(KaplanMeier, HandComputedExample) {
  const KaplanMeier km = kaplan_meier({3, 1, 5, 2, 4, 3}, {false, false, false, true, true, false});
  ASSERT_EQ(km.t.size(), 4u);
  EXPECT_DOUBLE_EQ(km.t[0], 0.0);
  EXPECT_DOUBLE_EQ(km.t[1], 1.0);
  EXPECT_DOUBLE_EQ(km.t[2], 3.0);
  EXPECT_DOUBLE_EQ(km.t[3], 5.0);
  EXPECT_DOUBLE_EQ(km.S[0], 1.0);
  EXPECT_NEAR(km.S[1], 5.0 / 6.0, 1e-15);
  EXPECT_NEAR(km.S[2], 5.0 / 12.0, 1e-15);
  EXPECT_NEAR(km.S[3], 0.0, 1e-15);
  EXPECT_DOUBLE_EQ(km.median, 3.0);
  // Area: 1*1 + (5/6)*2 + (5/12)*2 = 3.5.
  EXPECT_NEAR(km.rmean, 3.5, 1e-12);
  // Var = 2.5^2 * 1/(6*5) + (5/6)^2 * 2/(4*2) = 0.2083333 + 0.1736111.
  EXPECT_NEAR(km.rmean_sem, std::sqrt(6.25 / 30.0 + 25.0 / 36.0 / 4.0), 1e-12);
}

TEST(KaplanMeier, CensoredTailAndMissingMedian) {
  // 2, 4+: S drops to 1/2 at t=2 and stays there up to the censored 4.
  const KaplanMeier km = kaplan_meier({2, 4}, {false, true});
  ASSERT_EQ(km.t.size(), 3u);
  EXPECT_DOUBLE_EQ(km.t[2], 4.0);
  EXPECT_DOUBLE_EQ(km.S[2], 0.5);
  EXPECT_DOUBLE_EQ(km.median, 2.0);
  EXPECT_DOUBLE_EQ(km.rmean, 3.0);
  // 1, 5+, 6+: S = 2/3 never reaches 1/2.
  const KaplanMeier km2 = kaplan_meier({1, 5, 6}, {false, true, true});
  EXPECT_TRUE(std::isnan(km2.median));
  EXPECT_NEAR(km2.rmean, 1.0 + 5.0 * 2.0 / 3.0, 1e-12);
}

TEST(KaplanMeier, NoCensoringIsEmpiricalCdf) {
  const KaplanMeier km = kaplan_meier({4, 1, 2, 3}, {false, false, false, false});
  EXPECT_NEAR(km.S[2], 0.5, 1e-15);
  EXPECT_DOUBLE_EQ(km.median, 2.0);
  EXPECT_NEAR(km.rmean, 2.5, 1e-12);  // the plain mean
}

// Issue 35: a NaN strain (a NULL gamma_ms of an "ms" row) hung the grouping loop forever and
// sorted with undefined behaviour. Now refused, whatever its position or censoring.
TEST(KaplanMeier, NonFiniteValuesAreRefusedNotLoopedOn) {
  const double nan = std::nan("");
  EXPECT_THROW(kaplan_meier({1.0, nan, 2.0}, {false, false, false}), std::invalid_argument);
  EXPECT_THROW(kaplan_meier({nan}, {true}), std::invalid_argument);
  EXPECT_THROW(kaplan_meier({1.0, INFINITY}, {false, true}), std::invalid_argument);
  try {
    kaplan_meier({1.0, nan}, {false, false});
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("value 1 is NaN"), std::string::npos) << e.what();
  }
}

// Beyond 2000 events the variance's areas come from a running sum (O(E), was O(E^2)): the same
// standard error to rounding as the direct Klein & Moeschberger sum over the same curve.
TEST(KaplanMeier, LargeEnsemblesUseTheRunningSum) {
  std::vector<double> v;
  std::vector<bool> c;
  std::uint64_t x = 12345;
  for (int i = 0; i < 5000; ++i) {
    x = x * 6364136223846793005ULL + 1442695040888963407ULL;
    const double u = static_cast<double>(x >> 11) / 9007199254740992.0;
    const double g = -std::log1p(-u) * 0.3;
    v.push_back(std::min(g, 1.0));
    c.push_back(g >= 1.0);
  }
  const KaplanMeier km = kaplan_meier(v, c);
  // n_k (values >= t) and d_k (uncensored values == t) at each event time, by counting.
  std::map<double, std::pair<int, int>> at;  // t -> (n, d)
  std::vector<double> sorted = v;
  std::sort(sorted.begin(), sorted.end());
  for (std::size_t i = 0; i < v.size(); ++i)
    if (!c[i]) ++at[v[i]].second;
  for (auto& [t, nd] : at)
    nd.first = static_cast<int>(sorted.end() - std::lower_bound(sorted.begin(), sorted.end(), t));
  ASSERT_GT(at.size(), 2000u) << "the test must take the running-sum path";
  double var = 0.0;
  for (std::size_t k = 1; k < km.t.size(); ++k) {
    const auto it = at.find(km.t[k]);
    if (it == at.end()) continue;  // the closing censored point
    const auto [n, d] = it->second;
    if (n == d) continue;
    double area = 0.0;
    for (std::size_t m = k; m + 1 < km.t.size(); ++m) area += km.S[m] * (km.t[m + 1] - km.t[m]);
    var += area * area * d / (static_cast<double>(n) * (n - d));
  }
  EXPECT_NEAR(km.rmean_sem, std::sqrt(var), 1e-12 * std::sqrt(var));
  // 10^5 distinct values: well under a second (the O(E^2) sum took about 10 s).
  std::vector<double> big(100000);
  for (std::size_t i = 0; i < big.size(); ++i) big[i] = 1e-5 * static_cast<double>(i + 1);
  const auto t0 = std::chrono::steady_clock::now();
  const KaplanMeier kb = kaplan_meier(big, std::vector<bool>(big.size(), false));
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 0.5);
  EXPECT_GT(kb.rmean_sem, 0.0);
}

}  // namespace
}  // namespace ys::analysis
