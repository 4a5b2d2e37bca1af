#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "synthetic.hpp"
#include "yieldscale/analysis/analyze.hpp"

namespace ys::analysis {
namespace {

bool has_warning(const nlohmann::json& a, const std::string& part) {
  for (const auto& w : a.at("warnings")) {
    if (w.get<std::string>().find(part) != std::string::npos) return true;
  }
  return false;
}

TEST(Analyze, EmptyInputThrowsWithSource) {
  AnalysisOptions opt;
  opt.source = "runs/campaign.db";
  try {
    analyze({}, opt);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "no trials in runs/campaign.db");
  }
  std::vector<TrialRecord> one(3);
  opt.estimator = "median";
  EXPECT_THROW(analyze(one, opt), std::runtime_error);
}

TEST(Analyze, TooFewPointsGivesNullSummaryNoThrow) {
  std::vector<TrialRecord> recs;
  for (int k = 0; k < 3; ++k) {
    for (int i = 0; i < 10; ++i) {
      TrialRecord r;
      r.L = 8 + 8 * (k % 2);
      r.sigma = 0.1 + 0.01 * k;
      r.strain = 0.1 + 0.05 * i;
      recs.push_back(r);
    }
  }
  const nlohmann::json a = analyze(recs, AnalysisOptions{});
  ASSERT_EQ(a.at("fss").size(), 1u);
  const auto& f = a.at("fss")[0];
  EXPECT_TRUE(f.at("best").is_null());
  EXPECT_TRUE(f.at("summary").at("sigma_c").is_null());
  EXPECT_TRUE(f.at("summary").at("nu_err").is_null());
  EXPECT_EQ(f.at("summary").at("n_good_fits"), 0);
  EXPECT_TRUE(f.at("bootstrap").at("nu").is_null());
  EXPECT_TRUE(has_warning(a, "fss (shear, 2)"));
}

TEST(Analyze, SyntheticCampaignEndToEnd) {
  const testing::Truth t{0.11, 1.8, 0.57};
  std::vector<TrialRecord> recs = testing::synth_records(t, 3);
  // A lone trial at an extra point; a censored trial; a failed trial; microstructure.
  TrialRecord lone;
  lone.L = 6;
  lone.sigma = 0.14;
  lone.strain = 0.3;
  recs.push_back(lone);
  recs[0].status = TrialStatus::censored;
  recs[1].status = TrialStatus::failed;
  for (std::size_t i = 2; i < recs.size(); ++i) {
    recs[i].fields["phi_ms"] =
        0.84 - 0.1 * std::pow(recs[i].L, -1.25) + 1e-4 * (static_cast<double>(i % 7) - 3.0);
  }
  AnalysisOptions opt;
  opt.bootstrap_resamples = 100;
  opt.gof_resamples = 50;
  const nlohmann::json a = analyze(recs, opt);

  EXPECT_EQ(a.at("schema"), 1);
  EXPECT_EQ(a.at("observable"), "gamma_ms");
  ASSERT_EQ(a.at("points").size(), 41u);
  const auto& p0 = a.at("points")[0];  // sorted: L = 6 first
  EXPECT_EQ(p0.at("L"), 6);
  EXPECT_EQ(p0.at("n"), 1);
  EXPECT_TRUE(p0.at("sem").is_null());
  EXPECT_TRUE(has_warning(a, "point (shear, 2, 6, 0.14) has 1 trial: no standard error, excluded"));
  const auto& p1 = a.at("points")[1];
  EXPECT_EQ(p1.at("n"), 199);
  EXPECT_EQ(p1.at("n_censored"), 1);
  EXPECT_EQ(p1.at("n_failed"), 1);
  EXPECT_EQ(p1.at("gammas").size(), 199u);
  EXPECT_EQ(p1.at("micro").at("phi_ms").at("n"), 198);  // 200 - censored - failed

  const auto& f = a.at("fss")[0];
  EXPECT_EQ(f.at("estimator"), "mean_mle");
  ASSERT_FALSE(f.at("best").is_null());
  for (const auto& e : f.at("scan")) EXPECT_NE(e.at("L_min"), 6);  // the lone point is out
  const auto& s = f.at("summary");
  EXPECT_NEAR(s.at("sigma_c").get<double>(), t.sigma_c, s.at("sigma_c_err").get<double>());
  EXPECT_NEAR(s.at("nu").get<double>(), t.nu, s.at("nu_err").get<double>());
  const auto& bs = f.at("bootstrap").at("sigma_c");
  ASSERT_TRUE(bs.is_array());
  EXPECT_LT(bs[0].get<double>(), bs[1].get<double>());
  EXPECT_NEAR(f.at("hh_quality").at("sigma_c").get<double>(), t.sigma_c, 0.1 * t.sigma_c);
  ASSERT_EQ(a.at("nu_J").size(), 1u);
  EXPECT_TRUE(a.at("nu_J")[0].at("phi_J_fitted").get<bool>());  // no "shear2" phi_J given
  EXPECT_NEAR(a.at("reference").at("shear3").at("sigma_c")[0].get<double>(), 0.109, 1e-12);
  // The nu profile: one per distinct window, and the reference (paper's) window; the truth
  // (nu = 1.8) and the paper's 1.84 are both inside the data's one-sigma range.
  const auto& np = f.at("nu_profile");
  ASSERT_FALSE(np.at("windows").empty());
  EXPECT_EQ(np.at("windows")[0].at("chi2").size(), np.at("nu").size());
  EXPECT_NEAR(np.at("reference_nu").get<double>(), 1.84, 1e-12);
  const auto& rw = np.at("reference_window");
  ASSERT_FALSE(rw.is_null());
  EXPECT_LT(rw.at("delta_at_reference_nu").get<double>(), 1.0);
  const auto& iv = rw.at("nu_interval");
  EXPECT_TRUE(iv[0].is_null() || iv[0].get<double>() < t.nu);
  EXPECT_TRUE(iv[1].is_null() || iv[1].get<double>() > t.nu);

  // Same input and seed: identical output.
  EXPECT_EQ(analyze(recs, opt), a);

  const auto dir = std::filesystem::temp_directory_path() / "ys_analysis_test_out";
  std::filesystem::remove_all(dir);
  write_analysis(a, dir.string());
  std::ifstream pts(dir / "points.csv"), scan(dir / "fss_scan.csv");
  std::string line;
  std::getline(pts, line);
  EXPECT_EQ(line.rfind("geometry,dim,L,sigma,n,n_ms", 0), 0u);
  EXPECT_NE(line.find(",sem_mle,sem_mle_fisher,"), std::string::npos);
  int rows = 0;
  while (std::getline(pts, line)) ++rows;
  EXPECT_EQ(rows, 41);
  std::getline(scan, line);
  EXPECT_EQ(line.rfind("geometry,dim,estimator,x_max,L_min", 0), 0u);
  EXPECT_EQ(nlohmann::json::parse(std::ifstream(dir / "analysis.json")), a);
}

// Analysis plan v2: the Gaussian-process scaling analysis on the headline window's points is in
// fss[].gp_scaling, converged, with the truth inside its 95 % Sigma_c interval (a truth that is
// not the paper's), and the plan's version is recorded.
TEST(Analyze, GaussianProcessCrossCheckOnTheHeadlineWindow) {
  const testing::Truth t{0.093, 1.35, 0.6};
  const std::vector<TrialRecord> recs = testing::synth_records(t, 17);
  AnalysisOptions opt;
  opt.bootstrap_resamples = 0;
  opt.gof_resamples = 0;
  const nlohmann::json a = analyze(recs, opt);
  EXPECT_EQ(a.at("analysis_plan"), "2 (2026-12-25)");
  const auto& f = a.at("fss")[0];
  ASSERT_TRUE(f.at("headline").at("window").is_object());
  const auto& g = f.at("gp_scaling");
  ASSERT_TRUE(g.is_object());
  EXPECT_TRUE(g.at("converged").get<bool>());
  EXPECT_EQ(g.at("n_points"), f.at("headline").at("window").at("n_points"));
  const auto& iv = g.at("profile").at("sigma_c").at("interval_95");
  ASSERT_TRUE(iv[0].is_number() && iv[1].is_number());
  EXPECT_LT(iv[0].get<double>(), t.sigma_c);
  EXPECT_GT(iv[1].get<double>(), t.sigma_c);
  EXPECT_NE(g.at("points").get<std::string>().find("headline window"), std::string::npos);
}

}  // namespace
}  // namespace ys::analysis
