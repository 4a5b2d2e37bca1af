// Whole-run throughput of the plate-driven shear stage (issue #2/#6 workload): prepare an MS
// packing (or reuse one), write it as a LAMMPS data file for the peer (bench/lammps/in.shear,
// atom_style atomic, types 1 small, 2 large, 3 wall, 4 plate), then time a fixed number of shear
// steps at Sigma from that packing and print grain-steps per second.
//   shear_throughput DIM L STEPS OUT_DATA [SIGMA=0.1] [SKIN=0.1] [PREP_FTOL=1e-4]
// With YS_PACK_CACHE=DIR the MS packing is read from (or written to) DIR/pack_DIM_L_FTOL.bin, so
// repeated timings and A/B comparisons of two builds start from bitwise the same packing.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include <fmt/format.h>

#include "yieldscale/protocol/trial.hpp"

namespace {

// Raw dump of the fields make_sim reads (pos, diameter, plate offsets); same machine only.
bool load_packing(const std::string& path, ys::protocol::Packing& k) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::size_t n = 0;
  in.read(reinterpret_cast<char*>(&n), sizeof n);
  k.diameter.resize(n);
  k.pos.resize(n * static_cast<std::size_t>(k.dim));
  in.read(reinterpret_cast<char*>(k.diameter.data()),
          static_cast<std::streamsize>(n * sizeof(double)));
  in.read(reinterpret_cast<char*>(k.pos.data()),
          static_cast<std::streamsize>(k.pos.size() * sizeof(double)));
  in.read(reinterpret_cast<char*>(&k.plate_x), sizeof(double));
  in.read(reinterpret_cast<char*>(&k.plate_y), sizeof(double));
  in.read(reinterpret_cast<char*>(&k.plate_z), sizeof(double));
  k.prep.outcome = ys::protocol::Outcome::ms;
  return static_cast<bool>(in);
}

void save_packing(const std::string& path, const ys::protocol::Packing& k) {
  std::ofstream out(path, std::ios::binary);
  const std::size_t n = k.n_grains();
  out.write(reinterpret_cast<const char*>(&n), sizeof n);
  out.write(reinterpret_cast<const char*>(k.diameter.data()),
            static_cast<std::streamsize>(n * sizeof(double)));
  out.write(reinterpret_cast<const char*>(k.pos.data()),
            static_cast<std::streamsize>(k.pos.size() * sizeof(double)));
  out.write(reinterpret_cast<const char*>(&k.plate_x), sizeof(double));
  out.write(reinterpret_cast<const char*>(&k.plate_y), sizeof(double));
  out.write(reinterpret_cast<const char*>(&k.plate_z), sizeof(double));
}

template <int D>
void write_lammps_atomic(const std::string& path, const ys::protocol::ShearSim<D>& sim,
                         double ratio) {
  const auto& s = sim.system();
  std::ofstream out(path);
  const double L = s.box.L;
  const double ytop = sim.plate()->x[1] + 0.5 * L + 5.0;
  double ylo = 0.0;  // one diameter below the lowest particle (no assumption on the wall lattice)
  for (std::size_t i = 0; i < s.size(); ++i) ylo = std::min(ylo, s.pos[i][1] - s.diameter[i]);
  out << "yieldscale packing for the LAMMPS peer\n\n" << s.size() << " atoms\n4 atom types\n\n";
  out << fmt::format("0 {:.17g} xlo xhi\n{:.17g} {:.17g} ylo yhi\n", L, ylo, ytop);
  out << (D == 3 ? fmt::format("0 {:.17g} zlo zhi\n", L) : std::string("-0.5 0.5 zlo zhi\n"));
  // Plate particles share the plate mass M = m L^(d-1) (bench/lammps/in.shear also spreads the
  // plate's drag and load over however many particles it has).
  out << fmt::format("\nMasses\n\n1 1\n2 {:.17g}\n3 1\n4 {:.17g}\n\nAtoms # atomic\n\n",
                     std::pow(ratio, D), sim.plate()->mass / static_cast<double>(s.n_plate()));
  for (std::size_t i = 0; i < s.size(); ++i) {
    int type = s.kind[i] == ys::Kind::wall    ? 3
               : s.kind[i] == ys::Kind::plate ? 4
                                              : (s.diameter[i] > 1.0 ? 2 : 1);
    auto x = s.pos[i];
    s.box.wrap(x);
    out << fmt::format("{} {} {:.17g} {:.17g} {:.17g}\n", i + 1, type, x[0], x[1],
                       D == 3 ? x[2] : 0.0);
  }
}

