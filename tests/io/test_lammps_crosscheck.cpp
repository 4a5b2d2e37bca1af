// Cross-check of our contact forces and virial against LAMMPS (label lammps). The packing (the
// MS packing of the preparation stage, and the same packing compressed by 2 % in y so that the
// per-grain net forces are large) is exported with io::write_lammps_data and run with `run 0`:
//  * pair_style granular, normal hooke with k_n = K / D_ij per type pair, no damping, no
//    tangential force: F = k_n (D_ij - r) = K (1 - r/D_ij), evaluated analytically -> per-contact
//    forces, per-atom forces and the virial must agree to 1e-10 relative.
//  * pair_style table linear with our law tabulated per D_ij: LAMMPS re-tabulates F/r on a grid
//    uniform in r^2 and interpolates linearly, which is not exact for a law linear in r; the test
//    prints the deviation reached (about 1e-11 with 2^20 points from 0.7 D_ij) and asserts 1e-10.
// Skips (GTEST_SKIP) if lmp is not on PATH.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "prepared_sim.hpp"
#include "yieldscale/contact/pair_forces.hpp"
#include "yieldscale/io/snapshot_lammps.hpp"
#include "yieldscale/measure/microstructure.hpp"
#include "yieldscale/neighbor/brute_force.hpp"

