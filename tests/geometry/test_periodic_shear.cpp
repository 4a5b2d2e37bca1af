// Wall-free simple shear (geometry periodic_shear, docs/protocol.md "Wall-free simple shear"):
//  - the cell list finds exactly the brute-force pairs in Lees-Edwards boxes of any tilt;
//  - at MS the grains' virial stress equals the applied (tau, p) within the bound the MS
//    tolerance allows (2D and 3D);
//  - at tau = 0 the tilt stays put (a compressed packing relaxes without shearing);
//  - without drag the cell and grains conserve the extended energy (enthalpy)
//    E = K_grains + K_cell + U - tau A tilt + p A H, its error second order in dt;
//  - a stage resumes bitwise from a checkpoint.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <tuple>

#include "yieldscale/contact/pair_forces.hpp"
#include "yieldscale/core/rng.hpp"
#include "yieldscale/geometry/periodic_shear.hpp"
#include "yieldscale/io/key_table.hpp"
#include "yieldscale/measure/microstructure.hpp"
#include "yieldscale/neighbor/brute_force.hpp"
#include "yieldscale/neighbor/cell_list.hpp"
#include "yieldscale/protocol/trial.hpp"

namespace ys {
namespace {

double num(const nlohmann::json& j, const char* key) { return j.at(key).get<double>(); }

Params periodic_params(int dim, int L, double sigma) {
  Params p;
  p.geometry = "periodic_shear";
  p.dim = dim;
  p.L = L;
  p.sigma = sigma;
  p.seed = 7;
  return p;
}

// Pairs of a list as (i, j, image code), order-free.
template <int D>
std::set<std::tuple<std::uint32_t, std::uint32_t, int>> pair_set(
    const neighbor::NeighborList<D>& nl, std::size_t n) {
  std::set<std::tuple<std::uint32_t, std::uint32_t, int>> s;
  for (std::size_t i = 0; i < n; ++i)
    for (std::uint32_t k = nl.offset[i]; k < nl.offset[i + 1]; ++k)
      s.insert({static_cast<std::uint32_t>(i), nl.j[k], nl.image[k]});
  return s;
}

template <int D>
void cell_list_matches_brute_force(int L, double H, double cutoff) {
  Rng rng(11 + D);
  for (double tilt : {0.0, 0.37, -1.9, 0.5 * L, -0.5 * L, 2.3}) {
    System<D> sys;
    sys.box.L = L;
    sys.box.sheared = true;
    sys.box.H = H;
    sys.box.tilt_x = tilt;
    if constexpr (D == 3) sys.box.tilt_z = -0.6 * tilt;
    sys.box.fold_tilt();
    for (int i = 0; i < 40 * L; ++i) {
      Vec<D> x{};
      for (int a = 0; a < D; ++a) x[a] = rng.uniform(0.0, sys.box.length(a));
      sys.add(x, 1.0, 1.0, 1.0, Kind::grain);
    }
    sys.n_grains = sys.size();
    sys.wall_begin = sys.plate_begin = sys.size();
    neighbor::NeighborList<D> a, b;
    neighbor::CellList<D> cl;
    cl.build(sys, cutoff, a);
    neighbor::build_brute_force(sys, cutoff, b);
    const auto sa = pair_set(a, sys.size()), sb = pair_set(b, sys.size());
    EXPECT_EQ(sa.size(), a.n_pairs()) << "a pair listed twice, tilt " << tilt;
    EXPECT_EQ(sa, sb) << D << "D L " << L << " tilt " << tilt;
    // Some pairs do cross the tilted y boundary.
    long crossing = 0;
    for (std::size_t k = 0; k < a.n_pairs(); ++k)
      crossing += neighbor::NeighborList<D>::y_offset(a.image[k]) != 0;
    EXPECT_GT(crossing, 0);
  }
}

TEST(PeriodicShear, CellListMatchesBruteForce2D) {
  cell_list_matches_brute_force<2>(7, 9.3, 1.55);
  cell_list_matches_brute_force<2>(12, 16.1, 2.9);  // few cells per axis
}
TEST(PeriodicShear, CellListMatchesBruteForce3D) {
  cell_list_matches_brute_force<3>(4, 4.6, 1.35);
  cell_list_matches_brute_force<3>(6, 7.2, 1.9);
}

// Box::wrap of a sheared box: a grain below the cell comes back one period up, moved by the tilt;
// a y that only rounds below 0 is left alone (no tilt shift), and the velocity remap counts the
// same periods (y_periods).
TEST(PeriodicShear, WrapMovesByTheTiltAndOnlyThen) {
  Box<2> b;
  b.L = 8;
  b.sheared = true;
  b.H = 10.0;
  b.tilt_x = 3.0;
  Vec<2> p{5.0, -1e-3};
  EXPECT_EQ(b.y_periods(p[1]), -1.0);
  b.wrap(p);
  EXPECT_DOUBLE_EQ(p[1], 10.0 - 1e-3);
  EXPECT_DOUBLE_EQ(p[0], 8.0 - 8.0);  // 5 + 3 = 8, wrapped into [0, 8)
  Vec<2> q{5.0, -1e-17};
  EXPECT_EQ(b.y_periods(q[1]), 0.0);
  b.wrap(q);
  EXPECT_EQ(q[0], 5.0);
  EXPECT_EQ(q[1], -1e-17);
  Vec<2> r{1.0, 23.0};  // two periods up: x - 2 tilt
  EXPECT_EQ(b.y_periods(r[1]), 2.0);
  b.wrap(r);
  EXPECT_DOUBLE_EQ(r[1], 3.0);
  EXPECT_DOUBLE_EQ(r[0], 1.0 - 6.0 + 8.0);
}

// The MS packing's virial against the applied load: sigma_yy = p = 1 and -sigma_xy = tau. With
// every grain force below f_tol the virial differs from the force across the boundary (the
// cell's, itself within f_tol of the load per area) by at most sum_i |x_i| |F_i| / V.
template <int D>
void virial_equals_load(int L, double sigma) {
  Params p = periodic_params(D, L, sigma);
  p.f_tol = 1e-6;
  const protocol::Packing k = protocol::prepare(p);
  ASSERT_EQ(k.prep.outcome, protocol::Outcome::ms) << k.prep.reason;
  const protocol::TrialResult r = protocol::shear(p, k);
  ASSERT_EQ(r.outcome, protocol::Outcome::ms) << r.reason;
  // The typed records as the trial JSON writes them.
  const nlohmann::json micro_initial =
      r.micro_initial ? measure::to_json(*r.micro_initial) : nlohmann::json::object();
  const nlohmann::json micro_final =
      r.micro_final ? measure::to_json(*r.micro_final) : nlohmann::json::object();
  for (const auto* m : {&micro_initial, &micro_final}) {
    const double load = m == &micro_initial ? 0.0 : sigma;
    const double H = num(*m, "H");
    const double extent = std::max<double>(L, H);
    const double bound =
        p.f_tol * (1.0 + static_cast<double>(p.n_grains()) * extent / (p.boundary_area() * H));
    const double syy = num(*m, "sigma_yy"), sxy = num(*m, "sigma_xy");
    std::printf(
        "[ %dD L %d Sigma %g ] sigma_yy - 1 = %.2e, -sigma_xy - tau = %.2e (bound %.2e), "
        "phi %.4f, Z %.3f\n",
        D, L, load, syy - 1.0, -sxy - load, bound, num(*m, "phi_ms"), num(*m, "Z"));
    EXPECT_LT(std::abs(syy - 1.0), bound);
    EXPECT_LT(std::abs(-sxy - load), bound);
    if constexpr (D == 3) EXPECT_LT(std::abs(num(*m, "sigma_yz")), bound);
  }
  EXPECT_GT(r.strain_ms, 0.0);
}

TEST(PeriodicShear, VirialEqualsLoadAtMS2D) { virial_equals_load<2>(10, 0.1); }
TEST(PeriodicShear, VirialEqualsLoadAtMS3D) { virial_equals_load<3>(5, 0.1); }

// The stored packing's sim and the extended energy of its state.
template <int D>
double enthalpy(const protocol::ShearSim<D>& sim, double tau) {
  System<D> s = sim.system();
  const auto st = contact::compute_contact_forces<true>(s, sim.verlet().list(), sim.law());
  double ke = 0.0;
  for (std::size_t i = 0; i < s.n_grains; ++i) ke += 0.5 * s.mass[i] * norm2(s.vel[i]);
  const auto& c = *sim.plate();
  ke += 0.5 * c.mass * norm2(c.v);
  // Less the kinetic energy the Lees-Edwards velocity remaps added (a grain crossing the y
  // boundary becomes its image, v -> v -+ V): between remaps the dynamics is Hamiltonian.
  return ke + st.energy - tau * c.area * c.x[0] + 1.0 * c.area * c.x[1] - sim.remap_work();
}

// Undamped (grain and cell drag zero) from the MS packing under tau = Sigma: the cell starts to
// tilt, the energy moves between U, the load's work and the kinetic terms; E stays constant to
// O(dt^2). Returns max |E(t) - E(0)| over n steps of size dt_frac, relative to the kinetic
// energy reached.
template <int D>
std::pair<double, double> energy_drift(const Params& p0, const protocol::Packing& k, double dt_frac,
                                       long n) {
  Params p = p0;
  p.dt_frac = dt_frac;
  geometry::Built<D> b = protocol::build_packing<D>(p, k, p.sigma);
  for (auto& d : b.system.drag) d = 0.0;
  b.plate->drag = 0.0;
  protocol::ShearSim<D> sim(p, std::move(b));
  const double e0 = enthalpy(sim, p.sigma);
  double worst = 0.0, ke_max = 0.0;
  for (long t = 0; t < n; ++t) {
    sim.step();
    if (t % 10 != 9) continue;
    worst = std::max(worst, std::abs(enthalpy(sim, p.sigma) - e0));
    double ke = 0.0;
    for (std::size_t i = 0; i < sim.system().n_grains; ++i)
      ke += 0.5 * sim.system().mass[i] * norm2(sim.system().vel[i]);
    ke_max = std::max(ke_max, ke);
  }
  std::printf("  dt_frac %g: %ld remaps\n", dt_frac, sim.n_remaps());
  return {worst / ke_max, ke_max};
}

template <int D>
void conserves_enthalpy(int L) {
  Params p = periodic_params(D, L, 0.3);
  const protocol::Packing k = protocol::prepare(p);
  ASSERT_EQ(k.prep.outcome, protocol::Outcome::ms);
  // The same physical time at three steps. Contacts opening and closing make the error noisy
  // (the walled geometry's plate shows the same: a factor 7-20 over the three steps), so the
  // test asks for more than first order overall (16 expected, 4 for first order) and a small
  // error at the coarsest step; a wrong cell force or a missed crossing pair gives an error that
  // does not shrink with dt.
  const long n = 2000;
  const auto [e1, ke1] = energy_drift<D>(p, k, 0.05, n);
  const auto [e2, ke2] = energy_drift<D>(p, k, 0.025, 2 * n);
  const auto [e3, ke3] = energy_drift<D>(p, k, 0.0125, 4 * n);
  std::printf(
      "[ %dD L %d ] max |dE| / K_max: %.3e, %.3e, %.3e at dt_frac 0.05, 0.025, 0.0125 "
      "(ratios %.2f, %.2f; K_max %.3g)\n",
      D, L, e1, e2, e3, e1 / e2, e2 / e3, ke1);
  EXPECT_GT(ke1, 0.1);  // the load did work: the test is not of a system at rest
  EXPECT_LT(e1, 2e-3);
  EXPECT_LT(e3, 2e-4);
  EXPECT_GT(e1 / e3, 5.0);
}

TEST(PeriodicShear, UndampedCellConservesEnthalpy2D) { conserves_enthalpy<2>(8); }
TEST(PeriodicShear, UndampedCellConservesEnthalpy3D) { conserves_enthalpy<3>(4); }

// tau = 0: the MS packing compressed by 0.1 % (grains and cell height) relaxes back under p alone
// without shearing; at Sigma = 0.1 the same packing flows to a new MS state.
template <int D>
void tilt_stays_at_zero_load(int L) {
  Params p = periodic_params(D, L, 0.0);
  const protocol::Packing k = protocol::prepare(p);
  ASSERT_EQ(k.prep.outcome, protocol::Outcome::ms);
  protocol::Packing c = k;
  for (std::size_t i = 0; i < c.n_grains(); ++i) c.pos[i * D + 1] *= 0.999;
  c.plate_y *= 0.999;
  const protocol::TrialResult r0 = protocol::shear(p, c);
  ASSERT_EQ(r0.outcome, protocol::Outcome::ms) << r0.reason;
  p.sigma = 0.1;
  const protocol::TrialResult r1 = protocol::shear(p, k);
  ASSERT_EQ(r1.outcome, protocol::Outcome::ms) << r1.reason;
  std::printf(
      "[ %dD L %d ] compressed 0.1 %%, tau = 0: gamma %.2e (height back %.4f -> %.4f); "
      "Sigma = 0.1: gamma %.2e\n",
      D, L, r0.strain_ms, c.plate_y, r0.y_final, r1.strain_ms);
  EXPECT_GT(r0.y_final, c.plate_y);         // it did relax: the height came back
  EXPECT_LT(std::abs(r0.strain_ms), 1e-3);  // without tilting
  EXPECT_GT(r1.strain_ms, 10.0 * std::abs(r0.strain_ms));
}

TEST(PeriodicShear, TiltStaysPutAtZeroLoad2D) { tilt_stays_at_zero_load<2>(10); }
TEST(PeriodicShear, TiltStaysPutAtZeroLoad3D) { tilt_stays_at_zero_load<3>(5); }

// A shear stage checkpointed mid-way resumes to bitwise the same result.
TEST(PeriodicShear, CheckpointResumesBitwise) {
  Params p = periodic_params(2, 8, 0.2);
  const protocol::Packing k = protocol::prepare(p);
  ASSERT_EQ(k.prep.outcome, protocol::Outcome::ms);
  protocol::ShearSim<2> a = protocol::make_sim<2>(p, k, p.sigma);
  for (int t = 0; t < 3000; ++t) a.step();
  const protocol::Checkpoint cp =
      protocol::decode_checkpoint(protocol::encode_checkpoint(a.save()));
  protocol::ShearSim<2> b = protocol::make_sim<2>(p, k, p.sigma);
  b.restore(cp);
  for (int t = 0; t < 3000; ++t) {
    a.step();
    b.step();
  }
  ASSERT_EQ(a.system().size(), b.system().size());
  for (std::size_t i = 0; i < a.system().size(); ++i)
    for (int d = 0; d < 2; ++d) {
      ASSERT_EQ(a.system().pos[i][d], b.system().pos[i][d]) << "particle " << i;
      ASSERT_EQ(a.system().vel[i][d], b.system().vel[i][d]) << "particle " << i;
    }
  EXPECT_EQ(a.plate()->x[0], b.plate()->x[0]);
  EXPECT_EQ(a.plate()->x[1], b.plate()->x[1]);
  EXPECT_NE(a.plate()->x[0], k.plate_x);  // the cell did move
}

// Keys: the geometry refuses a box too small for its images and a no-slip wall it lacks.
TEST(PeriodicShear, RefusesWhatItCannotBe) {
  Params p = periodic_params(2, 3, 0.1);
  EXPECT_THROW(io::validate(p, "test"), io::ConfigError);
  p = periodic_params(2, 10, 0.1);
  p.bottom_wall = "no_slip";
  EXPECT_THROW(io::validate(p, "test"), io::ConfigError);
  p.bottom_wall = "";
  EXPECT_NO_THROW(io::validate(p, "test"));
}

}  // namespace
}  // namespace ys
