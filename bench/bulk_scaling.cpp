// Cost per particle-step against N for a periodic 3D bulk (issue #6): bidisperse grains (1 : 1.4,
// half small) placed at random at phi = 0.64 in a cube periodic in x, y and z (Box::bulk), so they
// overlap as in a dense packing, then stepped with strong drag (Gamma = 100) with the engine's ShearSim (no wall, no
// plate particles). Prints ns per grain-step and resident memory per grain.
//   bulk_scaling [N ...]        (default 1e3 1e4 1e5 1e6)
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

void run(long n) {
  ys::Params p;
  p.dim = 3;
  p.Gamma = 100.0;  // strong drag: the random overlaps relax slowly, rebuilds stay rare
  const double v_mean = 0.5 * std::numbers::pi / 6.0 * (1.0 + std::pow(p.ratio(), 3));
  const double L = std::cbrt(static_cast<double>(n) * v_mean / 0.64);
  const double rss0 = resident_bytes();
  ys::System<3> sys = bulk_system(n, L, p);
  ys::protocol::ShearSim<3> sim(p, std::move(sys), ys::dynamics::Plate<3>{});
  const long steps = std::max(20L, 20'000'000L / n);
  for (int s = 0; s < 50; ++s) sim.step();  // the first rebuilds settle the sorted order
  const auto t0 = std::chrono::steady_clock::now();
  for (long s = 0; s < steps; ++s) sim.step();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("BULK N=%ld L=%.2f steps=%ld ns_per_grain_step=%.2f pairs_per_grain=%.2f builds=%ld "
              "bytes_per_grain=%.0f\n",
              n, L, steps, 1e9 * wall / (static_cast<double>(n) * static_cast<double>(steps)),
              static_cast<double>(sim.verlet().list().n_pairs()) / static_cast<double>(n),
              sim.verlet().n_builds(), (resident_bytes() - rss0) / static_cast<double>(n));
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    for (long n : {1000L, 10000L, 100000L, 1000000L}) run(n);
  } else {
    for (int a = 1; a < argc; ++a) run(std::atol(argv[a]));
  }
  return 0;
}
