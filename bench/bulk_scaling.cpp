// Cost per particle-step against N for a periodic 3D bulk (issue #6), from a settled start:
// a block of 1000 bidisperse grains (1 : 1.4, half small) placed at random at phi = 0.64 in a cube
// periodic in x, y and z (Box::bulk) is relaxed with strong drag (Gamma = 100) until its
// neighbour list is steady, then tiled m^3 times (N = 1000 m^3: periodic copies of a relaxed
// block are relaxed too), so the timed steps are the steady state, not the relaxation
// transient of a random packing. Prints ns per grain-step, pairs and rebuilds, resident memory.
//   bulk_scaling [N ...]        (default 1e3 8e3 1.25e5 1e6; N is rounded to 1000 m^3)
//   YS_THREADS=t bulk_scaling   threads inside the one system (ShearSim::set_threads)
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <numbers>
#include <vector>

#include "bulk_system.hpp"
#include "yieldscale/protocol/shear_sim.hpp"

namespace {

double resident_bytes() {
  std::ifstream in("/proc/self/statm");
  double pages = 0, rss = 0;
  in >> pages >> rss;
  return rss * 4096.0;
}

ys::Params params() {
  ys::Params p;
  p.dim = 3;
  p.Gamma = 100.0;  // strong drag: the random overlaps relax without flying apart
  return p;
}

// The relaxed block (positions wrapped, velocities), computed once.
const ys::System<3>& block() {
  static const ys::System<3> b = [] {
    const ys::Params p = params();
    const long n0 = 1000;
    const double v_mean = 0.5 * std::numbers::pi / 6.0 * (1.0 + std::pow(p.ratio(), 3));
    const double L0 = std::cbrt(static_cast<double>(n0) * v_mean / 0.64);
    ys::protocol::ShearSim<3> sim(p, bulk_system(n0, L0, p), ys::dynamics::Plate<3>{});
    for (int s = 0; s < 40000; ++s) sim.step();
    ys::System<3> out = sim.system();
    for (auto& x : out.pos) out.box.wrap(x);
    std::printf("BLOCK N=1000 L=%.3f settle_steps=40000 builds=%ld residual=%.3g\n", L0,
                sim.verlet().n_builds(), sim.grain_residual());
    return out;
  }();
  return b;
}

ys::System<3> tiled(int m) {
  const ys::System<3>& b = block();
  const double L0 = b.box.L;
  ys::System<3> sys;
  sys.box.L = L0 * m;
  sys.box.bulk = true;
  for (int a = 0; a < m; ++a)
    for (int c = 0; c < m; ++c)
      for (int e = 0; e < m; ++e)
        for (std::size_t i = 0; i < b.size(); ++i) {
          const ys::Vec<3> x{{b.pos[i][0] + a * L0, b.pos[i][1] + c * L0, b.pos[i][2] + e * L0}};
          sys.add(x, b.diameter[i], b.mass[i], b.drag[i], ys::Kind::grain);
          sys.vel.back() = b.vel[i];
        }
  sys.n_grains = sys.wall_begin = sys.plate_begin = sys.size();
  return sys;
}

void run(long n_req, int threads) {
  const int m =
      std::max(1, static_cast<int>(std::lround(std::cbrt(static_cast<double>(n_req) / 1000.0))));
  const ys::Params p = params();
  block();
  const double rss0 = resident_bytes();
  ys::System<3> sys = tiled(m);
  const long n = static_cast<long>(sys.size());
  ys::protocol::ShearSim<3> sim(p, std::move(sys), ys::dynamics::Plate<3>{});
  sim.set_threads(threads);
  const long steps = std::max(30L, 30'000'000L / n);
  for (int s = 0; s < 20; ++s) sim.step();  // the first rebuild sorts the tiled order
  const long b0 = sim.verlet().n_builds();
  const auto t0 = std::chrono::steady_clock::now();
  for (long s = 0; s < steps; ++s) sim.step();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf(
      "BULK N=%ld threads=%d steps=%ld ns_per_grain_step=%.2f pairs_per_grain=%.2f "
      "builds=%ld bytes_per_grain=%.0f pass_a=%s\n",
      n, threads, steps, 1e9 * wall / (static_cast<double>(n) * static_cast<double>(steps)),
      static_cast<double>(sim.verlet().list().n_pairs()) / static_cast<double>(n),
      sim.verlet().n_builds() - b0, (resident_bytes() - rss0) / static_cast<double>(n),
      sim.pass_a_batched() ? ys::contact::simd_name(ys::contact::simd_width()) : "fused");
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  // Idle OpenMP threads sleep instead of spinning: on a shared 2-core machine a spinning
  // thread beside a busy core makes every barrier wait for a time slice (3x slower measured).
  setenv("OMP_WAIT_POLICY", "passive", 0);
  const char* t = std::getenv("YS_THREADS");
  const int threads = t ? std::max(1, std::atoi(t)) : 1;
  if (argc < 2) {
    for (long n : {1000L, 8000L, 125000L, 1000000L}) run(n, threads);
  } else {
    for (int a = 1; a < argc; ++a) run(std::atol(argv[a]), threads);
  }
  return 0;
}