namespace ys {
namespace {

namespace fs = std::filesystem;

bool have_lmp() { return std::system("command -v lmp > /dev/null 2>&1") == 0; }

struct LmpResult {
  std::map<long, std::array<double, 3>> f;                            // id -> force
  std::map<std::pair<long, long>, std::array<double, 3>> pair_force;  // (i, j) -> force on i
  std::array<double, 6> virial{};  // W_xx, yy, zz, xy, xz, yz = P * vol
};

template <int D>
std::string type_diameters_input(const System<D>& sys, double K, bool table, const fs::path& dir) {
  // Type diameters: 1 small, 2 large, 3 wall, 4 plate (as io::write_lammps_data assigns them).
  double dmin = 1e300, dmax = 0;
  for (std::size_t i = 0; i < sys.n_grains; ++i) {
    dmin = std::min(dmin, sys.diameter[i]);
    dmax = std::max(dmax, sys.diameter[i]);
  }
  const double dt[5] = {0, dmin, dmax, 1.0, 1.0};
  std::string s;
  if (!table) {
    s += "pair_style granular\n";
    for (int a = 1; a <= 4; ++a)
      for (int b = a; b <= 4; ++b) {
        const double dij = 0.5 * (dt[a] + dt[b]);
        s += fmt::format("pair_coeff {} {} hooke {:.17g} 0.0 tangential linear_nohistory 0.0 0.0\n",
                         a, b, K / dij);
      }
    return s;
  }
  // Table with our law per distinct D_ij, R tabulation from 0.7 D_ij to D_ij.
  std::map<std::string, double> sections;
  std::string pc;
  for (int a = 1; a <= 4; ++a)
    for (int b = a; b <= 4; ++b) {
      const double dij = 0.5 * (dt[a] + dt[b]);
      const std::string name = fmt::format("RC{:.6f}", dij);
      sections[name] = dij;
      pc += fmt::format("pair_coeff {} {} {} {} {:.17g}\n", a, b, (dir / "our.table").string(),
                        name, dij);
    }
  std::ofstream t(dir / "our.table");
  t << "# F = K (1 - r/D_ij), E = K D_ij/2 (1 - r/D_ij)^2\n";
  const int n = 2001;
  for (const auto& [name, rc] : sections) {
    const double rlo = 0.7 * rc;
    t << "\n" << name << "\n" << fmt::format("N {} R {:.17g} {:.17g}\n\n", n, rlo, rc);
    for (int i = 0; i < n; ++i) {
      const double r = i == n - 1 ? rc : rlo + (rc - rlo) * i / (n - 1);
      const double x = 1.0 - r / rc;
      t << fmt::format("{} {:.17g} {:.17g} {:.17g}\n", i + 1, r, 0.5 * K * rc * x * x, K * x);
    }
  }
  return fmt::format("pair_style table linear {}\n", 1 << 20) + pc;
}

template <int D>
LmpResult run_lammps(const System<D>& sys, const dynamics::Plate<D>& plate, double K, bool table,
                     const std::string& tag) {
  const fs::path dir = fs::temp_directory_path() / ("ys_lammps_" + tag);
  fs::create_directories(dir);
  io::write_lammps_data<D>((dir / "pk.data").string(), sys, plate);
  std::ofstream in(dir / "in.check");
  in << "units lj\ndimension " << D << "\nboundary p f p\natom_style sphere\n"
     << "atom_modify map array\ncomm_modify vel yes\n"
     << "read_data " << (dir / "pk.data").string() << "\n"
     << type_diameters_input(sys, K, table, dir)
     << "neighbor 0.3 bin\nneigh_modify exclude type 3 3 exclude type 4 4 exclude type 3 4\n"
     << "compute pl all pair/local fx fy fz\ncompute pp all property/local patom1 patom2\n"
     << "dump d1 all custom 1 " << (dir / "atoms.dump").string() << " id fx fy fz\n"
     << "dump_modify d1 format float %.17g sort id\n"
     << "dump d2 all local 1 " << (dir / "pairs.dump").string()
     << " c_pp[1] c_pp[2] c_pl[1] c_pl[2] c_pl[3]\n"
     << "dump_modify d2 format float %.17g\n"
     << "compute p all pressure NULL virial\n"
     << "variable wxx equal c_p[1]*vol\nvariable wyy equal c_p[2]*vol\n"
     << "variable wzz equal c_p[3]*vol\nvariable wxy equal c_p[4]*vol\n"
     << "variable wxz equal c_p[5]*vol\nvariable wyz equal c_p[6]*vol\n"
     << "thermo_style custom step v_wxx v_wyy v_wzz v_wxy v_wxz v_wyz\n"
     << "thermo_modify format float %.17g\nrun 0\n"
     << "print \"VIRIAL $(v_wxx:%.17g) $(v_wyy:%.17g) $(v_wzz:%.17g) $(v_wxy:%.17g) "
        "$(v_wxz:%.17g) $(v_wyz:%.17g)\"\n";
  in.close();
  const std::string cmd = fmt::format("cd '{}' && lmp -echo none -screen none -log log.lammps -in in.check",
                                      dir.string());
  EXPECT_EQ(std::system(cmd.c_str()), 0) << "lmp failed; see " << (dir / "log.lammps");
  LmpResult r;
  std::ifstream log(dir / "log.lammps");
  for (std::string line; std::getline(log, line);)
    if (line.rfind("VIRIAL ", 0) == 0) {
      std::istringstream ls(line.substr(7));
      for (double& w : r.virial) ls >> w;
    }
  std::ifstream af(dir / "atoms.dump");
  std::string line;
  while (std::getline(af, line) && line.rfind("ITEM: ATOMS", 0) != 0) {
  }
  for (long id; af >> id;) {
    std::array<double, 3> f{};
    af >> f[0] >> f[1] >> f[2];
    r.f[id] = f;
  }
  std::ifstream pf(dir / "pairs.dump");
  while (std::getline(pf, line) && line.rfind("ITEM: ENTRIES", 0) != 0) {
  }
  for (double a, b; pf >> a >> b;) {
    std::array<double, 3> f{};
    pf >> f[0] >> f[1] >> f[2];
    r.pair_force[{static_cast<long>(a), static_cast<long>(b)}] = f;
  }
  return r;
}

template <int D>
void compare(const System<D>& sys0, const dynamics::Plate<D>& plate, double K, bool table,
             const std::string& tag, double tol) {
  System<D> sys = sys0;
  neighbor::NeighborList<D> nl;
  neighbor::build_brute_force(sys, 1.5, nl);
  contact::compute_contact_forces(sys, nl, contact::LinearSpring{K});  // the engine's kernel
  const auto c = measure::find_contacts(sys, K);
  const auto m = measure::compute_microstructure(sys, plate.x[1], K);
  const LmpResult r = run_lammps(sys, plate, K, table, tag);
  ASSERT_EQ(r.f.size(), sys.size());
  // Per contact (LAMMPS reports the force on patom1).
  double fscale = 0.0;
  std::size_t n_c = 0;
  for (const auto* set : {&c.grain, &c.wall, &c.plate})
    for (const auto& q : *set) fscale = std::max(fscale, norm(q.f)), ++n_c;
  ASSERT_EQ(r.pair_force.size(), n_c) << "LAMMPS pairs within the cutoff";
  double dpair = 0.0;
  for (const auto* set : {&c.grain, &c.wall, &c.plate})
    for (const auto& q : *set) {
      const long i = q.i + 1, j = q.j + 1;
      auto it = r.pair_force.find({i, j});
      double s = -1.0;  // force on i = -f (f is on j)
      if (it == r.pair_force.end()) {
        it = r.pair_force.find({j, i});
        s = 1.0;
      }
      ASSERT_NE(it, r.pair_force.end()) << "pair " << i << " " << j;
      for (int a = 0; a < D; ++a) dpair = std::max(dpair, std::abs(it->second[a] - s * q.f[a]));
    }
  // Per atom (grains and boundary particles).
  double datom = 0.0, fatom = 0.0;
  for (std::size_t i = 0; i < sys.size(); ++i)
    for (int a = 0; a < D; ++a) {
      datom = std::max(datom, std::abs(r.f.at(static_cast<long>(i) + 1)[a] - sys.force[i][a]));
      fatom = std::max(fatom, std::abs(sys.force[i][a]));
    }
  // Virial: LAMMPS W_ab = P_ab * vol = sum_pairs r_a f_b = V sigma_all_ab.
  const int idx[6][2] = {{0, 0}, {1, 1}, {2, 2}, {0, 1}, {0, 2}, {1, 2}};
  double dvir = 0.0, wscale = 0.0;
  for (int k = 0; k < 6; ++k) {
    const int a = idx[k][0], b = idx[k][1];
    if (a >= D || b >= D) continue;
    const double ours = m.V * m.sigma_all[a][b];
    dvir = std::max(dvir, std::abs(r.virial[k] - ours));
    wscale = std::max(wscale, std::abs(ours));
  }
  std::printf("[ %s ] contacts %zu  max|dF_pair|/Fmax %.3e  max|dF_atom|/Fmax %.3e (max atom "
              "force %.3e)  max|dW|/Wmax %.3e\n",
              tag.c_str(), n_c, dpair / fscale, datom / fscale, fatom, dvir / wscale);
  EXPECT_LT(dpair / fscale, tol);
  EXPECT_LT(datom / fscale, tol);
  EXPECT_LT(dvir / wscale, tol);
}

template <int D>
void crosscheck(int L, bool table, double tol) {
  if (!have_lmp()) GTEST_SKIP() << "lmp (LAMMPS) is not on PATH";
  const Params p = testing_ms::small_params(D, L);
  const auto pr = testing_ms::prepare_sim<D>(p);
  ASSERT_EQ(pr.st.outcome, protocol::Outcome::ms);
  const std::string kind = table ? "table" : "granular";
  compare<D>(pr.sim->system(), pr.sim->plate(), p.K(), table,
             fmt::format("{}d_L{}_ms_{}", D, L, kind), tol);
  // Compressed by 2 % in y (grains and plate): large net forces per grain.
  System<D> s = pr.sim->system();
  dynamics::Plate<D> plate = pr.sim->plate();
  for (auto& x : s.pos) x[1] *= 0.98;
  plate.x[1] *= 0.98;
  compare<D>(s, plate, p.K(), table, fmt::format("{}d_L{}_compressed_{}", D, L, kind), tol);
}

TEST(Lammps, Granular2D) { crosscheck<2>(6, false, 1e-10); }
TEST(Lammps, Granular3D) { crosscheck<3>(4, false, 1e-10); }
// Tabulated: LAMMPS interpolates F/r linearly in r^2 (2^20 points from 0.7 D_ij): reaches ~1e-11.
TEST(Lammps, Table2D) { crosscheck<2>(6, true, 1e-10); }
TEST(Lammps, Table3D) { crosscheck<3>(4, true, 1e-10); }

}  // namespace
}  // namespace ys
