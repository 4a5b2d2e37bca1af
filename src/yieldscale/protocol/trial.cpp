#include "yieldscale/protocol/trial.hpp"

#include <chrono>

#include "yieldscale/core/rng.hpp"
#include "yieldscale/geometry/riverbed.hpp"
#include "yieldscale/geometry/simple_shear.hpp"
#include "yieldscale/io/key_table.hpp"
#include "yieldscale/io/snapshot_extxyz.hpp"
#include "yieldscale/io/snapshot_lammps.hpp"
#include "yieldscale/measure/microstructure.hpp"
#include "yieldscale/version.hpp"

namespace ys::protocol {
namespace {

template <int D>
std::function<void(const ShearSim<D>&, double)> stage_progress(const Progress& progress,
                                                              const std::string& stage) {
  if (!progress) return {};
  return [progress, stage](const ShearSim<D>& sim, double strain) {
    progress(stage, sim.time(), strain, sim.grain_residual(), sim.plate_residual());
  };
}

template <int D>
std::vector<Vec<D>> unpack(const Packing& k) {
  std::vector<Vec<D>> x(k.n_grains());
  for (std::size_t i = 0; i < x.size(); ++i)
    for (int a = 0; a < D; ++a) x[i][a] = k.pos[i * D + a];
  return x;
}

void require_riverbed_2d(const Params& p) {
  if (p.riverbed() && p.dim != 2)
    throw io::ConfigError(fmt::format(
        "key 'geometry' = 'riverbed' needs dim = 2, not dim = {} (allowed: 'shear' in 2D or 3D, "
        "'riverbed' in 2D)",
        p.dim));
}

// Riverbed: no plate, gravity g' = 1 and the fluid force B_i v0 y_i/H on every grain.
ShearSim<2> riverbed_sim(const Params& p, System<2> sys, const dynamics::Plate<2>& plate,
                         double sigma) {
  return ShearSim<2>(p, std::move(sys), plate,
                     dynamics::BodyForce::riverbed(sigma / p.B(), p.riverbed_H()));
}

// Height of the packing: the plate's above the wall (shear), the bed's (riverbed,
// geometry::bed_height).
template <int D>
double packing_height(const ShearSim<D>& sim, const Params& p) {
  if constexpr (D == 2)
    if (p.riverbed()) return geometry::bed_height(sim.system());
  return sim.plate().x[1];
}

template <int D>
nlohmann::json measure_state(const ShearSim<D>& sim, const Params& p) {
  if (p.riverbed())  // phi and the stress volume use the bed height
    return measure::to_json(
        measure::compute_microstructure<D>(sim.system(), packing_height(sim, p), p.K()));
  return measure::measure_packing<D>(sim.system(), sim.plate(), p);
}

// Preparation. Shear: plate load p only. Riverbed: sedimentation at Sigma' = 0 (gravity only)
// from the same sparse start below a virtual lid at sparse_plate_height (no plate).
template <int D>
Packing prepare_d(const Params& p, const Progress& progress) {
  Rng rng(mix_seed({p.seed, static_cast<std::uint64_t>(D), static_cast<std::uint64_t>(p.L),
                    static_cast<std::uint64_t>(p.trial)}));
  const auto diameters = geometry::grain_diameters(p, rng);
  const double h0 = geometry::sparse_plate_height(p, diameters);
  const auto grains = geometry::place_sparse<D>(p, diameters, h0, rng);
  dynamics::Plate<D> plate;
  auto build = [&]() -> ShearSim<D> {
    if constexpr (D == 2)
      if (p.riverbed())
        return riverbed_sim(p, geometry::assemble_riverbed(p, grains, diameters, plate), plate,
                            0.0);
    System<D> sys = geometry::assemble<D>(p, grains, diameters, 0.0, h0, plate);
    plate.set_load(0.0, 1.0, p.boundary_area());
    return ShearSim<D>(p, std::move(sys), plate);
  };
  ShearSim<D> sim = build();
  const StageLimits lim{p.f_tol, p.t_max, std::numeric_limits<double>::infinity()};
  Packing k;
  k.dim = D;
  k.L = p.L;
  k.prep = run_to_ms<D>(sim, lim, {}, stage_progress<D>(progress, "prepare"));
  const auto& s = sim.system();
  k.diameter = diameters;
  k.pos.resize(s.n_grains * D);
  for (std::size_t i = 0; i < s.n_grains; ++i) {
    Vec<D> x = s.pos[i];
    s.box.wrap(x);
    for (int a = 0; a < D; ++a) k.pos[i * D + a] = x[a];
  }
  k.plate_x = sim.plate().x[0];
  k.plate_y = packing_height(sim, p);  // riverbed: the bed height (no plate)
  if constexpr (D == 3) k.plate_z = sim.plate().x[2];
  return k;
}

template <int D>
void write_snapshot(const std::string& stem, const ShearSim<D>& sim, const Params& p,
                    const std::string& outcome) {
  io::write_extxyz<D>(stem + ".extxyz", sim.system(), sim.plate(), p, outcome);
  io::write_lammps_data<D>(stem + ".data", sim.system(), sim.plate());
}

template <int D>
TrialResult shear_d(const Params& p, const Packing& k, const TrialOptions& opt) {
  TrialResult r;
  r.params = p;
  r.prep = k.prep;
  r.y_initial = k.plate_y;
  if (k.prep.outcome != Outcome::ms) {
    r.outcome = k.prep.outcome;
    r.reason = "preparation: " + k.prep.reason;
    return r;
  }
  ShearSim<D> sim = make_sim<D>(p, k, p.sigma);
  const std::string stem = opt.snapshot_dir.empty() ? "" : snapshot_stem(p, opt.snapshot_dir);
  if (opt.measure) r.micro_initial = measure_state<D>(sim, p);
  if (!stem.empty()) {
    if (p.riverbed()) {  // the Packing writers assume a plate
      write_snapshot<D>(stem + "_initial", sim, p, to_string(k.prep.outcome));
    } else {
      io::write_extxyz(stem + "_initial.extxyz", k, p);
      io::write_lammps_data(stem + "_initial.data", k, p);
    }
  }
  const double x0 = k.plate_x, y0 = k.plate_y;
  const bool river = p.riverbed();
  // Shear: plate strain. Riverbed: delta = mean unwrapped grain x displacement (censored at
  // gamma_max, reported in gamma_ms).
  auto strain = [x0, y0, river](const ShearSim<D>& s) {
    return river ? s.mean_displacement() : plate_strain(s, x0, y0);
  };
  std::function<void(const ShearSim<D>&)> every;
  if (!stem.empty() && opt.snapshot_every > 0)
    every = [&](const ShearSim<D>& s) {
      write_snapshot<D>(fmt::format("{}_step{:09d}", stem, s.steps()), s, p, "running");
    };
  const StageLimits lim{p.f_tol, p.t_max, p.gamma_max};
  r.shear = run_to_ms<D>(sim, lim, strain, stage_progress<D>(opt.progress, "shear"), every,
                         opt.snapshot_every);
  r.outcome = r.shear.outcome;
  r.reason = r.shear.reason;
  r.y_final = packing_height(sim, p);
  r.plate_dx = sim.plate().x[0] - x0;  // riverbed: 0 (no plate)
  r.gamma_ms = strain(sim);
  if (opt.measure && r.outcome == Outcome::ms) r.micro_final = measure_state<D>(sim, p);
  if (!stem.empty()) write_snapshot<D>(stem + "_final", sim, p, to_string(r.outcome));
  return r;
}

}  // namespace

template <int D>
ShearSim<D> make_sim(const Params& p, const Packing& k, double sigma) {
  require_riverbed_2d(p);
  dynamics::Plate<D> plate;
  if constexpr (D == 2)
    if (p.riverbed())
      return riverbed_sim(p, geometry::assemble_riverbed(p, unpack<2>(k), k.diameter, plate),
                          plate, sigma);
  System<D> sys =
      geometry::assemble<D>(p, unpack<D>(k), k.diameter, k.plate_x, k.plate_y, plate, k.plate_z);
  plate.set_load(sigma * 1.0, 1.0, p.boundary_area());  // tau = Sigma p, p = 1
  return ShearSim<D>(p, std::move(sys), plate);
}
template ShearSim<2> make_sim<2>(const Params&, const Packing&, double);
template ShearSim<3> make_sim<3>(const Params&, const Packing&, double);

Packing prepare(const Params& p, const Progress& progress) {
  require_riverbed_2d(p);
  return p.dim == 2 ? prepare_d<2>(p, progress) : prepare_d<3>(p, progress);
}

TrialResult shear(const Params& p, const Packing& packing, const Progress& progress) {
  TrialOptions opt;
  opt.progress = progress;
  return shear(p, packing, opt);
}

TrialResult shear(const Params& p, const Packing& packing, const TrialOptions& opt) {
  if (packing.dim != p.dim || packing.L != p.L)
    throw io::ConfigError(fmt::format("packing (dim {}, L {}) does not match the parameters "
                                      "(dim {}, L {})", packing.dim, packing.L, p.dim, p.L));
  const auto t0 = std::chrono::steady_clock::now();
  TrialResult r = p.dim == 2 ? shear_d<2>(p, packing, opt) : shear_d<3>(p, packing, opt);
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() +
             packing.prep.wall_s;
  return r;
}

TrialResult run_trial(const Params& p, const Progress& progress) {
  return shear(p, prepare(p, progress), progress);
}

TrialResult run_trial(const Params& p, const TrialOptions& opt) {
  return shear(p, prepare(p, opt.progress), opt);
}

std::string snapshot_stem(const Params& p, const std::string& dir) {
  return fmt::format("{}/{}d_L{}_seed{}_trial{}_S{:g}", dir, p.dim, p.L, p.seed, p.trial, p.sigma);
}

nlohmann::json to_json(const StageResult& s) {
  return {{"outcome", to_string(s.outcome)}, {"reason", s.reason},
          {"steps", s.steps},                {"time", s.time},
          {"grain_residual", s.grain_residual}, {"plate_residual", s.plate_residual},
          {"neighbor_builds", s.neighbor_builds}, {"wall_s", s.wall_s},
          {"max_inertial", s.max_inertial},  {"mean_inertial", s.mean_inertial}};
}

nlohmann::json to_json(const TrialResult& r) {
  nlohmann::json j;
  j["version"] = version_string();
  j["status"] = to_string(r.outcome);
  j["censored"] = r.censored();
  j["reason"] = r.reason;
  j["gamma_ms"] = r.gamma_ms;
  j["y_initial"] = r.y_initial;
  j["y_final"] = r.y_final;
  j["plate_dx"] = r.plate_dx;
  j["max_grain_force"] = r.shear.steps > 0 || r.outcome == Outcome::ms ? r.shear.grain_residual
                                                                        : r.prep.grain_residual;
  j["max_plate_force"] = r.shear.steps > 0 || r.outcome == Outcome::ms ? r.shear.plate_residual
                                                                        : r.prep.plate_residual;
  j["prepare"] = to_json(r.prep);
  j["shear"] = to_json(r.shear);
  j["wall_s"] = r.wall_s;
  if (!r.micro_initial.is_null()) j["micro_initial"] = r.micro_initial;
  if (!r.micro_final.is_null()) j["micro_final"] = r.micro_final;
  j["params"] = io::params_to_json(r.params);
  return j;
}

std::string version_string() { return std::string("yieldscale ") + YS_VERSION + " (" + YS_GIT + ")"; }

}  // namespace ys::protocol
