// The microstructure of real MS packings from the engine: the prepared packing (Sigma = 0, plate
// load (0, -p)) rebuilt from protocol::prepare's Packing with geometry::assemble, as
// protocol::shear does. Bounds from the recorded MS residuals (ms_checks.hpp).
#include <gtest/gtest.h>

#include <cstdio>
#include <memory>

#include "ms_checks.hpp"
#include "prepared_sim.hpp"
#include "yieldscale/core/rng.hpp"
#include "yieldscale/geometry/simple_shear.hpp"
#include "yieldscale/protocol/shear_sim.hpp"
#include "yieldscale/protocol/stage.hpp"
#include "yieldscale/protocol/trial.hpp"

namespace ys {
namespace {

using testing_ms::prepare_sim;
using testing_ms::Prepared;
using testing_ms::small_params;

template <int D>
void check_prepared(int L) {
  const Params p = small_params(D, L);
  const Prepared<D> pr = prepare_sim<D>(p);
  ASSERT_EQ(pr.st.outcome, protocol::Outcome::ms) << pr.st.reason;
  const System<D>& sys = pr.sim->system();
  const dynamics::Plate<D>& plate = *pr.sim->plate();
  const protocol::Packing k = protocol::prepare(p);  // same trial through the public API
  ASSERT_EQ(k.plate_y, plate.x[1]);
  ASSERT_EQ(k.prep.grain_residual, pr.st.grain_residual);
  const auto m = measure::compute_microstructure(sys, plate.x[1], p.K());
  EXPECT_TRUE(testing_ms::check_ms_packing<D>(sys, m, p.K(), 0.0, 1.0, pr.st.grain_residual,
                                              pr.st.plate_residual));
  const auto b =
      testing_ms::ms_bounds<D>(sys, m, p.K(), pr.st.grain_residual, pr.st.plate_residual);
  const nlohmann::json j = measure::measure_packing(sys, plate, p);
  std::printf(
      "[ dim %d L %d ] phi %.6f Z %.4f rattlers %d sigma_yy %.6f sigma_all_yy %.12f "
      "sigma_xy/yy %.3e (bound %.3e) lambda_x %.4f rho_x %.4f contacts g/w/p %d/%d/%d "
      "flux bound %.2e\n",
      D, L, j["phi_ms"].get<double>(), j["Z"].get<double>(), j["n_rattlers"].get<int>(),
      m.sigma[1][1], m.sigma_all[1][1], j["sigma_xy_over_yy"].get<double>(),
      (b.flux + b.boundary_xy) / m.sigma[1][1], j["lambda_x"].get<double>(),
      j["rho_x"].get<double>(), j["n_contacts_grain"].get<int>(), j["n_contacts_wall"].get<int>(),
      j["n_contacts_plate"].get<int>(), b.flux);
  // Plausibility of an MS packing near jamming (frictionless, isostatic-ish).
  EXPECT_GT(j["phi_ms"].get<double>(), D == 2 ? 0.70 : 0.50);
  EXPECT_LT(j["phi_ms"].get<double>(), D == 2 ? 0.90 : 0.70);
  EXPECT_GT(j["Z"].get<double>(), D == 2 ? 3.0 : 4.5);
  EXPECT_LT(j["Z"].get<double>(), D == 2 ? 4.6 : 6.8);
  EXPECT_GT(j["n_contacts_wall"].get<int>(), 0);
  EXPECT_GT(j["n_contacts_plate"].get<int>(), 0);
  // Every scalar the analysis reads is a number (no null from 0/0 on a real packing).
  for (const auto& [key, v] : j.items()) {
    if (key != "tensors") {
      EXPECT_TRUE(v.is_number()) << key;
    }
  }
  if constexpr (D == 3) {
    // sigma_xz is not fixed by the boundary load; it is a finite-size fluctuation.
    EXPECT_LT(std::abs(m.sigma[0][2] / m.sigma[1][1]), 0.2);
    std::printf("[ dim 3 ] sigma_xz/yy %.3e sigma_yz/yy %.3e\n", m.sigma[0][2] / m.sigma[1][1],
                m.sigma[1][2] / m.sigma[1][1]);
  }
}

// A System rebuilt from the Packing (as protocol::shear does) is the MS state, equal in the
// measurement to the live one (in 3D the plate's z offset is part of the Packing).
template <int D>
void check_rebuilt(int L) {
  const Params p = small_params(D, L);
  const Prepared<D> pr = prepare_sim<D>(p);
  const protocol::Packing k = protocol::prepare(p);
  std::vector<Vec<D>> x(k.n_grains());
  for (std::size_t i = 0; i < x.size(); ++i)
    for (int a = 0; a < D; ++a) x[i][a] = k.pos[i * D + a];
  dynamics::Plate<D> plate;
  const System<D> sys =
      geometry::assemble<D>(p, x, k.diameter, k.plate_x, k.plate_y, plate, k.plate_z);
  const auto m_live =
      measure::compute_microstructure(pr.sim->system(), pr.sim->plate()->x[1], p.K());
  const auto m_rebuilt = measure::compute_microstructure(sys, plate.x[1], p.K());
  EXPECT_EQ(m_rebuilt.n_contacts_grain, m_live.n_contacts_grain);
  EXPECT_NEAR(m_rebuilt.sigma_all[1][1], m_live.sigma_all[1][1],
              1e-10);  // plate particles carry rounding drift
  EXPECT_NEAR(m_rebuilt.sigma[0][1], m_live.sigma[0][1], 1e-10);
}

TEST(MsPacking, Rebuilt2D) { check_rebuilt<2>(6); }
TEST(MsPacking, Rebuilt3D) { check_rebuilt<3>(4); }

TEST(MsPacking, Prepared2D) { check_prepared<2>(6); }
TEST(MsPacking, Prepared3D) { check_prepared<3>(4); }

}  // namespace
}  // namespace ys
