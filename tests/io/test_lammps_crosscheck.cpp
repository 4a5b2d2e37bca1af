// Cross-check of the engine against LAMMPS (label lammps). Skips (GTEST_SKIP) if lmp is not on
// PATH. The packing (the MS packing of the preparation stage, and the same packing compressed by
// 2 % in y so that the per-grain net forces are large) is exported with snapshot::write_lammps_data.
//  * Forces, `run 0`: the per-atom forces compared are the engine kernel's (the ShearSim the
//    packing is loaded into evaluates them with contact/pair_kernel.hpp, passes A and B, as in a
//    trial), at every vector width this CPU runs and with both pass-A paths (fused, batched:
//    ShearSim::set_simd, set_pass_a, forces recomputed through save/restore), each compared with
//    LAMMPS; per-contact forces and the virial are the measurement room's (measure::
//    find_contacts, compute_microstructure). The masses LAMMPS assigns from the data file
//    (atom_style sphere density) must equal the engine's.
//    - pair_style granular, normal hooke with k_n = K / D_ij per type pair, no damping, no
//      tangential force: F = k_n (D_ij - r) = K (1 - r/D_ij), evaluated analytically -> must
//      agree to 1e-10 relative.
//    - pair_style table linear with our law tabulated per D_ij: LAMMPS re-tabulates F/r on a grid
//      uniform in r^2 and interpolates linearly, which is not exact for a law linear in r; the
//      test prints the deviation reached (about 1e-11 with 2^20 points from 0.7 D_ij) and asserts
//      1e-10.
//  * Trajectory: the compressed packing under a shear load Sigma = 0.3 (above yield) is run
//    kTrajSteps steps by the engine (ShearSim::step) and by LAMMPS from our data file with the
//    same dt and drag (fix nve + fix viscous per type on the grains; the plate a fix rigid single
//    body without rotation, with fix viscous and fix addforce for its drag and load). LAMMPS's
//    fix viscous is explicit in both half kicks where ours is implicit in the second, a
//    difference of O(dt B/m) relative in the velocities: positions (grains and plate) must agree
//    to kTrajTol = 1.5e-2 times the largest displacement of the run (the test prints what it
//    reached: about 5e-3 for the grains).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "prepared_sim.hpp"
#include "yieldscale/contact/pair_forces.hpp"
#include "yieldscale/contact/spring_law_batch.hpp"
#include "yieldscale/measure/microstructure.hpp"
#include "yieldscale/protocol/shear_sim.hpp"
#include "yieldscale/protocol/trial.hpp"
#include "yieldscale/snapshot/lammps_data.hpp"