template <int D>
int run(int L, long steps, const std::string& data, double sigma, double skin, double prep_ftol) {
  ys::Params p;
  p.dim = D;
  p.L = L;
  p.sigma = sigma;
  p.skin = skin;
  p.f_tol = prep_ftol;
  p.seed = 4242;
  auto t0 = std::chrono::steady_clock::now();
  const char* cache = std::getenv("YS_PACK_CACHE");
  const std::string cache_file =
      cache ? fmt::format("{}/pack_{}_{}_{:g}.bin", cache, D, L, prep_ftol) : std::string();
  ys::protocol::Packing k;
  k.dim = D;
  k.L = L;
  if (!cache || !load_packing(cache_file, k)) {
    k = ys::protocol::prepare(p);
    if (cache && k.prep.outcome == ys::protocol::Outcome::ms) save_packing(cache_file, k);
  }
  const double prep_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (k.prep.outcome != ys::protocol::Outcome::ms) {
    std::fprintf(stderr, "preparation did not reach MS: %s\n", k.prep.reason.c_str());
    return 1;
  }
  auto sim = ys::protocol::make_sim<D>(p, k, sigma);
  write_lammps_atomic<D>(data, sim, p.ratio());
  const long builds0 = sim.verlet().n_builds();
  t0 = std::chrono::steady_clock::now();
  for (long s = 0; s < steps; ++s) sim.step();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double n = static_cast<double>(k.n_grains());
  const double gamma = ys::protocol::plate_strain(sim, k.plate_x, k.plate_y);
  // Cost of the per-step MS check as run_to_ms (protocol/stage.hpp) does it after every step:
  // residuals, finiteness, overlap, strain, inertial number (the residuals themselves come out
  // of the force pass).
  const long reps = 1'000'000;
  volatile double sink = 0.0;
  const double h0 = sim.plate()->x[1];
  t0 = std::chrono::steady_clock::now();
  for (long r = 0; r < reps; ++r) {
    const double fg = sim.grain_residual(), fp = sim.plate_residual();
    const bool bad = !std::isfinite(fg) || !std::isfinite(fp) ||
                     !std::isfinite(sim.plate()->x[1]) || sim.min_gap_ratio() < 0.5;
    const bool ms = fg <= prep_ftol && fp <= prep_ftol;
    const double g = ys::protocol::plate_strain(sim, k.plate_x, k.plate_y);
    const double inertial = std::abs(sim.plate()->v[0]) / (0.5 * (h0 + sim.plate()->x[1]));
    sink = sink + g + inertial + (bad ? 1.0 : 0.0) + (ms ? 1.0 : 0.0);
  }
  const double check_ns =
      1e9 * std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / reps;
  std::printf(
      "YS_SHEAR dim=%d L=%d N=%.0f steps=%ld wall_s=%.4f grain_steps_per_s=%.4g builds=%ld "
      "pairs=%zu gamma=%.5f prep_s=%.1f prep_steps=%ld ms_check_ns=%.1f step_ns=%.0f "
      "pass_a=%s\n",
      D, L, n, steps, wall, n * static_cast<double>(steps) / wall,
      sim.verlet().n_builds() - builds0, sim.verlet().list().n_pairs(), gamma, prep_s, k.prep.steps,
      check_ns, 1e9 * wall / static_cast<double>(steps),
      sim.pass_a_batched() ? ys::contact::simd_name(ys::contact::simd_width()) : "fused");
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 5) {
    std::fprintf(stderr,
                 "usage: shear_throughput DIM L STEPS OUT_DATA [SIGMA] [SKIN] [PREP_FTOL]\n");
    return 2;
  }
  const int dim = std::atoi(argv[1]), L = std::atoi(argv[2]);
  const long steps = std::atol(argv[3]);
  const double sigma = argc > 5 ? std::atof(argv[5]) : 0.1;
  const double skin = argc > 6 ? std::atof(argv[6]) : 0.1;
  const double ftol = argc > 7 ? std::atof(argv[7]) : 1e-4;
  return dim == 2 ? run<2>(L, steps, argv[4], sigma, skin, ftol)
                  : run<3>(L, steps, argv[4], sigma, skin, ftol);
}
