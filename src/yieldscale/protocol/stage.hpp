// Integrate one stage until the MS criterion holds, or a censoring limit or a failure stops it
// (docs/protocol.md "Mechanically stable (MS) criterion", "Integration"). A stopped stage is a result
// with a reason, never an exception.
#pragma once
#include <chrono>
#include <functional>
#include <limits>
#include <string>

#include <fmt/format.h>

#include "yieldscale/protocol/shear_sim.hpp"

namespace ys::protocol {

enum class Outcome { ms, censored, failed };
inline const char* to_string(Outcome o) {
  return o == Outcome::ms ? "ms" : o == Outcome::censored ? "censored" : "failed";
}

struct StageResult {
  Outcome outcome = Outcome::failed;
  std::string reason;          // why it stopped ("mechanically stable", "gamma_max reached", ...)
  long steps = 0;
  double time = 0.0;           // simulated time of the stage
  double grain_residual = 0.0; // largest grain net force at the end
  double plate_residual = 0.0; // plate net force per plate particle at the end
  long neighbor_builds = 0;
  double wall_s = 0.0;
  double max_inertial = 0.0;   // largest I = gamma_dot sqrt(m/p) seen (shear stage)
  double mean_inertial = 0.0;  // time average of I over the stage
};

struct StageLimits {
  double f_tol = 1e-6;
  double t_max = std::numeric_limits<double>::infinity();
  double gamma_max = std::numeric_limits<double>::infinity();  // shear stage only
};

// strain(sim) returns the current strain for censoring (0 in the preparation; riverbed: the mean
// grain displacement delta, censored at lim.gamma_max);
// progress(sim, strain) is called about every 2 s of wall time (may be empty);
// every(sim) is called after every `every_steps` steps (snapshots; may be empty).
template <int D>
StageResult run_to_ms(ShearSim<D>& sim, const StageLimits& lim,
                      const std::function<double(const ShearSim<D>&)>& strain,
                      const std::function<void(const ShearSim<D>&, double)>& progress = {},
                      const std::function<void(const ShearSim<D>&)>& every = {},
                      long every_steps = 0) {
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  auto last_report = t0;
  const long builds0 = sim.verlet().n_builds();
  const double h0 = sim.plate().x[1];
  double inertial_sum = 0.0;
  StageResult r;
  auto finish = [&](Outcome o, std::string reason) {
    r.outcome = o;
    r.reason = std::move(reason);
    r.steps = sim.steps();
    r.time = sim.time();
    r.grain_residual = sim.grain_residual();
    r.plate_residual = sim.plate_residual();
    r.neighbor_builds = sim.verlet().n_builds() - builds0;
    r.wall_s = std::chrono::duration<double>(clock::now() - t0).count();
    r.mean_inertial = r.steps > 0 ? inertial_sum / static_cast<double>(r.steps) : 0.0;
    return r;
  };
  for (;;) {
    const double fg = sim.grain_residual(), fp = sim.plate_residual();
    if (!std::isfinite(fg) || !std::isfinite(fp) || !std::isfinite(sim.plate().x[1]))
      return finish(Outcome::failed, "non-finite force or position");
    if (sim.min_gap_ratio() < 0.5)
      return finish(Outcome::failed,
                    fmt::format("overlap beyond half a diameter (r/D_ij = {:.3f})",
                                sim.min_gap_ratio()));
    if (fg <= lim.f_tol && fp <= lim.f_tol) return finish(Outcome::ms, "mechanically stable");
    const double g = strain ? strain(sim) : 0.0;
    if (std::abs(g) >= lim.gamma_max)
      return finish(Outcome::censored, fmt::format("gamma_max = {:g} reached", lim.gamma_max));
    if (sim.time() >= lim.t_max)
      return finish(Outcome::censored, fmt::format("t_max = {:g} reached", lim.t_max));
    sim.step();
    // Inertial number from the plate: gamma_dot = v_x / h, I = gamma_dot sqrt(m/p), m = p = 1
    // (0 without a plate: riverbed).
    const double inertial = sim.system().n_plate() == 0
                                ? 0.0
                                : std::abs(sim.plate().v[0]) / (0.5 * (h0 + sim.plate().x[1]));
    inertial_sum += inertial;
    if (inertial > r.max_inertial) r.max_inertial = inertial;
    if (every && every_steps > 0 && sim.steps() % every_steps == 0) every(sim);
    if (progress && (sim.steps() & 1023) == 0) {
      const auto now = clock::now();
      if (now - last_report > std::chrono::seconds(2)) {
        last_report = now;
        progress(sim, g);
      }
    }
  }
}

}  // namespace ys::protocol
