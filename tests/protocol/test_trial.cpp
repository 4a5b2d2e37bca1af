// A trial end to end: at the final MS packing every grain's net force and the plate's net force
// are within f_tol, the grains' force on the plate balances the applied (tau, -p) L^(d-1), and
// gamma_ms is the plate-displacement formula. Same seed -> bitwise the same; new seed -> new packing.
#include <gtest/gtest.h>

#include "yieldscale/protocol/trial.hpp"

namespace ys {
namespace {

template <int D>
void check_ms_balance(const Params& p) {
  const auto k = protocol::prepare(p);
  ASSERT_EQ(k.prep.outcome, protocol::Outcome::ms) << k.prep.reason;
  auto sim = protocol::make_sim<D>(p, k, p.sigma);
  protocol::StageLimits lim{p.f_tol, p.t_max, p.gamma_max};
  auto strain = [&](const protocol::ShearSim<D>& s) {
    return protocol::plate_strain(s, k.plate_x, k.plate_y);
  };
  const auto st = protocol::run_to_ms<D>(sim, lim, strain);
  ASSERT_EQ(st.outcome, protocol::Outcome::ms) << st.reason;
  const auto& s = sim.system();
  for (std::size_t i = 0; i < s.n_grains; ++i) EXPECT_LE(norm(s.force[i]), p.f_tol) << i;
  // The plate: round up L/spacing particles per periodic direction; its load is per unit area.
  const double area = p.boundary_area();
  EXPECT_EQ(area, std::pow(p.L, D - 1));
  EXPECT_EQ(static_cast<double>(s.n_plate()),
            std::pow(p.lattice_count(p.plate_spacing_effective()), D - 1));
  EXPECT_LT(s.n_plate(), area);  // the default plate has gaps (docs/boundaries.md)
  // Force of the grains on the plate = -(tau, -p) L^(d-1) up to f_tol per D^(d-1) of area.
  const auto& pl = *sim.plate();
  EXPECT_NEAR(pl.f_contact[0], -p.sigma * area, p.f_tol * area);
  EXPECT_NEAR(pl.f_contact[1], 1.0 * area, p.f_tol * area);
  if constexpr (D == 3) EXPECT_NEAR(pl.f_contact[2], 0.0, p.f_tol * area);
  // And the same through the full trial: gamma_ms = dx / ((y_i + y_f)/2).
  const auto r = protocol::run_trial(p);
  ASSERT_EQ(r.outcome, protocol::Outcome::ms);
  EXPECT_DOUBLE_EQ(r.strain_ms, r.plate_dx / (0.5 * (r.y_initial + r.y_final)));
  EXPECT_DOUBLE_EQ(r.plate_dx, pl.x[0] - k.plate_x);
  EXPECT_GT(r.strain_ms, 0.0);
  EXPECT_LE(r.shear.grain_residual, p.f_tol);
  EXPECT_LE(r.shear.plate_residual, p.f_tol);
}

TEST(Trial, MsForceBalance2D) {
  Params p;
  p.dim = 2;
  p.L = 8;
  p.sigma = 0.08;
  p.seed = 3;
  p.f_tol = 1e-7;
  check_ms_balance<2>(p);
}

TEST(Trial, MsForceBalance3D) {
  Params p;
  p.dim = 3;
  p.L = 4;
  p.sigma = 0.08;
  p.seed = 3;
  p.f_tol = 1e-7;
  check_ms_balance<3>(p);
}

nlohmann::json strip_wall_time(nlohmann::json j) {
  j.erase("wall_s");
  j["prepare"].erase("wall_s");
  j["shear"].erase("wall_s");
  return j;
}

TEST(Trial, SameSeedBitwiseIdenticalNewSeedDifferent) {
  Params p;
  p.dim = 2;
  p.L = 6;
  p.sigma = 0.1;
  p.seed = 21;
  const auto a = protocol::prepare(p), b = protocol::prepare(p);
  EXPECT_EQ(a.pos, b.pos);  // bitwise
  EXPECT_EQ(a.plate_y, b.plate_y);
  EXPECT_EQ(strip_wall_time(protocol::to_json(protocol::run_trial(p))),
            strip_wall_time(protocol::to_json(protocol::run_trial(p))));
  Params q = p;
  q.seed = 22;
  const auto c = protocol::prepare(q);
  EXPECT_NE(a.pos, c.pos);
  EXPECT_NE(a.plate_y, c.plate_y);
  Params t = p;
  t.trial = 1;  // another trial index is another packing too
  EXPECT_NE(protocol::prepare(t).pos, a.pos);
}

TEST(Trial, CensoredAtGammaMax) {
  Params p;
  p.dim = 2;
  p.L = 6;
  p.sigma = 0.5;  // far above Sigma_c: flows
  p.gamma_max = 0.3;
  p.seed = 2;
  const auto r = protocol::run_trial(p);
  EXPECT_EQ(r.outcome, protocol::Outcome::censored);
  EXPECT_TRUE(r.censored());
  EXPECT_GE(r.strain_ms, 0.3);
  EXPECT_LT(r.strain_ms, 0.31);
  EXPECT_NE(r.reason.find("gamma_max"), std::string::npos);
}

// A flowing trial records its displacement profile by height (protocol/flow_profile.hpp): 8
// bands, the plate's displacement, grains carried between the wall (at rest) and the plate.
TEST(Trial, RecordsTheFlowProfile) {
  Params p;
  p.dim = 2;
  p.L = 8;
  p.sigma = 0.5;
  p.gamma_max = 1.0;
  p.seed = 2;
  const auto r = protocol::run_trial(p);
  // The typed record as the trial JSON writes it.
  const nlohmann::json f = r.flow_profile ? protocol::to_json(*r.flow_profile) : nlohmann::json();
  ASSERT_TRUE(f.is_object());
  EXPECT_EQ(f["bands"].get<int>(), 8);
  EXPECT_DOUBLE_EQ(f["plate_dx"].get<double>(), r.plate_dx);
  const auto& d = f["disp"];
  ASSERT_EQ(d.size(), 8u);
  for (const auto& v : d) {
    ASSERT_TRUE(v.is_number());
    EXPECT_GT(v.get<double>(), -0.05 * r.plate_dx);
    EXPECT_LT(v.get<double>(), 1.05 * r.plate_dx);
  }
  EXPECT_LT(d[0].get<double>(), 0.25 * r.plate_dx);  // the wall holds the bottom band
  EXPECT_GT(d[7].get<double>(), 0.75 * r.plate_dx);  // the plate carries the top band
  EXPECT_TRUE(protocol::to_json(r).contains("flow_profile"));
}

TEST(Trial, FailureIsAResultNotACrash) {
  Params p;
  p.dim = 2;
  p.L = 6;
  p.kappa = 0.5;  // springs far too soft for p = 1: grains overlap by more than half a diameter
  const auto r = protocol::run_trial(p);
  EXPECT_EQ(r.outcome, protocol::Outcome::failed);
  EXPECT_NE(r.reason.find("overlap beyond half a diameter"), std::string::npos) << r.reason;
}

}  // namespace
}  // namespace ys
