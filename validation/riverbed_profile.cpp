// Where in the bed the riverbed's displacement happens (issue #7, docs/validation.md): for trials
// (L, Sigma', bottom_wall) it integrates, every step of the Sigma' stage, dt v_x of every grain
// into 1 D bands of height (y of the grain centre above the wall centres) and divides by L:
// F(band) is the x-distance moved in that band per unit bed length, and sum F = N delta / L =
// 5 delta. Averaged over the trials that reach MS; prints one JSON line per (L, Sigma').
//   riverbed_profile L sigma trials [seed] [bottom_wall] [cap]
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "yieldscale/io/key_table.hpp"
#include "yieldscale/protocol/stage.hpp"
#include "yieldscale/protocol/trial.hpp"

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr, "usage: riverbed_profile L sigma trials [seed] [bottom_wall] [cap]\n");
    return 2;
  }
  ys::Params p;
  ys::io::set_param(p, "geometry", std::string("riverbed"), "args");
  p.dim = 2;
  p.L = std::atoi(argv[1]);
  p.sigma = std::atof(argv[2]);
  const int trials = std::atoi(argv[3]);
  p.seed = argc > 4 ? std::strtoull(argv[4], nullptr, 10) : 1;
  ys::io::set_param(p, "bottom_wall", std::string(argc > 5 ? argv[5] : "no_slip"), "args");
  p.gamma_max = argc > 6 ? std::atof(argv[6]) : 100.0;
  ys::io::validate(p, "args");
  constexpr int kBands = 12;
  std::vector<double> sum(kBands, 0.0);
  double delta_sum = 0.0;
  int n_ms = 0;
  for (int t = 0; t < trials; ++t) {
    p.trial = t;
    const auto k = ys::protocol::prepare(p);
    if (k.prep.outcome != ys::protocol::Outcome::ms) continue;
    auto sim = ys::protocol::make_sim<2>(p, k, p.sigma);
    std::vector<double> f(kBands, 0.0);
    const double dt = sim.dt();
    auto every = [&](const ys::protocol::ShearSim<2>& s) {
      const auto& sys = s.system();
      for (std::size_t i = 0; i < sys.n_grains; ++i) {
        const int b = std::min(kBands - 1, std::max(0, static_cast<int>(sys.pos[i][1])));
        f[b] += dt * sys.vel[i][0];
      }
    };
    const ys::protocol::StageLimits lim{p.f_tol, p.t_max, p.gamma_max};
    auto delta = [](const ys::protocol::ShearSim<2>& s) { return s.mean_displacement(); };
    const auto st = ys::protocol::run_to_ms<2>(sim, lim, delta, {}, every, 1);
    if (st.outcome != ys::protocol::Outcome::ms) continue;
    ++n_ms;
    delta_sum += sim.mean_displacement();
    for (int b = 0; b < kBands; ++b) sum[b] += f[b] / p.L;
  }
  std::printf(
      "{\"L\": %d, \"sigma\": %g, \"bottom_wall\": \"%s\", \"trials\": %d, \"n_ms\": %d, "
      "\"mean_delta_ms\": %.6g, \"band_flux\": [",
      p.L, p.sigma, p.bottom_wall_effective().c_str(), trials, n_ms, n_ms ? delta_sum / n_ms : 0.0);
  for (int b = 0; b < kBands; ++b) std::printf("%s%.5g", b ? ", " : "", n_ms ? sum[b] / n_ms : 0.0);
  // Check: sum F = 5 delta (N = 5L), up to v(t+dt) here against v(t+dt/2) in delta.
  double total = 0.0;
  for (int b = 0; b < kBands; ++b) total += n_ms ? sum[b] / n_ms : 0.0;
  std::printf("], \"flux_sum_over_5_delta\": %.6g}\n",
              n_ms && delta_sum != 0.0 ? total / (5.0 * delta_sum / n_ms) : 0.0);
  return 0;
}
