// The cost model (campaign/cost_model.hpp) recovers known power laws from samples, rescales
// censored trials to the campaign's gamma_max, interpolates in Sigma, uses the measured mean
// steps where a point has enough trials, and `campaign estimate`
// prints a prediction that follows it.
#include <gtest/gtest.h>

#include <cmath>

#include "campaign_test_util.hpp"
#include "yieldscale/campaign/cost_model.hpp"

namespace ys::campaign {
namespace {

Params params(int L, double sigma) {
  Params p;
  p.dim = 2;
  p.L = L;
  p.sigma = sigma;
  return p;
}

// Samples with prep steps 1000 L^2, shear steps b(Sigma) L^3, 3e-8 s per particle-step.
std::vector<CostSample> samples(double gamma_max, bool censored) {
  std::vector<CostSample> out;
  for (int L : {6, 8, 12})
    for (double sigma : {0.1, 0.2}) {
      CostSample s;
      s.dim = 2;
      s.L = L;
      s.sigma = sigma;
      s.gamma_max = gamma_max;
      s.censored = censored;
      s.gamma = censored ? gamma_max : 0.1;
      s.particles = params(L, sigma).n_particles();
      s.prep_steps = 1000L * L * L;
      s.shear_steps = static_cast<long>((sigma < 0.15 ? 50.0 : 200.0) * L * L * L);
      s.cpu_s = 3e-8 * static_cast<double>(s.particles * (s.prep_steps + s.shear_steps));
      out.push_back(s);
    }
  return out;
}

TEST(CostModel, RecoversPowerLawsAndTheRate) {
  const CostModel m(samples(10.0, false), 10.0);
  EXPECT_EQ(m.samples(params(10, 0.1)), 6);
  const Params p = params(20, 0.1);
  const double n = static_cast<double>(p.n_particles());
  EXPECT_NEAR(m.prep_seconds(p), 3e-8 * n * 1000.0 * 400.0, 1e-9 * m.prep_seconds(p));
  EXPECT_NEAR(m.shear_seconds(p), 3e-8 * n * 50.0 * 8000.0, 1e-9 * m.shear_seconds(p));
  // Halfway in Sigma: the mean of the two laws.
  const Params q = params(20, 0.15);
  EXPECT_NEAR(m.shear_seconds(q), 3e-8 * n * 125.0 * 8000.0, 1e-9 * m.shear_seconds(q));
  // Outside the stored Sigma range: the nearest law.
  EXPECT_NEAR(m.shear_seconds(params(20, 0.3)), 3e-8 * n * 200.0 * 8000.0, 1e-6);
}

TEST(CostModel, CensoredTrialsScaleWithTheCap) {
  const CostModel at5(samples(5.0, true), 5.0), at10(samples(5.0, true), 10.0);
  const Params p = params(12, 0.2);
  EXPECT_NEAR(at10.shear_seconds(p), 2.0 * at5.shear_seconds(p), 1e-9 * at5.shear_seconds(p));
  EXPECT_NEAR(at10.prep_seconds(p), at5.prep_seconds(p), 1e-12);
  // MS trials beyond a smaller cap would have stopped at it: gamma 0.1, cap 0.05 -> half.
  const CostModel cut(samples(10.0, false), 0.05), full(samples(10.0, false), 10.0);
  EXPECT_NEAR(cut.shear_seconds(p), 0.5 * full.shear_seconds(p), 1e-9 * full.shear_seconds(p));
}

// The riverbed (N = 5L) and simple shear (N = L^2) are separate models: a riverbed store's trials
// calibrate the riverbed only, and each keeps its own built-in constants until it has samples.
TEST(CostModel, RiverbedAndShearAreSeparateModels) {
  std::vector<CostSample> rb;
  for (int L : {20, 40, 80}) {
    CostSample s;
    s.geometry = "riverbed";
    s.L = L;
    s.sigma = 0.35;
    s.gamma = 5.0;
    s.gamma_max = 100.0;
    s.particles = 5L * L + L;  // grains and the wall's disks
    s.prep_steps = 200000;     // L^0
    s.shear_steps = 1000L * L;
    s.cpu_s = 5e-8 * static_cast<double>(s.particles * (s.prep_steps + s.shear_steps));
    rb.push_back(s);
  }
  const CostModel m(rb, 100.0), builtin;
  Params river = params(160, 0.35);
  river.geometry = "riverbed";
  const double n = static_cast<double>(river.n_particles());
  EXPECT_NEAR(m.prep_seconds(river), 5e-8 * n * 2e5, 1e-9 * m.prep_seconds(river));
  EXPECT_NEAR(m.shear_seconds(river), 5e-8 * n * 1000.0 * 160, 1e-9 * m.shear_seconds(river));
  EXPECT_EQ(m.samples(river), 3);
  EXPECT_NE(m.describe(river).find("2D riverbed"), std::string::npos) << m.describe(river);
  // Simple shear keeps the built-in model.
  const Params shear = params(20, 0.1);
  EXPECT_EQ(m.samples(shear), 0);
  EXPECT_EQ(m.trial_seconds(shear), builtin.trial_seconds(shear));
  EXPECT_EQ(builtin.samples(river), 0);
}

// The strain to MS does not depend on the step (docs/validation.md), so the steps go as 1/dt:
// trials stored at dt_frac 0.05 predict half the time at 0.1, and samples run at 0.1 count
// twice their steps for a campaign at 0.05.
TEST(CostModel, StepsScaleInverselyWithTheTimeStep) {
  const std::vector<CostSample> at005 = samples(10.0, false);
  const CostModel same(at005, 10.0, 0.05), coarse(at005, 10.0, 0.1);
  for (int L : {8, 20}) {
    const Params p = params(L, 0.15);
    EXPECT_NEAR(coarse.trial_seconds(p), 0.5 * same.trial_seconds(p), 1e-9 * same.trial_seconds(p));
  }
  std::vector<CostSample> at01 = at005;
  for (auto& c : at01) {
    c.dt_frac = 0.1;
    c.prep_steps /= 2;
    c.shear_steps /= 2;
    c.cpu_s /= 2.0;  // the same rate per step
  }
  const CostModel back(at01, 10.0, 0.05);
  const Params p = params(12, 0.2);
  EXPECT_NEAR(back.shear_seconds(p), same.shear_seconds(p), 1e-6 * same.shear_seconds(p));
  EXPECT_NEAR(back.prep_seconds(p), same.prep_seconds(p), 1e-6 * same.prep_seconds(p));
}

// Where a (Sigma, L) point has kMinMeasured or more stored trials, their mean steps are the
// prediction there (above Sigma_c the largest size grows faster than the power law fitted over
// all sizes); with fewer, and at sizes not run, the law.
TEST(CostModel, MeasuredPointsOverrideThePowerLaw) {
  auto make = [](int n_at_8) {
    std::vector<CostSample> out;
    for (int L : {4, 6, 8})
      for (int i = 0; i < (L == 8 ? n_at_8 : 6); ++i) {
        CostSample s;
        s.dim = 2;
        s.L = L;
        s.sigma = 0.2;
        s.gamma = 0.5;
        s.particles = params(L, 0.2).n_particles();
        s.prep_steps = 1000L * L * L;
        // 100 L^3 at L = 4, 6; twice that at L = 8 (the upper branch taking off).
        s.shear_steps = (L == 8 ? 200L : 100L) * L * L * L;
        s.cpu_s = 3e-8 * static_cast<double>(s.particles * (s.prep_steps + s.shear_steps));
        out.push_back(s);
      }
    return out;
  };
  const Params p8 = params(8, 0.2), p12 = params(12, 0.2);
  const double c = 3e-8 * static_cast<double>(p8.n_particles());
  const CostModel m(make(kMinMeasured), 10.0);
  EXPECT_NEAR(m.shear_seconds(p8), c * 200.0 * 512.0, 1e-9 * m.shear_seconds(p8));
  EXPECT_NEAR(m.prep_seconds(p8), c * 1000.0 * 64.0, 1e-9 * m.prep_seconds(p8));
  EXPECT_NE(m.describe(p8).find("measured mean steps"), std::string::npos) << m.describe(p8);
  // Fewer trials at L = 8: the law fitted over L = 4, 6, 8 (its L = 8 value below the
  // measured mean, above the L = 4-6 law's 100 L^3).
  const CostModel few(make(kMinMeasured - 1), 10.0);
  EXPECT_LT(few.shear_seconds(p8), 0.9 * c * 200.0 * 512.0);
  EXPECT_GT(few.shear_seconds(p8), 1.1 * c * 100.0 * 512.0);
  // A size not run: the law (fitted to the per-size means, so the same in both models), above
  // the L = 8 mean.
  EXPECT_GT(m.shear_seconds(p12), m.shear_seconds(p8));
  EXPECT_DOUBLE_EQ(m.shear_seconds(p12), few.shear_seconds(p12));
}

TEST(CostModel, BuiltInWithoutSamplesAndEstimateCommand) {
  const CostModel m;
  EXPECT_EQ(m.samples(params(10, 0.1)), 0);
  EXPECT_GT(m.trial_seconds(params(20, 0.1)), m.trial_seconds(params(10, 0.1)) * 10.0);
  const test::TempDir dir;
  test::write_file(dir / "c.toml", test::campaign_toml("[3, 4]", "[0.1, 0.3]", 2));
  const auto r = test::yieldscale({"campaign", "estimate", dir / "c.toml", "--jobs", "2"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("8 of 8 trials to run"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("(built-in)"), std::string::npos) << r.out;
  // After running, nothing is left, and the model is fitted to the stored trials.
  ASSERT_EQ(test::yieldscale({"campaign", "run", dir / "c.toml"}).exit_code, 0);
  const auto after = test::yieldscale({"campaign", "estimate", dir / "c.toml"});
  EXPECT_NE(after.out.find("0 of 8 trials to run"), std::string::npos) << after.out;
  EXPECT_NE(after.out.find("fitted to 8 stored trials"), std::string::npos) << after.out;
  // A dump of the same store passed with --from adds no trials: each is counted once.
  ASSERT_EQ(
      test::yieldscale({"campaign", "dump", dir / "c.db", "-o", dir / "c.jsonl.gz"}).exit_code, 0);
  const auto twice =
      test::yieldscale({"campaign", "estimate", dir / "c.toml", "--from", dir / "c.jsonl.gz"});
  EXPECT_NE(twice.out.find("fitted to 8 stored trials"), std::string::npos) << twice.out;
  const auto bad =
      test::yieldscale({"campaign", "estimate", dir / "c.toml", "--from", dir / "c.toml"});
  EXPECT_EQ(bad.exit_code, 2) << bad.out;
}

}  // namespace
}  // namespace ys::campaign
