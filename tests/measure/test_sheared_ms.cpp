// The final MS packing of a sheared trial (Sigma > 0): with wall and plate contacts the momentum
// flux equals (tau, p) to the MS tolerance; the paper's grain-only tensor gives
// sigma_xy/sigma_yy = -Sigma within the bound set by the wall and plate contact layers; in 3D
// sigma_yz = sigma_xz-type plate tractions vanish. Bounds: ms_checks.hpp.
#include <gtest/gtest.h>

#include "ms_checks.hpp"
#include "yieldscale/protocol/trial.hpp"

namespace ys {
namespace {

template <int D>
void check_sheared(int L, double sigma) {
  Params p;
  p.dim = D;
  p.L = L;
  p.sigma = sigma;
  p.seed = 5;
  p.f_tol = 1e-8;
  const auto k = protocol::prepare(p);
  ASSERT_EQ(k.prep.outcome, protocol::Outcome::ms);
  auto sim = protocol::make_sim<D>(p, k, sigma);
  auto strain = [&](const protocol::ShearSim<D>& s) {
    return protocol::plate_strain(s, k.plate_x, k.plate_y);
  };
  const auto st = protocol::run_to_ms<D>(sim, {p.f_tol, p.t_max, p.gamma_max}, strain);
  ASSERT_EQ(st.outcome, protocol::Outcome::ms) << st.reason;
  const auto m = measure::compute_microstructure(sim.system(), sim.plate()->x[1], p.K());
  EXPECT_TRUE(testing_ms::check_ms_packing<D>(sim.system(), m, p.K(), sigma, 1.0, st.grain_residual,
                                              st.plate_residual));
  // sigma_xy + Sigma sigma_yy = e1 - Sigma b_yy + Sigma e2 with |e1| <= flux + b_xy, |e2| <= flux.
  const auto b =
      testing_ms::ms_bounds(sim.system(), m, p.K(), st.grain_residual, st.plate_residual);
  const double ratio = m.sigma[0][1] / m.sigma[1][1];
  const double bound = (b.flux + b.boundary_xy + sigma * (b.boundary_yy + b.flux)) / m.sigma[1][1];
  EXPECT_NEAR(ratio, -sigma, bound);
  EXPECT_NEAR(m.sigma_all[0][1] / m.sigma_all[1][1], -sigma, 1e-6);
  // The trial JSON carries the same measurement at the final packing.
  const auto r = protocol::run_trial(p);
  ASSERT_EQ(r.outcome, protocol::Outcome::ms);
  // The typed records as the trial JSON writes them.
  const nlohmann::json micro_initial =
      r.micro_initial ? measure::to_json(*r.micro_initial) : nlohmann::json::object();
  const nlohmann::json micro_final =
      r.micro_final ? measure::to_json(*r.micro_final) : nlohmann::json::object();
  EXPECT_DOUBLE_EQ(micro_final["sigma_xy_over_yy"].get<double>(), ratio);
  // The isotropic start carries no shear stress: exactly (to f_tol) with the boundary contacts,
  // up to finite-size noise without them. Between the gapped wall and plate lattices part of the
  // load runs through the grains nested in them, and that noise is larger: rms 0.015 at 3D L = 4
  // over seeds 1-8 (0.003 between touching lattices); seed 5 has 0.027 (docs/boundaries.md).
  EXPECT_NEAR(micro_initial["sigma_all_xy_over_yy"].get<double>(), 0.0, 1e-6);
  EXPECT_NEAR(micro_initial["sigma_xy_over_yy"].get<double>(), 0.0, 0.5 * sigma);
  EXPECT_GT(micro_final["Z"].get<double>(), D == 2 ? 3.0 : 4.5);
}

TEST(ShearedMs, FluxAndStressRatio2D) { check_sheared<2>(8, 0.08); }
TEST(ShearedMs, FluxAndStressRatio3D) { check_sheared<3>(4, 0.08); }

}  // namespace
}  // namespace ys
