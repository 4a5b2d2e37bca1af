// Hand-built packings with analytic microstructure: square and triangular lattices of equal disks
// and a simple cubic lattice, spacing a < D = 1, periodic in every direction (y periodic through
// find_contacts' y_period, no wall or plate). Each bond carries F = K (1 - a/D).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "yieldscale/measure/microstructure.hpp"
#include "yieldscale/measure/packing_fraction.hpp"

namespace ys {
namespace {

constexpr double K = 1000.0;
constexpr double a = 0.95;
constexpr double F = K * (1.0 - a / 1.0);  // 50

template <int D>
void finish(System<D>& s) {
  s.n_grains = s.size();
  s.wall_begin = s.plate_begin = s.size();
}

System<2> square(int n) {
  System<2> s;
  s.box.L = n * a;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      s.add(Vec<2>{{(i + 0.5) * a, (j + 0.5) * a}}, 1.0, 1, 1, Kind::grain);
  finish(s);
  return s;
}

TEST(Lattice, SquareStressFabricZPhi) {
  const int n = 6;
  const System<2> s = square(n);
  const double H = n * a;
  const auto m = measure::compute_microstructure(s, H, K, H);
  EXPECT_EQ(m.n_contacts_grain, static_cast<std::size_t>(2 * n * n));
  EXPECT_EQ(m.n_contacts_wall + m.n_contacts_plate, 0u);
  // sigma_xx = (1/V) n^2 a F = F/a, isotropic, compressive positive.
  EXPECT_NEAR(m.sigma[0][0], F / a, 1e-11);
  EXPECT_NEAR(m.sigma[1][1], F / a, 1e-11);
  EXPECT_NEAR(m.sigma[0][1], 0.0, 1e-11);
  EXPECT_NEAR(m.sigma[1][0], 0.0, 1e-11);
  // R = (2/N) sum n n: R_xx = R_yy = 2, trace = 4 = contacts per grain.
  EXPECT_NEAR(m.R[0][0], 2.0, 1e-14);
  EXPECT_NEAR(m.R[1][1], 2.0, 1e-14);
  EXPECT_NEAR(m.R[0][1], 0.0, 1e-14);
  EXPECT_NEAR(measure::trace<2>(m.R), 4.0, 1e-14);
  EXPECT_EQ(m.rattlers.n_rattlers, 0u);
  EXPECT_DOUBLE_EQ(m.rattlers.Z, 4.0);
  EXPECT_NEAR(m.phi_ms, std::numbers::pi / (4 * a * a), 1e-14);
  const auto j = measure::to_json(m);
  EXPECT_NEAR(j["lambda_x"].get<double>(), 0.0, 1e-12);
  EXPECT_NEAR(j["rho_x"].get<double>(), 0.0, 1e-12);
  EXPECT_NEAR(j["Sigma_i"].get<double>(), 0.0, 1e-12);
  EXPECT_NEAR(j["z_grain_all"].get<double>(), 4.0, 1e-14);
}

TEST(Lattice, TriangularIsotropic) {
  const int n = 6, rows = 8;  // even rows so the lattice is periodic in y
  const double h = a * std::sqrt(3.0) / 2.0;
  System<2> s;
  s.box.L = n * a;
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < n; ++i)
      s.add(Vec<2>{{(i + 0.5 * (j % 2) + 0.25) * a, (j + 0.5) * h}}, 1.0, 1, 1, Kind::grain);
  finish(s);
  const double H = rows * h;
  const auto m = measure::compute_microstructure(s, H, K, H);
  const double N = n * rows;
  EXPECT_EQ(m.n_contacts_grain, static_cast<std::size_t>(3 * N));
  // Three bonds per grain at 0, 60, 120 degrees: sum n n = (3/2) I per grain.
  // sigma = (N/V) a F (3/2) I = sqrt(3) F / a I;  R = 3 I.
  EXPECT_NEAR(m.sigma[0][0], std::sqrt(3.0) * F / a, 1e-10);
  EXPECT_NEAR(m.sigma[1][1], std::sqrt(3.0) * F / a, 1e-10);
  EXPECT_NEAR(m.sigma[0][1], 0.0, 1e-10);
  EXPECT_NEAR(m.R[0][0], 3.0, 1e-12);
  EXPECT_NEAR(m.R[1][1], 3.0, 1e-12);
  EXPECT_NEAR(m.R[0][1], 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(m.rattlers.Z, 6.0);
  EXPECT_NEAR(m.phi_ms, std::numbers::pi / (2.0 * std::sqrt(3.0) * a * a), 1e-12);
}

TEST(Lattice, SimpleCubic3D) {
  const int n = 4;
  System<3> s;
  s.box.L = n * a;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k)
        s.add(Vec<3>{{(i + 0.5) * a, (j + 0.5) * a, (k + 0.5) * a}}, 1.0, 1, 1, Kind::grain);
  finish(s);
  const double H = n * a;
  const auto m = measure::compute_microstructure(s, H, K, H);
  EXPECT_EQ(m.n_contacts_grain, static_cast<std::size_t>(3 * n * n * n));
  // sigma = (1/V) N a F I = F / a^2 I  (V = N a^3).
  for (int x = 0; x < 3; ++x)
    for (int y = 0; y < 3; ++y) {
      EXPECT_NEAR(m.sigma[x][y], x == y ? F / (a * a) : 0.0, 1e-10);
      EXPECT_NEAR(m.R[x][y], x == y ? 2.0 : 0.0, 1e-13);
    }
  EXPECT_DOUBLE_EQ(m.rattlers.Z, 6.0);
  EXPECT_NEAR(m.phi_ms, std::numbers::pi / (6.0 * a * a * a), 1e-13);
  const auto j = measure::to_json(m);
  for (const char* key : {"lambda_x", "lambda_z", "rho_x", "rho_z", "sigma_xy_over_yy",
                          "R_xy_over_yy", "sigma_xz", "sigma_yz", "R_xz", "R_yz"})
    EXPECT_NEAR(j[key].get<double>(), 0.0, 1e-12) << key;
}

// A rectangular lattice stretched in y (a_x < 1 < a_y): only x bonds. Anisotropic answer:
// sigma_xx = F_x / a_y, sigma_yy = 0 (ratios NaN -> null in JSON), R_xx = 2.
TEST(Lattice, RectangularOnlyXBonds) {
  const int n = 5;
  const double ay = 1.2;
  System<2> s;
  s.box.L = n * a;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      s.add(Vec<2>{{(i + 0.5) * a, (j + 0.5) * ay}}, 1.0, 1, 1, Kind::grain);
  finish(s);
  const auto m = measure::compute_microstructure(s, n * ay, K, n * ay);
  EXPECT_NEAR(m.sigma[0][0], F / ay, 1e-11);
  EXPECT_EQ(m.sigma[1][1], 0.0);
  EXPECT_NEAR(m.R[0][0], 2.0, 1e-14);
  EXPECT_EQ(m.R[1][1], 0.0);
  // Two contacts per grain < d + 1 = 3: every grain is a rattler.
  EXPECT_EQ(m.rattlers.n_rattlers, static_cast<std::size_t>(n * n));
  EXPECT_EQ(m.rattlers.Z, 0.0);
}

// Sign convention: a sheared pair with contact normal along (1, -1) (the compression axis of
// simple shear with the plate pushed along +x) gives sigma_xy < 0, i.e. sigma_xy = -tau.
TEST(Sign, CompressionAxisGivesNegativeShearStress) {
  System<2> s;
  s.box.L = 10.0;
  const double c = 0.9 / std::sqrt(2.0);
  s.add(Vec<2>{{5.0, 5.0}}, 1.0, 1, 1, Kind::grain);
  s.add(Vec<2>{{5.0 + c, 5.0 - c}}, 1.0, 1, 1, Kind::grain);
  finish(s);
  const auto m = measure::compute_microstructure(s, 10.0, K, 0.0);
  ASSERT_EQ(m.n_contacts_grain, 1u);
  const double f = K * (1.0 - 0.9);
  EXPECT_NEAR(m.sigma[0][0], 0.9 * f / 2.0 / 100.0, 1e-14);  // r_x f_x / V = (0.9 f / 2) / V
  EXPECT_NEAR(m.sigma[1][1], 0.9 * f / 2.0 / 100.0, 1e-14);
  EXPECT_NEAR(m.sigma[0][1], -0.9 * f / 2.0 / 100.0, 1e-14);
  EXPECT_LT(m.R[0][1], 0.0);
}

TEST(Rattlers, IterativeRemovalOnBareGraph) {
  // 2D (threshold 3). A: A-B + 1 wall contact = 2 -> rattler. B: B-A, B-C, B-D = 3, and 2 once
  // A is gone -> rattler. C, D: C-B, C-D + wall + plate = 4 -> 3 after B: stay.
  enum { A, B, C, Dg };
  const std::vector<std::pair<std::uint32_t, std::uint32_t>> gg{{A, B}, {B, C}, {B, Dg}, {C, Dg}};
  const std::vector<int> boundary{1, 0, 2, 2};
  const auto r = measure::find_rattlers(4, gg, boundary, 3);
  EXPECT_EQ(r.n_rattlers, 2u);
  EXPECT_EQ(r.rattler, (std::vector<std::uint8_t>{1, 1, 0, 0}));
  EXPECT_EQ(r.n_contacts_backbone, 1u);
  EXPECT_DOUBLE_EQ(r.Z, 1.0);                // 2 * 1 / 2
  EXPECT_DOUBLE_EQ(r.Z_with_boundary, 3.0);  // (2 + 4) / 2
  // Without the iteration B would stay: a one-pass count would give 1 rattler.
}

// The same chain geometrically: a square lattice (no rattlers) plus a tiny grain in a hole
// (no contacts) and a grain touching only one lattice grain.
TEST(Rattlers, GeometricOnLattice) {
  const int n = 6;
  System<2> s = square(n);
  s.add(Vec<2>{{2.0 * a, 2.0 * a}}, 0.2, 1, 1, Kind::grain);  // hole centre: no contact
  s.n_grains = s.size();
  s.wall_begin = s.plate_begin = s.size();
  const double H = n * a;
  const auto m = measure::compute_microstructure(s, H, K, H);
  EXPECT_EQ(m.rattlers.n_rattlers, 1u);
  EXPECT_DOUBLE_EQ(m.rattlers.Z, 4.0);
  // trace R counts every grain-grain contact per grain, rattlers included.
  EXPECT_NEAR(measure::trace<2>(m.R), 2.0 * 2 * n * n / (n * n + 1.0), 1e-13);
}

// trace R = 2 n_contacts_grain / N_g on a random (overlapping) configuration.
TEST(Fabric, TraceIsContactsPerGrain) {
  System<3> s;
  s.box.L = 5.0;
  std::uint64_t st = 12345;
  auto u = [&]() {
    st = st * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(st >> 11) / 9007199254740992.0;
  };
  for (int i = 0; i < 150; ++i)
    s.add(Vec<3>{{5 * u(), 5 * u(), 5 * u()}}, u() < 0.5 ? 1.0 : 1.2, 1, 1, Kind::grain);
  finish(s);
  const auto m = measure::compute_microstructure(s, 5.0, K, 0.0);
  ASSERT_GT(m.n_contacts_grain, 50u);
  EXPECT_NEAR(measure::trace<3>(m.R), 2.0 * static_cast<double>(m.n_contacts_grain) / 150.0, 1e-12);
  // And the y-periodic brute-force path agrees with the cell-list path when nothing wraps in y.
  const auto big = measure::compute_microstructure(s, 5.0, K, 1000.0);
  EXPECT_EQ(big.n_contacts_grain, m.n_contacts_grain);
  for (int x = 0; x < 3; ++x)
    for (int y = 0; y < 3; ++y) EXPECT_NEAR(big.sigma[x][y], m.sigma[x][y], 1e-12);
}

}  // namespace
}  // namespace ys
