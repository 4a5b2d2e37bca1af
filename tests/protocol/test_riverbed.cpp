// The riverbed geometry (docs/protocol.md "Riverbed geometry (2D)"): body force b_i = -m_i g' y_hat +
// B_i v0 (y_i/H) x_hat with the integrator's drag -B_i v_i, no plate. A settled bed carries its
// weight on the wall; the fluid force at rest is B v0 y/H; a free grain relaxes to the fluid
// velocity v0 y/H at rate B/m; small Sigma' stops, large Sigma' is censored at the displacement
// cap; riverbed needs dim = 2; bottom_wall = "no_slip" holds what the rough wall lets slide.
#include <cmath>

#include <gtest/gtest.h>

#include "yieldscale/geometry/riverbed.hpp"
#include "yieldscale/io/key_table.hpp"
#include "yieldscale/protocol/trial.hpp"

namespace ys {
namespace {

Params riverbed(int L, double sigma) {
  Params p;
  io::set_param(p, "geometry", std::string("riverbed"), "test");
  p.dim = 2;
  p.L = L;
  p.sigma = sigma;
  p.f_tol = 1e-8;
  p.seed = 5;
  return p;
}

// Two grains out of contact in an L = 10 bed: a small one at (2, 3), a large one at (6, 8.5).
protocol::Packing two_lone_grains() {
  protocol::Packing k;
  k.dim = 2;
  k.L = 10;
  k.pos = {2.0, 3.0, 6.0, 8.5};
  k.diameter = {1.0, 1.4};
  return k;
}

// Every grain touches another particle (grain or wall), periodic in x.
void expect_all_in_contact(const System<2>& s) {
  for (std::size_t i = 0; i < s.n_grains; ++i) {
    bool touch = false;
    for (std::size_t j = 0; j < s.size() && !touch; ++j) {
      if (j == i) continue;
      Vec<2> d = s.pos[j] - s.pos[i];
      d[0] -= s.box.L * std::round(d[0] / s.box.L);
      const double dij = 0.5 * (s.diameter[i] + s.diameter[j]);
      touch = norm(d) < dij;
    }
    EXPECT_TRUE(touch) << "grain " << i << " at y = " << s.pos[i][1] << " has no contact";
  }
}

// Sum of the contact forces on the wall particles (the force the grains exert on the wall).
Vec<2> wall_force(const System<2>& s) {
  Vec<2> f{};
  for (std::size_t k = s.wall_begin; k < s.plate_begin; ++k) f += s.force[k];
  return f;
}

// The two force-balance tests below use the rough wall, where the wall's contact forces are the
// whole boundary force. (With the riverbed's default no-slip bottom the wall also holds the
// bottom grains tangentially, a force that is not a contact force; NoSlipBedAtMsHoldsItsBottomLayer
// checks that case's normal balance.)
Params rough_riverbed(int L, double sigma) {
  Params p = riverbed(L, sigma);
  io::set_param(p, "bottom_wall", std::string("rough"), "test");
  return p;
}

TEST(Riverbed, SettledBedCarriesItsWeightOnTheWall) {
  const Params p = rough_riverbed(10, 0.0);
  const auto k = protocol::prepare(p);
  ASSERT_EQ(k.prep.outcome, protocol::Outcome::ms) << k.prep.reason;
  ASSERT_EQ(k.n_grains(), 50u);  // N = 5L
  long n_small = 0;
  for (double d : k.diameter) n_small += d == 1.0;
  EXPECT_EQ(n_small, 25);  // N/2 small, N/2 large (1.4)
  auto sim = protocol::make_sim<2>(p, k, 0.0);
  const auto& s = sim.system();
  EXPECT_EQ(s.n_plate(), 0u);
  EXPECT_EQ(s.n_wall(), 10u);
  EXPECT_EQ(sim.plate_residual(), 0.0);
  EXPECT_LE(sim.grain_residual(), p.f_tol);
  double weight = 0.0;
  for (std::size_t i = 0; i < s.n_grains; ++i) {
    EXPECT_DOUBLE_EQ(s.mass[i], s.diameter[i] * s.diameter[i]);
    weight += s.mass[i];                                      // g' = 1
    EXPECT_LE(s.pos[i][1] + 0.5 * s.diameter[i], k.plate_y);  // bed height = highest grain top
  }
  EXPECT_NEAR(weight, 25.0 * (1.0 + 1.96), 1e-12);
  const double tol = static_cast<double>(s.n_grains) * p.f_tol;
  const Vec<2> fw = wall_force(s);
  EXPECT_NEAR(fw[1], -weight, tol);  // the grains push the wall down with their whole weight
  EXPECT_NEAR(fw[0], 0.0, tol);
  expect_all_in_contact(s);
  EXPECT_DOUBLE_EQ(k.plate_y, geometry::bed_height(s));
  EXPECT_GT(k.plate_y, 5.0);  // 50 grains of mean area 1.16 on L = 10: a bed several layers deep
  EXPECT_LT(k.plate_y, 10.0);
}

TEST(Riverbed, FluidForceAtRestIsBv0yOverH) {
  const auto b = dynamics::BodyForce::riverbed(0.5 / 5.0, 5.0);  // Sigma' = 0.5, Gamma' = 5
  for (double y : {0.5, 2.0, 7.3}) {
    const Vec<2> f = b.at<2>(1.96, 5.0, Vec<2>{3.0, y});
    EXPECT_DOUBLE_EQ(f[0], 5.0 * 0.1 * y / 5.0);
    EXPECT_DOUBLE_EQ(f[1], -1.96);
  }
  // In the engine: lone grains out of contact carry exactly the body force as their net force.
  Params p = riverbed(10, 0.5);
  const protocol::Packing k = two_lone_grains();
  auto sim = protocol::make_sim<2>(p, k, p.sigma);
  const auto& s = sim.system();
  const double v0 = p.sigma / p.Gamma;
  EXPECT_NEAR(s.force[0][0], 5.0 * v0 * 3.0 / 5.0, 1e-15);
  EXPECT_NEAR(s.force[0][1], -1.0, 1e-15);
  EXPECT_NEAR(s.force[1][0], 5.0 * v0 * 8.5 / 5.0, 1e-15);
  EXPECT_NEAR(s.force[1][1], -1.96, 1e-15);
  EXPECT_NEAR(sim.grain_residual(), std::hypot(0.85, 1.96), 1e-14);
}

TEST(Riverbed, FreeGrainRelaxesToTheFluidVelocity) {
  // Gravity off, a grain at fixed height y: v_x(t) = v_inf (1 - exp(-B t/m)), v_inf = v0 y/H.
  const Params p = riverbed(10, 0.5);
  const double v0 = p.sigma / p.Gamma, H = p.riverbed_H(), B = p.B();
  for (double d : {1.0, 1.4}) {
    const double m = d * d, y = 4.0, vinf = v0 * y / H;
    System<2> sys = geometry::assemble_riverbed(p, {Vec<2>{1.0, y}}, {d});
    protocol::ShearSim<2> sim(p, std::move(sys), std::nullopt,
                              dynamics::BodyForce{true, 0.0, v0 / H});
    for (double t_check : {0.1, 0.5, 3.0}) {
      while (sim.time() < t_check - 1e-12) sim.step();
      const double t = sim.time(), e = std::exp(-B * t / m);
      EXPECT_NEAR(sim.system().vel[0][0], vinf * (1.0 - e), 1e-4 * vinf) << d << " " << t;
      EXPECT_NEAR(sim.mean_displacement(), vinf * (t - (1.0 - e) * m / B), 1e-4 * vinf * t)
          << d << " " << t;
      EXPECT_EQ(sim.system().pos[0][1], y);  // no vertical force
    }
  }
}

TEST(Riverbed, SmallShieldsNumberStopsWithForceBalance) {
  const Params p = rough_riverbed(10, 0.1);
  const auto k = protocol::prepare(p);
  ASSERT_EQ(k.prep.outcome, protocol::Outcome::ms) << k.prep.reason;
  auto sim = protocol::make_sim<2>(p, k, p.sigma);
  const protocol::StageLimits lim{p.f_tol, p.t_max, p.gamma_max};
  auto delta = [](const protocol::ShearSim<2>& s) { return s.mean_displacement(); };
  const auto st = protocol::run_to_ms<2>(sim, lim, delta);
  ASSERT_EQ(st.outcome, protocol::Outcome::ms) << st.reason;
  // At MS the wall carries the weight and the whole fluid force at rest, sum B_i v0 y_i/H.
  const auto& s = sim.system();
  double weight = 0.0, drag = 0.0;
  for (std::size_t i = 0; i < s.n_grains; ++i) {
    weight += s.mass[i];
    drag += s.drag[i] * (p.sigma / p.Gamma) * s.pos[i][1] / p.riverbed_H();
  }
  const double tol = static_cast<double>(s.n_grains) * p.f_tol;
  const Vec<2> fw = wall_force(s);
  EXPECT_NEAR(fw[1], -weight, tol);
  EXPECT_NEAR(fw[0], drag, tol);
  EXPECT_GT(drag, 0.02 * 50 * 1.0);  // B v0/H = 0.02 per unit height; mean grain height > 1
  // The full trial: same numbers, delta_ms in gamma_ms, bed heights recorded.
  const auto r = protocol::run_trial(p);
  ASSERT_EQ(r.outcome, protocol::Outcome::ms) << r.reason;
  EXPECT_DOUBLE_EQ(r.strain_ms, sim.mean_displacement());
  EXPECT_GT(r.strain_ms, 0.0);
  EXPECT_LT(r.strain_ms, 0.5);  // the bed creeps a little and stops
  EXPECT_DOUBLE_EQ(r.y_initial, k.plate_y);
  EXPECT_NEAR(r.y_final, r.y_initial, 0.5);
  EXPECT_EQ(r.plate_dx, 0.0);
  EXPECT_LE(r.shear.grain_residual, p.f_tol);
  EXPECT_EQ(r.shear.plate_residual, 0.0);
  const auto j = protocol::to_json(r);
  EXPECT_EQ(j["params"]["geometry"], "riverbed");
  EXPECT_EQ(j["params"]["N"], 50);
  ASSERT_TRUE(j.contains("micro_final"));
  EXPECT_GT(j["micro_final"]["phi_ms"].get<double>(), 0.5);
  EXPECT_LT(j["micro_final"]["phi_ms"].get<double>(), 0.9);
}

TEST(Riverbed, LargeShieldsNumberIsCensoredAtTheDisplacementCap) {
  Params p = riverbed(10, 1.0);
  p.gamma_max = 2.0;
  for (int t = 0; t < 2; ++t) {
    p.trial = t;
    const auto r = protocol::run_trial(p);
    EXPECT_EQ(r.outcome, protocol::Outcome::censored) << r.reason;
    EXPECT_GE(r.strain_ms, 2.0);
    EXPECT_LT(r.strain_ms, 2.01);
    EXPECT_NE(r.reason.find("gamma_max"), std::string::npos);
  }
}

// fluid_height H: the fluid force is B v0 y/H, so only Sigma'/H enters the equations of motion.
// (Sigma', H) = (0.40, 8) and (0.25, 5) give the same gradient v0/H to the last bit, hence the
// same trial; the force at rest follows the H that was set.
TEST(Riverbed, OnlySigmaOverFluidHeightEntersTheMotion) {
  Params a = riverbed(10, 0.25), b = riverbed(10, 0.40);
  io::set_param(b, "fluid_height", 8.0, "test");
  EXPECT_EQ(a.riverbed_H(), 5.0);
  EXPECT_EQ(b.riverbed_H(), 8.0);
  const auto ra = protocol::run_trial(a), rb = protocol::run_trial(b);
  ASSERT_EQ(ra.outcome, protocol::Outcome::ms) << ra.reason;
  ASSERT_EQ(rb.outcome, protocol::Outcome::ms) << rb.reason;
  EXPECT_GT(ra.strain_ms, 0.0);
  EXPECT_EQ(ra.strain_ms, rb.strain_ms);
  EXPECT_EQ(ra.shear.steps, rb.shear.steps);
  // At rest: B v0 y/H with H = 8.
  protocol::Packing k;
  k.dim = 2;
  k.L = 10;
  k.pos = {2.0, 3.0};
  k.diameter = {1.0};
  auto sim = protocol::make_sim<2>(b, k, b.sigma);
  EXPECT_NEAR(sim.system().force[0][0], 5.0 * (0.40 / 5.0) * 3.0 / 8.0, 1e-15);
  // A fluid height only means something for the riverbed, and it must be positive.
  Params shear;
  io::set_param(shear, "fluid_height", 7.5, "cfg");
  try {
    io::validate(shear, "cfg");
    FAIL() << "no ConfigError";
  } catch (const io::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("key 'fluid_height' = 7.5 applies only to geometry = "
                                         "'riverbed'"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(io::set_param(b, "fluid_height", 0.0, "cfg"), io::ConfigError);
  EXPECT_THROW(io::set_param(b, "fluid_height", -1.0, "cfg"), io::ConfigError);
}

// fluid_origin y0: the fluid is at rest at y0 above the wall centres, B v0 (y - y0)/H above it
// and nothing below. It is not a relabelling of Sigma': the force changes by a constant per
// grain, so the trial differs from the default one; y0 = 0 is the default to the last bit.
TEST(Riverbed, FluidOriginShiftsTheProfilesZero) {
  Params a = riverbed(10, 0.30), b = riverbed(10, 0.30), c = riverbed(10, 0.30);
  io::set_param(b, "fluid_origin", 0.0, "test");
  io::set_param(c, "fluid_origin", 0.5, "test");
  const protocol::Packing k = two_lone_grains();
  auto sim = protocol::make_sim<2>(c, k, c.sigma);
  const double grad = (0.30 / 5.0) / 5.0;  // v0/H, v0 = Sigma'/Gamma'
  EXPECT_NEAR(sim.system().force[0][0], 5.0 * grad * (3.0 - 0.5), 1e-15);
  EXPECT_NEAR(sim.system().force[1][0], 5.0 * grad * (8.5 - 0.5), 1e-15);
  EXPECT_NEAR(sim.system().force[0][1], -1.0, 1e-15);        // gravity unchanged
  EXPECT_NEAR(sim.system().force[1][1], -1.4 * 1.4, 1e-15);  // m ~ D^2
  const auto body = dynamics::BodyForce::riverbed(0.30 / 5.0, 5.0, 0.5);
  EXPECT_EQ(body.at<2>(1.0, 5.0, Vec<2>{1.0, 0.3})[0], 0.0);  // below y0: no fluid
  EXPECT_DOUBLE_EQ(body.at<2>(1.0, 5.0, Vec<2>{1.0, 0.7})[0], 5.0 * grad * 0.2);
  const auto ra = protocol::run_trial(a), rb = protocol::run_trial(b), rc = protocol::run_trial(c);
  ASSERT_EQ(ra.outcome, protocol::Outcome::ms) << ra.reason;
  ASSERT_EQ(rc.outcome, protocol::Outcome::ms) << rc.reason;
  EXPECT_EQ(ra.strain_ms, rb.strain_ms);
  EXPECT_EQ(ra.shear.steps, rb.shear.steps);
  EXPECT_NE(ra.strain_ms, rc.strain_ms);
  // Only for the riverbed, and below the fluid height.
  Params shear;
  io::set_param(shear, "fluid_origin", 0.5, "cfg");
  EXPECT_THROW(io::validate(shear, "cfg"), io::ConfigError);
  Params high = riverbed(10, 0.30);
  io::set_param(high, "fluid_origin", 5.0, "cfg");
  try {
    io::validate(high, "cfg");
    FAIL() << "no ConfigError";
  } catch (const io::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("key 'fluid_origin' = 5 must be below 'fluid_height' = 5"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(io::set_param(b, "fluid_origin", -0.5, "cfg"), io::ConfigError);
}

TEST(Riverbed, ThreeDimensionsIsAConfigError) {
  Params p = riverbed(10, 0.1);
  p.dim = 3;
  try {
    io::validate(p, "cfg");
    FAIL() << "no ConfigError";
  } catch (const io::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("'geometry'"), std::string::npos) << e.what();
  }
  EXPECT_THROW(protocol::prepare(p), io::ConfigError);
  EXPECT_THROW(io::set_param(p, "geometry", std::string("river"), "cfg"), io::ConfigError);
}

// bottom_wall = "no_slip" (the paper's riverbed boundary). A small grain in the pocket between the
// wall disks at x = 0.5 and 1.5 under gravity and a horizontal fluid force equal to its weight:
// the rough wall can hold at most tan 30 deg = 0.58 of the weight, so the grain climbs out and
// travels; with no_slip it keeps x = 1 exactly and settles into force balance along y.
TEST(Riverbed, NoSlipWallHoldsAGrainThatSlidesOnTheRoughWall) {
  for (const std::string wall : {"rough", "no_slip"}) {
    Params p = riverbed(10, 0.5);
    io::set_param(p, "bottom_wall", wall, "test");
    const double y_pocket = std::sqrt(0.75);
    const double y0 = 0.866;                       // just touching both disks
    const double grad = 1.0 / (p.B() * y_pocket);  // B grad y = 1 = the weight, in the pocket
    System<2> sys = geometry::assemble_riverbed(p, {Vec<2>{1.0, y0}}, {1.0});
    protocol::ShearSim<2> sim(p, std::move(sys), std::nullopt,
                              dynamics::BodyForce{true, 1.0, grad});
    for (int s = 0; s < 20000; ++s) sim.step();  // t = 70, 14 relaxation times m/B
    const auto& g = sim.system();
    if (wall == "no_slip") {
      EXPECT_EQ(g.pos[0][0], 1.0);
      EXPECT_EQ(g.vel[0][0], 0.0);
      EXPECT_EQ(g.force[0][0], 0.0);
      EXPECT_EQ(sim.mean_displacement(), 0.0);
      EXPECT_NEAR(g.pos[0][1], y_pocket, 2e-3);  // overlap of order weight/K
      EXPECT_LT(sim.grain_residual(), 1e-8);     // the normal (y) balance alone
    } else {
      EXPECT_GT(sim.mean_displacement(), 2.0);
      EXPECT_GT(sim.grain_residual(), 1e-3);
    }
  }
}

// A whole no-slip bed at MS: grains touching the wall have no x velocity or x force, every grain
// is in balance to f_tol, and the wall still carries the weight (the hold is tangential only).
TEST(Riverbed, NoSlipBedAtMsHoldsItsBottomLayer) {
  Params p = riverbed(10, 0.3);
  io::set_param(p, "bottom_wall", std::string("no_slip"), "test");
  p.f_tol = 1e-6;
  const auto k = protocol::prepare(p);
  ASSERT_EQ(k.prep.outcome, protocol::Outcome::ms) << k.prep.reason;
  auto sim = protocol::make_sim<2>(p, k, p.sigma);
  const protocol::StageLimits lim{p.f_tol, p.t_max, 20.0};
  auto delta = [](const protocol::ShearSim<2>& s) { return s.mean_displacement(); };
  const auto st = protocol::run_to_ms<2>(sim, lim, delta);
  ASSERT_EQ(st.outcome, protocol::Outcome::ms) << st.reason;
  const auto& s = sim.system();
  int held = 0;
  double weight = 0.0;
  for (std::size_t i = 0; i < s.n_grains; ++i) {
    weight += s.mass[i];
    EXPECT_LE(norm(s.force[i]), p.f_tol);
    bool on_wall = false;
    for (std::size_t w = s.wall_begin; w < s.plate_begin; ++w) {
      Vec<2> d = s.pos[w] - s.pos[i];
      d[0] -= s.box.L * std::round(d[0] / s.box.L);
      on_wall = on_wall || norm(d) < 0.5 * (s.diameter[i] + s.diameter[w]);
    }
    if (on_wall) {
      ++held;
      EXPECT_EQ(s.vel[i][0], 0.0) << i;
      EXPECT_EQ(s.force[i][0], 0.0) << i;
    }
  }
  EXPECT_GE(held, 5);  // a bottom layer: L = 10 wall disks under it
  EXPECT_NEAR(wall_force(s)[1], -weight, static_cast<double>(s.n_grains) * p.f_tol);
}

TEST(Riverbed, BottomWallChoiceIsValidated) {
  // Unset, the bottom follows the geometry: the paper's no-slip boundary for the riverbed,
  // docs/protocol.md's fixed disks for simple shear; a value set wins; results record what ran.
  Params shear;
  EXPECT_EQ(shear.bottom_wall_effective(), "rough");
  EXPECT_FALSE(shear.no_slip_bottom());
  Params p = riverbed(10, 0.1);
  EXPECT_EQ(p.bottom_wall_effective(), "no_slip");
  EXPECT_TRUE(p.no_slip_bottom());
  EXPECT_EQ(io::params_to_json(p)["bottom_wall"], "no_slip");
  EXPECT_EQ(io::params_to_json(shear)["bottom_wall"], "rough");
  io::set_param(p, "bottom_wall", std::string("rough"), "cfg");
  EXPECT_FALSE(p.no_slip_bottom());
  EXPECT_EQ(io::params_to_json(p)["bottom_wall"], "rough");
  io::set_param(shear, "bottom_wall", std::string("no_slip"), "cfg");
  EXPECT_TRUE(shear.no_slip_bottom());
  try {
    io::set_param(p, "bottom_wall", std::string("sticky"), "cfg");
    FAIL() << "no ConfigError";
  } catch (const io::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("bottom_wall"), std::string::npos) << e.what();
  }
}
}  // namespace
}  // namespace ys
