// The incremental protocol (sigma_step > 0; paper Sec. II): Sigma raised in steps, each run to
// MS, strain summed. One step that reaches Sigma at once is the one-step trial bitwise; in steps,
// the final packing is MS at the final Sigma (grain and plate forces within f_tol, the grains'
// force on the plate balancing (tau, -p) L^(d-1)) and the stage counts every step's work.
#include <gtest/gtest.h>

#include "yieldscale/io/key_table.hpp"
#include "yieldscale/protocol/trial.hpp"

namespace ys {
namespace {

nlohmann::json strip(nlohmann::json j) {
  for (auto* o : {&j, &j["prepare"], &j["shear"]}) o->erase("wall_s");
  j.erase("params");
  return j;
}

Params base_2d() {
  Params p;
  p.dim = 2;
  p.L = 8;
  p.sigma = 0.1;
  p.seed = 4;
  p.f_tol = 1e-7;
  return p;
}

TEST(Incremental, OneStepToSigmaIsTheOneStepTrialBitwise) {
  Params p = base_2d();
  Params q = p;
  q.sigma_step = p.sigma;  // one step of the full size
  EXPECT_EQ(strip(protocol::to_json(protocol::run_trial(p))),
            strip(protocol::to_json(protocol::run_trial(q))));
  q.sigma_step = 1.0;  // a step larger than Sigma is one step too
  EXPECT_EQ(strip(protocol::to_json(protocol::run_trial(p))),
            strip(protocol::to_json(protocol::run_trial(q))));
}

TEST(Incremental, StepsEndMechanicallyStableAtTheFinalSigma) {
  Params p = base_2d();
  p.sigma_step = 0.025;  // 4 steps: 0.025, 0.05, 0.075, 0.1
  p.f_tol = 1e-7;
  const auto k = protocol::prepare(p);
  ASSERT_EQ(k.prep.outcome, protocol::Outcome::ms);
  const auto r = protocol::shear(p, k);
  ASSERT_EQ(r.outcome, protocol::Outcome::ms) << r.reason;
  EXPECT_LE(r.shear.grain_residual, p.f_tol);
  EXPECT_LE(r.shear.plate_residual, p.f_tol);
  EXPECT_GT(r.strain_ms, 0.0);
  // The final stress is the final Sigma's: sigma_xy / sigma_yy = -Sigma from the wall/plate
  // contacts included (measure/microstructure.cpp).
  // The typed record as the trial JSON writes it.
  const nlohmann::json m =
      r.micro_final ? measure::to_json(*r.micro_final) : nlohmann::json::object();
  ASSERT_TRUE(m.contains("sigma_all_xy_over_yy")) << m.dump();
  EXPECT_NEAR(m["sigma_all_xy_over_yy"].get<double>(), -p.sigma, 1e-4);
  // Each step starts where the last stopped, so the steps' work adds up: more shear steps than
  // the first increment alone takes.
  Params first = p;
  first.sigma = p.sigma_step;
  first.sigma_step = 0.0;
  const auto r1 = protocol::shear(first, k);
  ASSERT_EQ(r1.outcome, protocol::Outcome::ms);
  EXPECT_GT(r.shear.steps, r1.shear.steps);
  EXPECT_GT(r.shear.neighbor_builds, r1.shear.neighbor_builds - 1);
}

TEST(Incremental, CensoringAppliesToTheSummedStrain) {
  Params p;
  p.dim = 2;
  p.L = 6;
  p.sigma = 0.5;  // far above Sigma_c: flows in the steps above Sigma_c
  p.sigma_step = 0.1;
  p.gamma_max = 0.3;
  p.seed = 2;
  const auto r = protocol::run_trial(p);
  EXPECT_EQ(r.outcome, protocol::Outcome::censored);
  EXPECT_GE(r.strain_ms, 0.3);
  EXPECT_LT(r.strain_ms, 0.31);
  EXPECT_NE(r.reason.find("gamma_max"), std::string::npos) << r.reason;
  EXPECT_NE(r.reason.find("step"), std::string::npos) << r.reason;  // which step stopped
}

TEST(Incremental, RiverbedRefusesSigmaStep) {
  Params p;
  p.geometry = "riverbed";
  p.dim = 2;
  p.L = 10;
  p.sigma_step = 0.01;
  try {
    io::validate(p, "test");
    FAIL() << "no error";
  } catch (const io::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("sigma_step"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace ys
