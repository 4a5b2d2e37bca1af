// Integrate one stage until the MS criterion holds, or a censoring limit or a failure stops it
// (docs/protocol.md "Mechanically stable (MS) criterion", "Integration"). A stopped stage is a result
// with a reason, never an exception.
#pragma once
#include <algorithm>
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
  std::string reason;  // why it stopped ("mechanically stable", "gamma_max reached", ...)
  long steps = 0;
  double time = 0.0;            // simulated time of the stage
  double grain_residual = 0.0;  // largest grain net force at the end
  double plate_residual = 0.0;  // plate net force over its area L^(d-1) at the end
  long neighbor_builds = 0;
  double wall_s = 0.0;
  double max_inertial = 0.0;   // largest I = gamma_dot sqrt(m/p) seen (shear stage)
  double mean_inertial = 0.0;  // time average of I over the stage
};

struct StageLimits {
  double f_tol = 1e-6;
  double t_max = std::numeric_limits<double>::infinity();
  double gamma_max = std::numeric_limits<double>::infinity();  // shear stage only
  long long max_steps = 0;  // censor after this many steps of the stage's sim (0: no limit)
  double max_wall_s = 0.0;  // censor after this much wall time in the stage (0: no limit)
};

// What a stage does besides integrating (all optional).
template <int D>
struct StageHooks {
  // Called about every 2 s of wall time with the current strain.
  std::function<void(const ShearSim<D>&, double)> progress;
  // Called after every `every_steps` steps (snapshots).
  std::function<void(const ShearSim<D>&)> every;
  long every_steps = 0;
  // Called about every checkpoint_every_s of wall time (checked every 1024 steps or fewer) with the
  // state to continue from (ShearSim::save plus the stage's book); may throw to abandon the
  // stage (tests use that as an in-process kill).
  std::function<void(const Checkpoint&)> checkpoint;
  double checkpoint_every_s = 0.0;
  // The sim was restored from a checkpoint (ShearSim::restore): continue its book.
  const StageBook* resume = nullptr;
};

// strain(sim) returns the current strain for censoring (0 in the preparation; the geometry's
// measure: the riverbed's is the mean grain displacement delta, censored at lim.gamma_max). Stops, in this order of checks before
// each step: failure (non-finite, overlap beyond D/2), MS, gamma_max, t_max, max_steps,
// max_wall_s (the wall clock is read every 1024 steps, fewer for large systems: clock_every).
template <int D>
StageResult run_to_ms(ShearSim<D>& sim, const StageLimits& lim,
                      const std::function<double(const ShearSim<D>&)>& strain,
                      const StageHooks<D>& hooks) {
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  auto last_report = t0, last_checkpoint = t0;
  StageBook book;
  if (hooks.resume) {
    book = *hooks.resume;
  } else {
    book.builds0 = sim.verlet().n_builds();
    book.h0 = sim.plate() ? sim.plate()->x[1] : 0.0;
  }
  const double h0 = book.h0;
  auto wall = [&] {
    return book.wall_before + std::chrono::duration<double>(clock::now() - t0).count();
  };
  bool wall_exceeded = false;
  // The wall clock is read every clock_every steps: 1024 for small systems (a few ms), down to
  // every step from 1e6 particles on (a step of 1e6 grains takes ~0.05 s or more).
  const long n_particles = static_cast<long>(std::max<std::size_t>(sim.system().size(), 1));
  const long clock_every = std::clamp((1L << 20) / n_particles, 1L, 1024L);
  StageResult r;
  r.max_inertial = book.max_inertial;
  auto finish = [&](Outcome o, std::string reason) {
    r.outcome = o;
    r.reason = std::move(reason);
    r.steps = sim.steps();
    r.time = sim.time();
    r.grain_residual = sim.grain_residual();
    r.plate_residual = sim.plate_residual();
    r.neighbor_builds = sim.verlet().n_builds() - book.builds0;
    r.wall_s = wall();
    r.mean_inertial = r.steps > 0 ? book.inertial_sum / static_cast<double>(r.steps) : 0.0;
    return r;
  };
  for (;;) {
    const double fg = sim.grain_residual(), fp = sim.plate_residual();
    if (!std::isfinite(fg) || !std::isfinite(fp) ||
        (sim.plate() && !std::isfinite(sim.plate()->x[1])))
      return finish(Outcome::failed, "non-finite force or position");
    if (sim.min_gap_ratio() < 0.5)
      return finish(Outcome::failed, fmt::format("overlap beyond half a diameter (r/D_ij = {:.3f})",
                                                 sim.min_gap_ratio()));
    if (fg <= lim.f_tol && fp <= lim.f_tol) return finish(Outcome::ms, "mechanically stable");
    const double g = strain ? strain(sim) : 0.0;
    if (std::abs(g) >= lim.gamma_max)
      return finish(Outcome::censored, fmt::format("gamma_max = {:g} reached", lim.gamma_max));
    if (sim.time() >= lim.t_max)
      return finish(Outcome::censored, fmt::format("t_max = {:g} reached", lim.t_max));
    if (lim.max_steps > 0 && sim.steps() >= lim.max_steps)
      return finish(Outcome::censored, fmt::format("max_steps = {} reached", lim.max_steps));
    if (wall_exceeded)
      return finish(
          Outcome::censored,
          fmt::format("max_wall_s = {:g} reached (wall clock: not reproducible)", lim.max_wall_s));
    sim.step();
    // Inertial number from the plate (or the wall-free cell's tilt rate): gamma_dot = v_x / h,
    // I = gamma_dot sqrt(m/p), m = p = 1 (0 without a plate: riverbed).
    const double inertial = !sim.plate() || (sim.system().n_plate() == 0 && !sim.cell())
                                ? 0.0
                                : std::abs(sim.plate()->v[0]) / (0.5 * (h0 + sim.plate()->x[1]));
    book.inertial_sum += inertial;
    if (inertial > r.max_inertial) r.max_inertial = inertial;
    if (hooks.every && hooks.every_steps > 0 && sim.steps() % hooks.every_steps == 0)
      hooks.every(sim);
    const bool timed = hooks.progress || hooks.checkpoint || lim.max_wall_s > 0.0;
    if (!timed || sim.steps() % clock_every != 0) continue;
    if (lim.max_wall_s > 0.0 && wall() >= lim.max_wall_s) wall_exceeded = true;
    if (hooks.progress || hooks.checkpoint) {
      const auto now = clock::now();
      if (hooks.progress && now - last_report > std::chrono::seconds(2)) {
        last_report = now;
        hooks.progress(sim, g);
      }
      if (hooks.checkpoint && std::chrono::duration<double>(now - last_checkpoint).count() >=
                                  hooks.checkpoint_every_s) {
        last_checkpoint = now;
        Checkpoint c = sim.save();
        c.book = book;
        c.book.max_inertial = r.max_inertial;
        c.book.wall_before = wall();
        hooks.checkpoint(c);
      }
    }
  }
}

// The form without checkpoints (tests, validation tools).
template <int D>
StageResult run_to_ms(ShearSim<D>& sim, const StageLimits& lim,
                      const std::function<double(const ShearSim<D>&)>& strain,
                      const std::function<void(const ShearSim<D>&, double)>& progress = {},
                      const std::function<void(const ShearSim<D>&)>& every = {},
                      long every_steps = 0) {
  StageHooks<D> hooks;
  hooks.progress = progress;
  hooks.every = every;
  hooks.every_steps = every_steps;
  return run_to_ms<D>(sim, lim, strain, hooks);
}

}  // namespace ys::protocol
