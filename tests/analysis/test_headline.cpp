#include <gtest/gtest.h>

#include "synthetic.hpp"
#include "yieldscale/analysis/analyze.hpp"
#include "yieldscale/analysis/procedure/headline.hpp"

namespace ys::analysis {
namespace {

bool has_code(const nlohmann::json& fss, const std::string& code) {
  for (const auto& w : fss.at("warnings"))
    if (w.at("code") == code) return true;
  return false;
}

AnalysisOptions fast() {
  AnalysisOptions opt;
  opt.bootstrap_resamples = 60;
  opt.gof_resamples = 20;
  return opt;
}

TEST(Headline, CombineUncertainty) {
  std::vector<double> boot;
  for (int i = 0; i <= 100; ++i) boot.push_back(1.0 + 0.01 * (i - 50));  // uniform 0.5 .. 1.5
  const Uncertainty u = combine_uncertainty(1.0, boot, 0.3);
  EXPECT_NEAR(u.stat, 0.34, 1e-12);  // half of the central 68 %
  EXPECT_NEAR(u.stat95, 0.475, 1e-12);
  EXPECT_NEAR(u.err, std::hypot(0.34, 0.3), 1e-12);
  EXPECT_NEAR(u.i68[1] - u.i68[0], 2 * u.err, 1e-12);
  EXPECT_NEAR(u.i95[1], 1.0 + std::hypot(0.475, 1.96 * 0.3), 1e-12);
  EXPECT_TRUE(std::isnan(combine_uncertainty(1.0, {}, 0.3).err));  // no bootstrap, no interval
}

// The exact cubic-log model, three seeds: a headline from a window of >= 3 sizes and dof >= 7
// whose 95 % intervals hold the truth (at most one of the nine may miss, and by little: a correct
// procedure misses more than one in 7 % of seed triples; the coverage itself is measured over
// 40 seeds in docs/validation.md), nothing in the summary ran away, HH inside the data.
TEST(Headline, ExactModelCoveredOnThreeSeeds) {
  const testing::Truth t{0.11, 1.8, 0.57};
  int misses = 0, undetermined95 = 0;
  for (std::uint64_t seed : {11u, 12u, 13u}) {
    const nlohmann::json a = analyze(testing::synth_records(t, seed), fast());
    const auto& f = a.at("fss")[0];
    const auto& h = f.at("headline");
    ASSERT_TRUE(h.at("sigma_c").is_object()) << "seed " << seed << ": " << h.dump();
    EXPECT_GE(h.at("window").at("dof").get<int>(), kScalingParams);
    EXPECT_LE(h.at("window").at("L_min").get<int>(), 16);  // >= 3 of the sizes 8 .. 32
    const double truth[3] = {t.sigma_c, t.nu, t.b};
    const char* keys[3] = {"sigma_c", "nu", "beta_over_nu"};
    for (int k = 0; k < 3; ++k) {
      const auto& u = h.at(keys[k]);
      // No selection in the bootstrap (issue #32): a 95 % interval needs 95 % of all resamples
      // to give a headline; with fewer there is none, and the 68 % one must still be there.
      ASSERT_TRUE(u.at("interval_68").is_array()) << keys[k] << ": " << h.at("bootstrap").dump();
      const auto iv = u.at("interval_95");
      if (!iv.is_array()) {
        EXPECT_LT(h.at("bootstrap").at("n_ok").get<int>(), 57) << keys[k];  // ceil(0.95 * 60)
        ++undetermined95;
        continue;
      }
      const double lo = iv[0].get<double>(), hi = iv[1].get<double>();
      if (truth[k] < lo || truth[k] > hi) {
        ++misses;
        // A miss by little: within a quarter of the interval's width of its edge.
        EXPECT_LT(std::max(lo - truth[k], truth[k] - hi), 0.25 * (hi - lo))
            << "seed " << seed << " " << keys[k] << " [" << lo << ", " << hi << "]";
      }
      EXPECT_NEAR(u.at("err").get<double>(),
                  std::hypot(u.at("stat").get<double>(), u.at("sys").get<double>()), 1e-12);
    }
    EXPECT_EQ(f.at("bootstrap").at("n_ok"), h.at("bootstrap").at("n_ok"));
    const auto& hh = f.at("hh_quality");
    ASSERT_TRUE(hh.at("sigma_c").is_number());
    EXPECT_GE(hh.at("sigma_c").get<double>(), hh.at("bounds").at("sigma_c")[0].get<double>());
    EXPECT_LE(hh.at("sigma_c").get<double>(), hh.at("bounds").at("sigma_c")[1].get<double>());
    EXPECT_TRUE(hh.at("sigma_c_err").is_number());  // from the bootstrap
    // "best" is the headline window, for the figures.
    EXPECT_EQ(f.at("best").at("x_max"), h.at("window").at("x_max"));
    EXPECT_EQ(f.at("best").at("L_min"), h.at("window").at("L_min"));
    int n_headline = 0;
    for (const auto& e : f.at("scan")) n_headline += e.at("headline").get<bool>() ? 1 : 0;
    EXPECT_EQ(n_headline, 1);
    EXPECT_FALSE(has_code(f, "sigma_c_at_edge"));
    // The correction-to-scaling check on the exact model: c consistent with 0, no warning.
    const auto& cs = h.at("correction_to_scaling");
    ASSERT_TRUE(cs.at("converged").get<bool>()) << cs.dump();
    EXPECT_EQ(cs.at("omega").get<double>(), 1.0);
    EXPECT_EQ(cs.at("dof").get<int>(), h.at("window").at("dof").get<int>() - 1);
    EXPECT_LT(std::abs(cs.at("c").get<double>()), 2.0 * cs.at("c_err").get<double>()) << cs.dump();
    EXPECT_LT(cs.at("delta_chi2").get<double>(), 3.84);
    EXPECT_FALSE(cs.at("significant").get<bool>());
    EXPECT_FALSE(has_code(f, "correction_to_scaling")) << f.at("warnings").dump();
    EXPECT_FALSE(has_code(f, "nu_below_bound")) << f.at("warnings").dump();  // 1.8 > 2/d = 1
  }
  EXPECT_LE(misses, 1);
  // The exact model at these sizes gives a headline in nearly every resample: a 95 % interval
  // for at least two of the three seeds.
  EXPECT_LE(undetermined95, 3);
}

// The exact model with nu = 0.45 in 3D: the headline finds it (the fit has no bound built in),
// and the check nu >= 2/d = 0.667 flags it as a model warning. The same data as the riverbed's
// (whose L is a bed length, not a d-dimensional size) are not checked.
TEST(Headline, NuBelowTheDisorderBoundIsFlagged) {
  const testing::Truth t{0.14, 0.45, 2.5};
  const nlohmann::json a = analyze(testing::synth_records(t, 21, "shear", 3), fast());
  const auto& f = a.at("fss")[0];
  const auto& h = f.at("headline");
  ASSERT_TRUE(h.at("nu").is_object()) << h.dump();
  const double nu = h.at("nu").at("value").get<double>();
  const double err = h.at("nu").at("err").get<double>();
  EXPECT_NEAR(nu, t.nu, 3.0 * err);
  ASSERT_LT(nu + 2.0 * err, 2.0 / 3.0);
  bool found = false;
  for (const auto& w : f.at("warnings")) {
    if (w.at("code") != "nu_below_bound") continue;
    found = true;
    EXPECT_TRUE(w.at("model").get<bool>());
    EXPECT_NE(w.at("message").get<std::string>().find("2/d = 0.667"), std::string::npos)
        << w.dump();
  }
  EXPECT_TRUE(found) << f.at("warnings").dump();
  const nlohmann::json r = analyze(testing::synth_records(t, 21, "riverbed", 2), fast());
  EXPECT_FALSE(has_code(r.at("fss")[0], "nu_below_bound")) << r.at("fss")[0].at("warnings").dump();
}

// Which corrected fits are used: converged, inside the rule's ranges, and a correction no larger
// than the leading term at the smallest size (|c| L_min^-omega <= 1).
TEST(Headline, CorrectionRejection) {
  std::vector<ScalingPoint> sel;
  for (int L : {8, 12, 16})
    for (double s : {0.1, 0.12}) sel.push_back({L, s, 0.0, 0.1});
  const SigmaRange range{0.1, 0.12};
  const WindowRule rule;
  CorrectionFit cf;
  cf.omega = 1.0;
  cf.c = 2.0;
  cf.c_err = 3.0;
  cf.fit.p = {0.11, 1.6, 0.5, {0.3, -1.0, 0.1, 0.0}};
  cf.fit.converged = true;
  EXPECT_EQ(correction_rejection(cf, sel, range, rule), "");
  cf.c = 7.9;  // 7.9 / 8 < 1
  EXPECT_EQ(correction_rejection(cf, sel, range, rule), "");
  cf.c = -8.5;  // |c| / 8 > 1
  EXPECT_NE(correction_rejection(cf, sel, range, rule).find("L_min = 8"), std::string::npos);
  cf.c = 20.0;
  EXPECT_EQ(correction_rejection(cf, sel, range, rule).rfind("runaway", 0), 0u);
  cf.omega = 0.5;  // 20 / sqrt(8) = 7.1 > 1; 2.5 / sqrt(8) = 0.88 <= 1
  EXPECT_NE(correction_rejection(cf, sel, range, rule), "");
  cf.c = 2.5;
  EXPECT_EQ(correction_rejection(cf, sel, range, rule), "");
  cf.fit.p.nu = 12.0;  // outside the rule's nu range
  EXPECT_EQ(correction_rejection(cf, sel, range, rule).rfind("runaway", 0), 0u);
  cf.fit.p.nu = 1.6;
  cf.c_err = kNaN;
  EXPECT_EQ(correction_rejection(cf, sel, range, rule), "the corrected fit did not converge");
  cf.c_err = 3.0;
  cf.fit.converged = false;
  EXPECT_EQ(correction_rejection(cf, sel, range, rule), "the corrected fit did not converge");
}

// A large correction to scaling, (1 + 2/L), with small errors (2000 trials a point) and sizes
// down to L = 4: the check fires a model warning whose corrected beta/nu is near the truth while
// the headline's is not. (With L = 8 .. 32 alone c = 2 is not resolved even at 2000 trials:
// c_err ~ 2.4 on the headline window.)
TEST(Headline, CorrectionToScalingFlagged) {
  testing::Truth t{0.11, 1.8, 0.57};
  t.sizes = {4, 6, 8, 12, 16, 24, 32};
  t.trials = 2000;
  t.corr_c = 2.0;
  t.corr_omega = 1.0;
  const nlohmann::json a = analyze(testing::synth_records(t, 5), fast());
  const auto& f = a.at("fss")[0];
  const auto& h = f.at("headline");
  ASSERT_TRUE(h.at("beta_over_nu").is_object()) << h.dump();
  const auto& cs = h.at("correction_to_scaling");
  ASSERT_TRUE(cs.at("converged").get<bool>()) << cs.dump();
  EXPECT_TRUE(cs.at("significant").get<bool>()) << cs.dump();
  EXPECT_GT(cs.at("delta_chi2").get<double>(), 3.84);
  EXPECT_NEAR(cs.at("c").get<double>(), 2.0, 3.0 * cs.at("c_err").get<double>());
  const double bn = cs.at("beta_over_nu").at("value").get<double>();
  const double bn_err = cs.at("beta_over_nu").at("err").get<double>();
  EXPECT_NEAR(bn, t.b, 2.5 * bn_err) << cs.dump();
  EXPECT_NEAR(bn, t.b, 0.15);
  EXPECT_LT(bn_err, 0.25);
  const double head = h.at("beta_over_nu").at("value").get<double>();
  EXPECT_GT(std::abs(head - t.b), 0.2);                 // the headline is biased (0.94 on seed 5)
  EXPECT_LT(std::abs(bn - t.b), std::abs(head - t.b));  // the correction removes most of it
  EXPECT_TRUE(cs.at("moves").get<bool>());              // and says so: beta/nu moves > err
  EXPECT_NEAR(cs.at("beta_over_nu").at("shift").get<double>(), bn - head, 1e-12);
  bool found = false;
  for (const auto& w : f.at("warnings")) {
    if (w.at("code") != "correction_to_scaling") continue;
    found = true;
    EXPECT_TRUE(w.at("model").get<bool>());
    const std::string msg = w.at("message");
    EXPECT_NE(msg.find("beta/nu = "), std::string::npos) << msg;
  }
  EXPECT_TRUE(found) << f.at("warnings").dump();
}

// Sampled only above Sigma_c: the fit cannot place Sigma_c inside the data; a warning or no
// headline, never a silent number.
TEST(Headline, SigmaCOutsideTheSampledRangeIsFlagged) {
  testing::Truth t{0.11, 1.8, 0.57};
  t.X = {0.06, 0.1, 0.14, 0.18, 0.22, 0.26, 0.3, 0.34};
  const nlohmann::json a = analyze(testing::synth_records(t, 4), fast());
  const auto& f = a.at("fss")[0];
  const auto& h = f.at("headline");
  const bool none = !h.at("sigma_c").is_object();
  EXPECT_TRUE(none || has_code(f, "sigma_c_at_edge")) << f.at("warnings").dump();
  if (none) {
    EXPECT_TRUE(h.at("reason").is_string());
  }
  // The paper's rule counts no runaway either.
  if (f.at("summary").at("sigma_c").is_number()) {
    EXPECT_GE(f.at("summary").at("sigma_c").get<double>(), 0.11 * 1.06 - 1e-9);
  }
}

TEST(Headline, TwoSizesGiveNoHeadlineAndSayWhy) {
  testing::Truth t{0.11, 1.8, 0.57};
  t.sizes = {16, 32};
  const nlohmann::json a = analyze(testing::synth_records(t, 5), fast());
  const auto& f = a.at("fss")[0];
  EXPECT_TRUE(has_code(f, "too_few_sizes"));
  EXPECT_TRUE(f.at("headline").at("sigma_c").is_null());
  // Why, by code (the counts never run on message text), and in words.
  EXPECT_GE(f.at("headline").at("rejections").value("too_few_sizes", 0), 1);
  EXPECT_NE(f.at("headline").at("reason").get<std::string>().find("too few sizes"),
            std::string::npos);
  EXPECT_TRUE(f.at("headline").at("hint").is_string());
  EXPECT_TRUE(f.at("best").is_null());
  // Every fss warning is also a top-level warning.
  for (const auto& w : f.at("warnings")) {
    bool found = false;
    for (const auto& s : a.at("warnings")) found = found || s == w.at("message");
    EXPECT_TRUE(found) << w.dump();
  }
}

TEST(Headline, PaperValuesComparedOnTheSameWindow) {
  // Truth = the paper's 2D values: the data cannot tell them apart from the fit.
  const testing::Truth t{0.11, 1.84, 0.57};
  const nlohmann::json a = analyze(testing::synth_records(t, 6), fast());
  const auto& f = a.at("fss")[0];
  const auto& rc = f.at("headline").at("reference_comparison");
  ASSERT_TRUE(rc.is_object());
  EXPECT_EQ(rc.at("dof"), 3);
  EXPECT_GT(rc.at("p_value").get<double>(), 0.05);
  EXPECT_TRUE(has_code(f, "paper_values_indistinguishable"));
  // Far from the paper's values (Sigma_c = 0.3): distinguished, no such warning.
  const testing::Truth far{0.3, 1.2, 0.8};
  const nlohmann::json b = analyze(testing::synth_records(far, 6), fast());
  EXPECT_FALSE(has_code(b.at("fss")[0], "paper_values_indistinguishable"));
}

}  // namespace
}  // namespace ys::analysis
