// Velocity profile of simple shear by height, and the wall's and plate's slip (docs/boundaries.md).
// For trials (dim, L, Sigma) it integrates, every step of the shear stage, dt v_x of the grains in
// each of `bands` height bands (y / h, h the plate's height at that step) and the grain-time spent
// in each band. F_b T / C_b is then the mean x displacement of a grain in band b over the stage,
// whatever grain is in it (identity-free: the engine swaps identical grains at rebuilds). Pooled
// over trials and divided by the pooled plate displacement it is the profile u_b / U_plate; a
// linear no-slip profile gives the band centres (b + 1/2) / bands.
// A straight line fitted to the profile gives the slips as fractions of the plate's displacement:
//   wall_slip  = u_fit(0)         (grains at the wall moving with the plate's sense),
//   plate_slip = 1 - u_fit(1)     (the plate moving past the grains under it),
// and nonlinearity = the largest |u_b - u_fit(y_b)|, deviation = the largest |u_b - y_b|.
//   shear_profile dim L sigma trials [seed] [gamma_max] [bands] [key=value ...]
// prints one JSON line.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "yieldscale/io/key_table.hpp"
#include "yieldscale/protocol/stage.hpp"
#include "yieldscale/protocol/trial.hpp"

namespace {

template <int D>
struct Accumulated {
  std::vector<double> disp;  // pooled mean grain displacement per band
  double plate_dx = 0.0, inertial = 0.0;
  int n = 0, n_ms = 0, n_censored = 0;
};

template <int D>
void run(const ys::Params& base, int trials, int bands, Accumulated<D>& acc) {
  acc.disp.assign(bands, 0.0);
  ys::Params p = base;
  for (int t = 0; t < trials; ++t) {
    p.trial = t;
    const auto k = ys::protocol::prepare(p);
    if (k.prep.outcome != ys::protocol::Outcome::ms) continue;
    auto sim = ys::protocol::make_sim<D>(p, k, p.sigma);
    std::vector<double> flux(bands, 0.0), count(bands, 0.0);
    const double dt = sim.dt();
    auto every = [&](const ys::protocol::ShearSim<D>& s) {
      const auto& sys = s.system();
      const double h = s.plate().x[1];
      for (std::size_t i = 0; i < sys.n_grains; ++i) {
        const int b = std::min(bands - 1, std::max(0, static_cast<int>(bands * sys.pos[i][1] / h)));
        flux[b] += dt * sys.vel[i][0];
        count[b] += dt;
      }
    };
    const double x0 = k.plate_x, y0 = k.plate_y;
    auto strain = [x0, y0](const ys::protocol::ShearSim<D>& s) {
      return ys::protocol::plate_strain(s, x0, y0);
    };
    const ys::protocol::StageLimits lim{p.f_tol, p.t_max, p.gamma_max};
    const auto st = ys::protocol::run_to_ms<D>(sim, lim, strain, {}, every, 1);
    if (st.outcome == ys::protocol::Outcome::failed) continue;
    ++acc.n;
    (st.outcome == ys::protocol::Outcome::ms ? acc.n_ms : acc.n_censored)++;
    const double T = sim.time();
    for (int b = 0; b < bands; ++b)
      if (count[b] > 0.0) acc.disp[b] += flux[b] * T / count[b];
    acc.plate_dx += sim.plate().x[0] - x0;
    acc.inertial += st.mean_inertial;
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 5) {
    std::fprintf(stderr,
                 "usage: shear_profile dim L sigma trials [seed] [gamma_max] [bands] [key=value ...]\n");
    return 2;
  }
  ys::Params p;
  try {
    ys::io::set_param_text(p, "dim", argv[1], "args");
    ys::io::set_param_text(p, "L", argv[2], "args");
    ys::io::set_param_text(p, "sigma", argv[3], "args");
    if (argc > 5) ys::io::set_param_text(p, "seed", argv[5], "args");
    p.gamma_max = argc > 6 ? std::atof(argv[6]) : 2.0;
    for (int a = 8; a < argc; ++a) {
      const std::string kv = argv[a];
      const auto eq = kv.find('=');
      if (eq == std::string::npos) throw ys::io::ConfigError("args: expected key=value, got " + kv);
      ys::io::set_param_text(p, kv.substr(0, eq), kv.substr(eq + 1), "args");
    }
    ys::io::validate(p, "args");
  } catch (const ys::io::ConfigError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  const int trials = std::atoi(argv[4]);
  const int bands = argc > 7 ? std::atoi(argv[7]) : 8;
  Accumulated<2> a2;
  Accumulated<3> a3;
  std::vector<double> disp;
  double dx = 0, inertial = 0;
  int n = 0, n_ms = 0, n_cens = 0;
  if (p.dim == 2) {
    run<2>(p, trials, bands, a2);
    disp = a2.disp, dx = a2.plate_dx, inertial = a2.inertial, n = a2.n, n_ms = a2.n_ms,
    n_cens = a2.n_censored;
  } else {
    run<3>(p, trials, bands, a3);
    disp = a3.disp, dx = a3.plate_dx, inertial = a3.inertial, n = a3.n, n_ms = a3.n_ms,
    n_cens = a3.n_censored;
  }
  std::vector<double> u(bands, 0.0), y(bands);
  for (int b = 0; b < bands; ++b) {
    y[b] = (b + 0.5) / bands;
    u[b] = dx != 0.0 ? disp[b] / dx : 0.0;
  }
  // Least-squares line u = c0 + c1 y over the bands.
  double sy = 0, su = 0, syy = 0, syu = 0;
  for (int b = 0; b < bands; ++b) sy += y[b], su += u[b], syy += y[b] * y[b], syu += y[b] * u[b];
  const double c1 = (bands * syu - sy * su) / (bands * syy - sy * sy), c0 = (su - c1 * sy) / bands;
  double nonlin = 0, dev = 0;
  for (int b = 0; b < bands; ++b) {
    nonlin = std::max(nonlin, std::abs(u[b] - (c0 + c1 * y[b])));
    dev = std::max(dev, std::abs(u[b] - y[b]));
  }
  std::printf("{\"dim\": %d, \"L\": %d, \"sigma\": %g, \"plate_spacing\": %g, \"wall_spacing\": %g, "
              "\"bottom_wall\": \"%s\", \"gamma_max\": %g, \"trials\": %d, \"n\": %d, \"n_ms\": %d, "
              "\"n_censored\": %d, \"mean_plate_dx\": %.5g, \"mean_inertial\": %.3g, \"profile\": [",
              p.dim, p.L, p.sigma, p.plate_spacing_effective(), p.wall_spacing_effective(),
              p.bottom_wall_effective().c_str(), p.gamma_max, trials, n, n_ms, n_cens,
              n ? dx / n : 0.0, n ? inertial / n : 0.0);
  for (int b = 0; b < bands; ++b) std::printf("%s%.4f", b ? ", " : "", u[b]);
  std::printf("], \"wall_slip\": %.4f, \"plate_slip\": %.4f, \"nonlinearity\": %.4f, "
              "\"deviation\": %.4f}\n",
              c0, 1.0 - (c0 + c1), nonlin, dev);
  return 0;
}