namespace ys {
namespace {

namespace fs = std::filesystem;

bool have_lmp() { return std::system("command -v lmp > /dev/null 2>&1") == 0; }

struct LmpResult {
  std::map<long, std::array<double, 3>> f;                            // id -> force
  std::map<long, double> mass;                                        // id -> mass
  std::map<std::pair<long, long>, std::array<double, 3>> pair_force;  // (i, j) -> force on i
  std::array<double, 6> virial{};  // W_xx, yy, zz, xy, xz, yz = P * vol
};

// LAMMPS type of particle i (1 small, 2 large, 3 wall, 4 plate), as snapshot::write_lammps_data
// assigns them.
template <int D>
int lammps_type(const System<D>& sys, std::size_t i) {
  double dmin = 1e300;
  for (std::size_t k = 0; k < sys.n_grains; ++k) dmin = std::min(dmin, sys.diameter[k]);
  return sys.kind[i] == Kind::wall    ? 3
         : sys.kind[i] == Kind::plate ? 4
         : sys.diameter[i] > dmin     ? 2
                                      : 1;
}

// Per type: the diameter of its particles, read from the System (asserted unique per type).
template <int D>
std::array<double, 5> type_diameters(const System<D>& sys) {
  std::array<double, 5> dt{};
  for (std::size_t i = 0; i < sys.size(); ++i) {
    const int t = lammps_type(sys, i);
    if (dt[t] == 0.0) dt[t] = sys.diameter[i];
    EXPECT_EQ(dt[t], sys.diameter[i]) << "type " << t << " holds two diameters";
  }
  for (int t = 1; t <= 4; ++t)
    if (dt[t] == 0.0) dt[t] = dt[1];  // an absent type (e.g. monodisperse): any valid diameter
  return dt;
}

template <int D>
std::string type_diameters_input(const System<D>& sys, double K, bool table, const fs::path& dir) {
  const std::array<double, 5> dt = type_diameters(sys);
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
  snapshot::write_lammps_data<D>((dir / "pk.data").string(), sys, plate);
  std::ofstream in(dir / "in.check");
  // A wall-free cell (periodic_shear) is a triclinic box periodic in y too, its y edge tilted.
  in << "units lj\ndimension " << D << "\nboundary p " << (sys.box.sheared ? "p" : "f")
     << " p\natom_style sphere\n"
     << "atom_modify map array\ncomm_modify vel yes\n"
     << "read_data " << (dir / "pk.data").string() << "\n"
     << type_diameters_input(sys, K, table, dir)
     << "neighbor 0.3 bin\nneigh_modify exclude type 3 3 exclude type 4 4 exclude type 3 4\n"
     << "compute pl all pair/local fx fy fz\ncompute pp all property/local patom1 patom2\n"
     << "dump d1 all custom 1 " << (dir / "atoms.dump").string() << " id mass fx fy fz\n"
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
  const std::string cmd = fmt::format(
      "cd '{}' && lmp -echo none -screen none -log log.lammps -in in.check", dir.string());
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
    af >> r.mass[id] >> f[0] >> f[1] >> f[2];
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
void compare(const Params& p, const System<D>& sys0, const dynamics::Plate<D>& plate0, bool table,
             const std::string& tag, double tol) {
  // Loaded into a ShearSim, as a trial loads a packing: its constructor evaluates the forces with
  // the engine kernel (and sorts the grains: the exported order is the sim's).
  const protocol::ShearSim<D> sim(p, sys0, plate0);
  const System<D>& sys = sim.system();
  const dynamics::Plate<D>& plate = *sim.plate();
  const double K = p.K();
  const auto c = measure::find_contacts(sys, K);
  const auto m = measure::compute_microstructure(sys, plate.x[1], K);
  const LmpResult r = run_lammps(sys, plate, K, table, tag);
  ASSERT_EQ(r.f.size(), sys.size());
  // Masses read from the data file (atom_style sphere: diameter and density).
  double dmass = 0.0;
  for (std::size_t i = 0; i < sys.size(); ++i) {
    const double want = sys.kind[i] == Kind::plate
                            ? plate.mass / static_cast<double>(sys.n_plate())  // the plate's share
                            : sys.mass[i];
    dmass = std::max(dmass, std::abs(r.mass.at(static_cast<long>(i) + 1) / want - 1.0));
  }
  EXPECT_LT(dmass, 1e-14) << "LAMMPS masses differ from the engine's (relative " << dmass << ")";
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
  // Per atom (grains and boundary particles): the engine kernel's forces, as the trial's sim has
  // them and again at every width and pass-A path (the grain order is the same: the sim's sort
  // of its own sorted positions is the identity).
  double datom = 0.0, fatom = 0.0;
  auto per_atom = [&](const System<D>& s) {
    ASSERT_EQ(s.size(), sys.size());
    for (std::size_t i = 0; i < s.size(); ++i)
      for (int a = 0; a < D; ++a) {
        datom = std::max(datom, std::abs(r.f.at(static_cast<long>(i) + 1)[a] - s.force[i][a]));
        fatom = std::max(fatom, std::abs(s.force[i][a]));
      }
  };
  per_atom(sys);
  int engine_runs = 1;
  for (auto w : {contact::SimdWidth::sse2, contact::SimdWidth::avx2, contact::SimdWidth::avx512})
    for (auto path : {contact::PassA::fused, contact::PassA::batched}) {
      if (!contact::simd_supported(w)) continue;
      protocol::ShearSim<D> s(p, sys, plate);
      s.set_simd(w);
      s.set_pass_a(path);
      s.restore(s.save());  // forces of the same state, with this width and path
      per_atom(s.system());
      ++engine_runs;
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
  std::printf(
      "[ %s ] contacts %zu  max|dF_pair|/Fmax %.3e  max|dF_atom|/Fmax %.3e (max atom "
      "force %.3e; engine kernel at %d widths/paths)  max|dW|/Wmax %.3e\n",
      tag.c_str(), n_c, dpair / fscale, datom / fscale, fatom, engine_runs, dvir / wscale);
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
  compare<D>(p, pr.sim->system(), *pr.sim->plate(), table, fmt::format("{}d_L{}_ms_{}", D, L, kind),
             tol);
  // Compressed by 2 % in y (grains and plate): large net forces per grain.
  System<D> s = pr.sim->system();
  dynamics::Plate<D> plate = *pr.sim->plate();
  for (auto& x : s.pos) x[1] *= 0.98;
  plate.x[1] *= 0.98;
  compare<D>(p, s, plate, table, fmt::format("{}d_L{}_compressed_{}", D, L, kind), tol);
}

constexpr long kTrajSteps = 400;
// Explicit (LAMMPS) vs implicit (ours) drag: measured 5.7e-3 (2D L = 6) and 5.4e-3 (3D L = 4) of
// the largest grain displacement, the plate 1.6e-3 and 2.6e-3 of its own; with the drag B ten and
// a hundred times smaller the plate's deviation falls as B (1.6e-4, 2.9e-5 in 2D).
constexpr double kTrajTol = 1.5e-2;

// The engine and LAMMPS run kTrajSteps steps from the same state (the compressed MS packing at rest
// under the shear load Sigma); grains are compared by position (the engine sorts its grains at
// neighbour rebuilds, swapping only grains of the same diameter), the plate by its displacement.
template <int D>
void trajectory(int L) {
  if (!have_lmp()) GTEST_SKIP() << "lmp (LAMMPS) is not on PATH";
  const Params p = testing_ms::small_params(D, L);
  const auto pr = testing_ms::prepare_sim<D>(p);
  ASSERT_EQ(pr.st.outcome, protocol::Outcome::ms);
  System<D> s0 = pr.sim->system();
  dynamics::Plate<D> plate0 = *pr.sim->plate();
  for (auto& x : s0.pos) x[1] *= 0.98;
  plate0.x[1] *= 0.98;
  for (auto& v : s0.vel) v = Vec<D>{};
  plate0.v = Vec<D>{};
  const double sigma = 0.3;
  plate0.set_load(sigma, 1.0, static_cast<double>(s0.n_plate()));
  protocol::ShearSim<D> sim(p, s0, plate0);
  const System<D> start = sim.system();  // the order LAMMPS ids follow
  const Vec<D> plate_start = sim.plate()->x;
  const std::string tag = fmt::format("traj{}d_L{}", D, L);
  const fs::path dir = fs::temp_directory_path() / ("ys_lammps_" + tag);
  fs::create_directories(dir);
  snapshot::write_lammps_data<D>((dir / "pk.data").string(), start, *sim.plate());

  // Per-type drag and the plate's per-atom share of its mass, drag and load.
  std::array<double, 5> drag{};
  for (std::size_t i = 0; i < start.n_grains; ++i) {
    const int t = lammps_type(start, i);
    if (drag[t] == 0.0) drag[t] = start.drag[i];
    ASSERT_EQ(drag[t], start.drag[i]) << "drag differs within type " << t;
  }
  if (drag[2] == 0.0) drag[2] = drag[1];
  const double np = static_cast<double>(start.n_plate());
  // The data file gives each plate atom plate.mass / np, so the rigid body has the plate's mass.
  const Vec<D> fext = sim.plate()->f_ext;
  std::ofstream in(dir / "in.traj");
  in << "units lj\ndimension " << D << "\nboundary p f p\natom_style sphere\n"
     << "atom_modify map array\ncomm_modify vel yes\n"
     << "read_data " << (dir / "pk.data").string() << "\n"
     << type_diameters_input(start, p.K(), false, dir) << "neighbor " << p.skin
     << " bin\nneigh_modify delay 0 every 1 check yes "
     << "exclude type 3 3 exclude type 4 4 exclude type 3 4\n"
     << "group grains type 1 2\ngroup plate type 4\n"
     << fmt::format("timestep {:.17g}\n", p.dt()) << "fix integrate grains nve\n"
     << fmt::format("fix drag grains viscous {:.17g} scale 2 {:.17g}\n", drag[1], drag[2] / drag[1])
     << fmt::format("fix pdrag plate viscous {:.17g}\n", sim.plate()->drag / np)
     << fmt::format("fix pload plate addforce {:.17g} {:.17g} {:.17g}\n", fext[0] / np,
                    fext[1] / np, D == 3 ? fext[D == 3 ? 2 : 0] / np : 0.0)
     << "fix rigid plate rigid single force * on on " << (D == 3 ? "on" : "off")
     << " torque * off off off\n"
     << (D == 2 ? "fix flat all enforce2d\n" : "")
     << "compute pcm plate com\nthermo_style custom step c_pcm[1] c_pcm[2] c_pcm[3]\n"
     << "thermo_modify format float %.17g\n"
     << "variable x0 equal c_pcm[1]\nvariable y0 equal c_pcm[2]\nvariable z0 equal c_pcm[3]\n"
     << "run 0\nprint \"PLATE0 $(v_x0:%.17g) $(v_y0:%.17g) $(v_z0:%.17g)\"\n"
     << "run " << kTrajSteps << "\n"
     << "print \"PLATE1 $(v_x0:%.17g) $(v_y0:%.17g) $(v_z0:%.17g)\"\n"
     << "write_dump all custom " << (dir / "final.dump").string()
     << " id xu yu zu modify format float %.17g sort id\n";
  in.close();
  const std::string cmd = fmt::format(
      "cd '{}' && lmp -echo none -screen none -log log.lammps -in in.traj", dir.string());
  ASSERT_EQ(std::system(cmd.c_str()), 0) << "lmp failed; see " << (dir / "log.lammps");
  for (long n = 0; n < kTrajSteps; ++n) sim.step();

  std::array<double, 3> pc0{}, pc1{};
  std::ifstream log(dir / "log.lammps");
  for (std::string line; std::getline(log, line);) {
    std::istringstream ls(line.size() > 7 ? line.substr(7) : std::string());
    if (line.rfind("PLATE0 ", 0) == 0) ls >> pc0[0] >> pc0[1] >> pc0[2];
    if (line.rfind("PLATE1 ", 0) == 0) ls >> pc1[0] >> pc1[1] >> pc1[2];
  }
  std::map<long, std::array<double, 3>> xl;
  std::ifstream df(dir / "final.dump");
  std::string line;
  while (std::getline(df, line) && line.rfind("ITEM: ATOMS", 0) != 0) {
  }
  for (long id; df >> id;) df >> xl[id][0] >> xl[id][1] >> xl[id][2];
  ASSERT_EQ(xl.size(), start.size());

  // Each LAMMPS grain against the engine grain of the same diameter nearest to it (periodic x, z).
  const System<D>& now = sim.system();
  auto dist = [&](const Vec<D>& a, const std::array<double, 3>& b) {
    double d2 = 0.0;
    for (int k = 0; k < D; ++k) {
      double dx = a[k] - b[k];
      if (k != 1) dx -= now.box.L * std::round(dx / now.box.L);
      d2 += dx * dx;
    }
    return std::sqrt(d2);
  };
  double err = 0.0, moved = 0.0;
  for (std::size_t i = 0; i < start.n_grains; ++i) {
    const auto& xi = xl.at(static_cast<long>(i) + 1);
    moved = std::max(moved, dist(start.pos[i], xi));
    double best = 1e300;
    for (std::size_t j = 0; j < now.n_grains; ++j)
      if (now.diameter[j] == start.diameter[i]) best = std::min(best, dist(now.pos[j], xi));
    err = std::max(err, best);
  }
  double perr = 0.0, pmoved = 0.0;
  for (int k = 0; k < D; ++k) {
    const int lk = k;  // LAMMPS com components x, y, z
    const double ours = sim.plate()->x[k] - plate_start[k], theirs = pc1[lk] - pc0[lk];
    perr = std::max(perr, std::abs(ours - theirs));
    pmoved = std::max(pmoved, std::abs(ours));
  }
  std::printf(
      "[ %s ] %ld steps, dt %.4g: largest grain displacement %.3e, max |x_lammps - x_ours| "
      "%.3e (%.3e of it); plate moved %.3e, |dx_plate| %.3e (%.3e of it)\n",
      tag.c_str(), kTrajSteps, p.dt(), moved, err, err / moved, pmoved, perr, perr / pmoved);
  EXPECT_GT(moved, 0.01) << "the run must move the grains for the check to mean anything";
  EXPECT_LT(err, kTrajTol * moved);
  EXPECT_LT(perr, kTrajTol * pmoved);
}

// The wall-free cell (periodic_shear): its MS packing under Sigma = 0.1, and the same packing
// sheared affinely by 0.3 (x += 0.3 y, tilt += 0.3 H: large forces and a tilt far from 0, so
// the contacts across the tilted y boundary carry the Lees-Edwards shift), forces, pair forces
// and virial against LAMMPS's triclinic box (change of the cell: the data file's xy tilt).
template <int D>
void crosscheck_periodic(int L) {
  if (!have_lmp()) GTEST_SKIP() << "lmp (LAMMPS) is not on PATH";
  Params p = testing_ms::small_params(D, L);
  p.geometry = "periodic_shear";
  p.f_tol = 1e-6;
  p.sigma = 0.1;
  const protocol::Packing k = protocol::prepare(p);
  ASSERT_EQ(k.prep.outcome, protocol::Outcome::ms);
  const protocol::TrialResult r = protocol::shear(p, k);
  ASSERT_EQ(r.outcome, protocol::Outcome::ms);
  geometry::Built<D> b = protocol::build_packing<D>(p, k, p.sigma);
  ASSERT_TRUE(b.system.box.sheared);
  if constexpr (D == 3) {
    // A LAMMPS triclinic box keeps its b vector in the xy plane: the cell's z tilt is sheared
    // away affinely (z -= (Z/H) y), a configuration as good as any for comparing forces (the z
    // tilt's code path is the x tilt's; the cell-list test covers both).
    const double g = b.plate->x[2] / b.plate->x[1];
    for (auto& x : b.system.pos) x[2] -= g * x[1];
    b.plate->x[2] = 0.0;
    b.system.box.tilt_z = 0.0;
  }
  compare<D>(p, b.system, *b.plate, false, fmt::format("periodic{}d_L{}_ms", D, L), 1e-10);
  System<D> s = b.system;
  dynamics::Plate<D> cell = *b.plate;
  for (auto& x : s.pos) x[0] += 0.3 * x[1];
  cell.x[0] += 0.3 * cell.x[1];
  compare<D>(p, s, cell, false, fmt::format("periodic{}d_L{}_sheared", D, L), 1e-10);
}

TEST(Lammps, PeriodicShear2D) { crosscheck_periodic<2>(8); }
TEST(Lammps, PeriodicShear3D) { crosscheck_periodic<3>(5); }

TEST(Lammps, Granular2D) { crosscheck<2>(6, false, 1e-10); }
TEST(Lammps, Granular3D) { crosscheck<3>(4, false, 1e-10); }
// Tabulated: LAMMPS interpolates F/r linearly in r^2 (2^20 points from 0.7 D_ij): reaches ~1e-11.
TEST(Lammps, Table2D) { crosscheck<2>(6, true, 1e-10); }
TEST(Lammps, Table3D) { crosscheck<3>(4, true, 1e-10); }
TEST(Lammps, Trajectory2D) { trajectory<2>(6); }
TEST(Lammps, Trajectory3D) { trajectory<3>(4); }

}  // namespace
}  // namespace ys
