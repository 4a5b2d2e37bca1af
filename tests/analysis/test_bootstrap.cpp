#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <set>

#include "yieldscale/analysis/procedure/bootstrap.hpp"

namespace ys::analysis {
namespace {

PointTrials point(int L, double sigma, std::vector<int> ids, double offset) {
  PointTrials p{L, sigma, {}, {}, {}, {}};
  for (int id : ids) {
    p.gammas.push_back(offset + id);
    p.censored.push_back(id % 7 == 0);
    p.trial_ids.push_back(id);
  }
  return p;
}

std::vector<int> range(int lo, int hi) {
  std::vector<int> v(static_cast<std::size_t>(hi - lo));
  std::iota(v.begin(), v.end(), lo);
  return v;
}

std::vector<int> sorted(std::vector<int> v) {
  std::sort(v.begin(), v.end());
  return v;
}

// One draw of trial indices per size, shared by every Sigma of that size; each entry keeps its
// own trial's gamma and censoring; a point lacking a trial skips its draws; another size draws
// on its own; a point without trial ids is resampled alone, keeping its size.
TEST(Bootstrap, ResamplePairedSharesTheDrawWithinASize) {
  std::vector<int> gap = range(0, 10);
  const std::vector<int> rest = range(20, 50);
  gap.insert(gap.end(), rest.begin(), rest.end());
  std::vector<PointTrials> pts = {point(8, 0.10, range(0, 50), 0.0),
                                  point(8, 0.12, range(0, 50), 1000.0), point(8, 0.14, gap, 2000.0),
                                  point(12, 0.10, range(0, 50), 0.0)};
  PointTrials unpaired = point(12, 0.12, range(0, 30), 3000.0);
  unpaired.trial_ids.clear();
  pts.push_back(unpaired);
  ResampleRng rng(7);
  std::vector<PointTrials> out;
  resample_paired(pts, rng, out);
  ASSERT_EQ(out.size(), pts.size());
  for (std::size_t k = 0; k + 1 < pts.size(); ++k) {
    EXPECT_EQ(out[k].L, pts[k].L);
    EXPECT_EQ(out[k].sigma, pts[k].sigma);
    ASSERT_EQ(out[k].trial_ids.size(), out[k].gammas.size());
    for (std::size_t i = 0; i < out[k].gammas.size(); ++i) {
      const int id = out[k].trial_ids[i];
      EXPECT_EQ(out[k].gammas[i], pts[k].gammas[0] + id) << k;  // offset + id
      EXPECT_EQ(out[k].censored[i], id % 7 == 0);
    }
  }
  EXPECT_EQ(out[0].gammas.size(), 50u);
  EXPECT_EQ(out[0].trial_ids, out[1].trial_ids);  // the same draw, in the same order
  std::vector<int> expect_gap;
  for (int id : out[0].trial_ids)
    if (id < 10 || id >= 20) expect_gap.push_back(id);
  EXPECT_EQ(out[2].trial_ids, expect_gap);
  EXPECT_NE(sorted(out[3].trial_ids), sorted(out[0].trial_ids));  // L = 12 draws on its own
  EXPECT_EQ(out[4].gammas.size(), 30u);
  EXPECT_TRUE(out[4].trial_ids.empty());
  const auto drawn = sorted(out[0].trial_ids);
  EXPECT_LT(std::set<int>(drawn.begin(), drawn.end()).size(), 50u);  // with replacement
}

// Two points sheared from the same packings whose gammas are proportional trial by trial: the
// paired resample keeps the ratio of their means exactly, which independent resampling of each
// point would scatter (the spread the fit's correlated errors need).
TEST(Bootstrap, ResamplePairedKeepsTheCorrelation) {
  PointTrials a = point(10, 0.10, range(0, 40), 1.0);
  PointTrials b = a;
  b.sigma = 0.11;
  for (double& g : b.gammas) g *= 1.5;
  ResampleRng rng(3);
  std::vector<PointTrials> out;
  for (int rep = 0; rep < 50; ++rep) {
    resample_paired({a, b}, rng, out);
    const double ma = std::accumulate(out[0].gammas.begin(), out[0].gammas.end(), 0.0);
    const double mb = std::accumulate(out[1].gammas.begin(), out[1].gammas.end(), 0.0);
    EXPECT_NEAR(mb, 1.5 * ma, 1e-9 * mb);
  }
}

}  // namespace
// The analysis's stream seeds are core's splitmix64 (one seed mixer), the same numbers the
// analysis drew before (every committed bootstrap depends on them): the old formula's values.
TEST(DeriveSeed, IsCoreSplitmixWithTheOldValues) {
  EXPECT_EQ(derive_seed(20240601ULL, 0), 0x068765767c3cf2f8ULL);
  EXPECT_EQ(derive_seed(20240601ULL, 7), 0x4a0f3eb4e87b92d7ULL);
  EXPECT_EQ(derive_seed(1ULL, 123456789ULL), 0x9cbd107fc7dd20b0ULL);
  EXPECT_EQ(derive_seed(9223372036854775813ULL, 3), 0x39d296e2ad6189c5ULL);
}

}  // namespace ys::analysis
