#include "yieldscale/protocol/trial.hpp"

#include <chrono>
#include <cstdio>
#include <numeric>
#include <optional>
#include <type_traits>

#include "yieldscale/core/rng.hpp"
#include "yieldscale/geometry/geometries.hpp"
#include "yieldscale/io/key_table.hpp"
#include "yieldscale/measure/microstructure.hpp"
#include "yieldscale/protocol/flow_profile.hpp"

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

template <class G>
geometry::Built<G::dim> built_of(const G&, const Params& p, const Packing& k, double sigma) {
  return G::shear(p, unpack<G::dim>(k), k.diameter,
                  geometry::PlateAt{k.plate_x, k.plate_y, k.plate_z}, sigma);
}

// What the trial needs of a geometry's plate, as numbers (0 without a plate).
template <int D>
double plate_at(const std::optional<dynamics::Plate<D>>& plate, int a) {
  return plate ? plate->x[a] : 0.0;
}

// Microstructure of the sim's packing in the geometry's measurement volume (its height).
template <class G>
measure::MicroRecord measure_state(const ShearSim<G::dim>& sim, const Params& /*p*/) {
  const auto& s = sim.system();
  return measure::compute_microstructure<G::dim>(s, G::height(s, sim.plate()), sim.law());
}

// The shear stage's sim of a stored packing for geometry G.
template <class G>
ShearSim<G::dim> sim_of(const G& geo, const Params& p, const Packing& k, double sigma) {
  return ShearSim<G::dim>(p, built_of(geo, p, k, sigma));
}

// The stage hooks of a trial's options: progress, checkpoints (tagged with the stage and the
// build) and, when opt.resume names this stage, the restored sim's book.
template <int D>
StageHooks<D> stage_hooks(const TrialOptions& opt, const std::string& stage, ShearSim<D>& sim) {
  StageHooks<D> h;
  h.progress = stage_progress<D>(opt.progress, stage);
  if (opt.checkpoint && opt.checkpoint_every_s > 0.0) {
    h.checkpoint_every_s = opt.checkpoint_every_s;
    h.checkpoint = [sink = opt.checkpoint, stage](Checkpoint c) {
      c.stage = stage;
      c.code_version = version_string();
      sink(c);
    };
  }
  if (opt.resume && opt.resume->stage == stage) {
    sim.restore(*opt.resume);
    h.resume = &opt.resume->book;
  }
  return h;
}

// Preparation: the geometry's preparation stage (simple shear: plate load p only; riverbed:
// sedimentation at Sigma' = 0 below a virtual lid at sparse_plate_height) from the sparse start.
template <class G>
Packing prepare_g(const G&, const Params& p, const TrialOptions& opt) {
  constexpr int D = G::dim;
  Rng rng(mix_seed({p.seed, static_cast<std::uint64_t>(D), static_cast<std::uint64_t>(p.L),
                    static_cast<std::uint64_t>(p.trial)}));
  const auto diameters = geometry::grain_diameters(p, rng);
  const double h0 = geometry::sparse_plate_height(p, diameters);
  const auto grains = geometry::place_sparse<D>(p, diameters, h0, rng);
  ShearSim<D> sim(p, G::prepare(p, grains, diameters, h0));
  const StageHooks<D> hooks = stage_hooks<D>(opt, "prepare", sim);
  Packing k;
  k.dim = D;
  k.L = p.L;
  k.prep = run_to_ms<D>(sim, stage_limits(p, false), {}, hooks);
  const auto& s = sim.system();
  k.diameter = diameters;
  k.pos.resize(s.n_grains * D);
  for (std::size_t i = 0; i < s.n_grains; ++i) {
    Vec<D> x = s.pos[i];
    s.box.wrap(x);
    for (int a = 0; a < D; ++a) k.pos[i * D + a] = x[a];
  }
  k.plate_x = plate_at(sim.plate(), 0);
  k.plate_y = G::height(s, sim.plate());  // riverbed: the bed height (no plate)
  if constexpr (D == 3) k.plate_z = plate_at(sim.plate(), 2);
  return k;
}

// One row of the thermo CSV (thermo_columns()); numbers in the shortest round-trip form.
template <int D>
std::string thermo_row(const ShearSim<D>& sim, const Params& p, double strain) {
  const auto& s = sim.system();
  double ke = 0.0;
  for (std::size_t i = 0; i < s.n_grains; ++i) ke += 0.5 * s.mass[i] * norm2(s.vel[i]);
  if (sim.plate()) ke += 0.5 * sim.plate()->mass * norm2(sim.plate()->v);
  const auto c = measure::find_contacts(s, p.K());
  const std::size_t contacts = c.grain.size() + c.wall.size() + c.plate.size();
  const auto& pl = sim.plate();
  return fmt::format("{},{},{},{},{},{},{},{},{},{}\n", sim.steps(), sim.time(), strain,
                     plate_at(pl, 0), plate_at(pl, 1), pl ? pl->v[0] : 0.0, pl ? pl->v[1] : 0.0,
                     sim.grain_residual(), ke, contacts);
}

// The paper's incremental protocol (Sec. II: "similar results when Sigma is increased
// incrementally in small steps, and the total strain is integrated"): the load goes from 0 to
// Sigma in steps of sigma_step, each step runs to MS from the previous MS state, and the strain
// of each step (plate displacement over the step's mean height) is summed into `gamma`; the sum
// is what gamma_max censors. A step that does not reach MS ends the trial. The stage result
// counts steps, time and builds over all steps; checkpoints are not taken (a killed trial
// reruns from its packing).
template <int D>
StageResult shear_incremental(ShearSim<D>& sim, const Params& p, StageHooks<D> hooks,
                              double& gamma) {
  if (hooks.resume)
    throw io::ConfigError("a checkpoint cannot resume an incremental (sigma_step > 0) trial");
  if (!sim.plate()) throw io::ConfigError("sigma_step needs a geometry with a plate");
  hooks.checkpoint = {};
  const StageLimits lim = stage_limits(p, true);
  const long n_steps = std::max(1L, static_cast<long>(std::ceil(p.sigma / p.sigma_step - 1e-9)));
  StageResult total;
  double inertial_sum = 0.0, wall = 0.0;
  long builds = 0;
  gamma = 0.0;
  for (long k = 1; k <= n_steps; ++k) {
    const double s_k = k == n_steps ? p.sigma : static_cast<double>(k) * p.sigma_step;
    sim.plate()->set_load(s_k * 1.0, 1.0, p.boundary_area());
    const double xk = sim.plate()->x[0], yk = sim.plate()->x[1], before = gamma;
    auto strain = [xk, yk, before](const ShearSim<D>& s) {
      return before + plate_strain(s, xk, yk);
    };
    StageResult r = run_to_ms<D>(sim, lim, strain, hooks);
    gamma = strain(sim);
    inertial_sum += r.mean_inertial * static_cast<double>(r.steps);  // r.steps: the sim's total
    builds += r.neighbor_builds;
    wall += r.wall_s;
    total.max_inertial = std::max(total.max_inertial, r.max_inertial);
    total.outcome = r.outcome;
    total.reason = r.outcome == Outcome::ms ? r.reason
                                            : fmt::format("{} (at Sigma = {:g}, step {} of {})",
                                                          r.reason, s_k, k, n_steps);
    total.steps = r.steps;
    total.time = r.time;
    total.grain_residual = r.grain_residual;
    total.plate_residual = r.plate_residual;
    if (r.outcome != Outcome::ms) break;
  }
  total.neighbor_builds = builds;
  total.wall_s = wall;
  total.mean_inertial = total.steps > 0 ? inertial_sum / static_cast<double>(total.steps) : 0.0;
  return total;
}

template <class G>
TrialResult shear_g(const G& geo, const Params& p, const Packing& k, const TrialOptions& opt) {
  constexpr int D = G::dim;
  TrialResult r;
  r.strain_key = G::strain_key;
  r.params = p;
  r.prep = k.prep;
  r.y_initial = k.plate_y;
  if (k.prep.outcome != Outcome::ms) {
    r.outcome = k.prep.outcome;
    r.reason = "preparation: " + k.prep.reason;
    return r;
  }
  ShearSim<D> sim = sim_of(geo, p, k, p.sigma);
  const std::string stem = opt.snapshot_dir.empty() ? "" : snapshot_stem(p, opt.snapshot_dir);
  const SnapshotWriter* snaps = opt.snapshot_writer;
  if (!stem.empty() && !snaps)
    throw io::ConfigError(
        "snapshot_dir is set but no snapshot writer (snapshot::snapshot_files())");
  if (opt.measure) r.micro_initial = measure_state<G>(sim, p);
  if (!stem.empty()) {
    if (sim.plate())  // the stored packing, rebuilt with its plate lattice
      snaps->packing(stem + "_initial", k, p);
    else snaps->state(stem + "_initial", sim.system(), nullptr, p, to_string(k.prep.outcome), {});
  }
  const double x0 = k.plate_x, y0 = k.plate_y;
  // The geometry's strain measure (censored at gamma_max): the plate's strain, or the riverbed's
  // delta, the mean unwrapped grain x displacement.
  auto strain = [x0, y0](const ShearSim<D>& s) {
    return G::strain(s.plate(), s.mean_displacement(), x0, y0);
  };
  StageHooks<D> hooks = stage_hooks<D>(opt, "shear", sim);
  // The stage's `every` runs every gcd of the intervals of the flow profile's sample (simple
  // shear), the snapshot frames and the thermo rows; each does its own. The profile's sums go
  // into the stage's checkpoints and come back on resume, so a resumed trial records the profile
  // of the whole stage.
  FlowProfile profile;
  if (opt.resume && opt.resume->stage == "shear") profile.restore(opt.resume->observers);
  if (hooks.checkpoint)
    hooks.checkpoint = [&profile, sink = hooks.checkpoint](Checkpoint c) {
      c.observers = profile.state();
      sink(c);
    };
  const long profile_every = G::records_flow_profile ? FlowProfile::kSample : 0;
  const long snap_every = !stem.empty() && opt.snapshot_every > 0 ? opt.snapshot_every : 0;
  const long thermo_every = opt.thermo_path.empty() ? 0 : std::max(1L, opt.thermo_every);
  std::FILE* thermo = nullptr;
  if (thermo_every > 0) {
    thermo = std::fopen(opt.thermo_path.c_str(), "wb");
    if (!thermo)
      throw io::ConfigError(fmt::format("cannot open '{}' for writing", opt.thermo_path));
    std::fprintf(thermo, "%s\n", thermo_columns());
    std::fputs(thermo_row(sim, p, strain(sim)).c_str(), thermo);
  }
  const std::string traj = stem + "_trajectory.extxyz";
  if (snap_every > 0) std::remove(traj.c_str());  // a rerun starts a new trajectory
  if (profile_every > 0 || snap_every > 0 || thermo_every > 0)
    hooks.every = [&](const ShearSim<D>& s) {
      if (profile_every > 0 && s.steps() % profile_every == 0) profile.sample(s);
      if (snap_every > 0 && s.steps() % snap_every == 0)
        snaps->frame(traj, s.system(), s.plate() ? &*s.plate() : nullptr, p,
                     {s.steps(), s.time(), strain(s)});
      if (thermo_every > 0 && s.steps() % thermo_every == 0)
        std::fputs(thermo_row(s, p, strain(s)).c_str(), thermo);
    };
  for (long e : {profile_every, snap_every, thermo_every})
    if (e > 0) hooks.every_steps = hooks.every_steps > 0 ? std::gcd(hooks.every_steps, e) : e;
  if (p.sigma_step > 0.0) {
    r.shear = shear_incremental<D>(sim, p, hooks, r.strain_ms);
  } else {
    r.shear = run_to_ms<D>(sim, stage_limits(p, true), strain, hooks);
    r.strain_ms = strain(sim);
  }
  if (thermo) {
    if (thermo_every > 0 && sim.steps() % thermo_every != 0)
      std::fputs(thermo_row(sim, p, strain(sim)).c_str(), thermo);  // the last step
    if (std::fclose(thermo) != 0)
      throw io::ConfigError(fmt::format("error writing '{}'", opt.thermo_path));
  }
  r.outcome = r.shear.outcome;
  r.reason = r.shear.reason;
  r.y_final = G::height(sim.system(), sim.plate());
  r.plate_dx = plate_at(sim.plate(), 0) - x0;  // riverbed: 0 (no plate)
  if (G::records_flow_profile) r.flow_profile = profile.record(sim.time(), r.plate_dx);
  if (opt.measure && r.outcome == Outcome::ms) r.micro_final = measure_state<G>(sim, p);
  if (!stem.empty())
    snaps->state(stem + "_final", sim.system(), sim.plate() ? &*sim.plate() : nullptr, p,
                 to_string(r.outcome), {sim.steps(), sim.time(), r.strain_ms});
  return r;
}

}  // namespace

template <int D>
geometry::Built<D> build_packing(const Params& p, const Packing& k, double sigma) {
  if (k.dim != D || p.dim != D || k.L != p.L)
    throw io::ConfigError(
        fmt::format("packing (dim {}, L {}) does not match the parameters "
                    "(dim {}, L {})",
                    k.dim, k.L, p.dim, p.L));
  return geometry::visit_geometry(p, [&](const auto& geo) -> geometry::Built<D> {
    if constexpr (std::decay_t<decltype(geo)>::dim == D) return built_of(geo, p, k, sigma);
    throw std::logic_error("unreachable: dimension checked above");
  });
}
template geometry::Built<2> build_packing<2>(const Params&, const Packing&, double);
template geometry::Built<3> build_packing<3>(const Params&, const Packing&, double);

template <int D>
ShearSim<D> make_sim(const Params& p, const Packing& k, double sigma) {
  return ShearSim<D>(p, build_packing<D>(p, k, sigma));
}
template ShearSim<2> make_sim<2>(const Params&, const Packing&, double);
template ShearSim<3> make_sim<3>(const Params&, const Packing&, double);

const char* thermo_columns() {
  return "step,time,strain,plate_x,plate_y,plate_vx,plate_vy,grain_fmax,kinetic_energy,contacts";
}

Packing prepare(const Params& p, const Progress& progress) {
  TrialOptions opt;
  opt.progress = progress;
  return prepare(p, opt);
}

Packing prepare(const Params& p, const TrialOptions& opt) {
  return geometry::visit_geometry(p, [&](const auto& geo) { return prepare_g(geo, p, opt); });
}

StageLimits stage_limits(const Params& p, bool shear_stage) {
  StageLimits lim;
  lim.f_tol = p.f_tol;
  lim.t_max = p.t_max;
  lim.gamma_max = shear_stage ? p.gamma_max : std::numeric_limits<double>::infinity();
  lim.max_steps = p.max_steps;
  lim.max_wall_s = p.max_wall_s;
  return lim;
}

TrialResult shear(const Params& p, const Packing& packing, const Progress& progress) {
  TrialOptions opt;
  opt.progress = progress;
  return shear(p, packing, opt);
}

TrialResult shear(const Params& p, const Packing& packing, const TrialOptions& opt) {
  if (packing.dim != p.dim || packing.L != p.L)
    throw io::ConfigError(
        fmt::format("packing (dim {}, L {}) does not match the parameters "
                    "(dim {}, L {})",
                    packing.dim, packing.L, p.dim, p.L));
  const auto t0 = std::chrono::steady_clock::now();
  TrialResult r =
      geometry::visit_geometry(p, [&](const auto& geo) { return shear_g(geo, p, packing, opt); });
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() +
             packing.prep.wall_s;
  return r;
}

TrialResult run_trial(const Params& p, const Progress& progress) {
  return shear(p, prepare(p, progress), progress);
}

TrialResult run_trial(const Params& p, const TrialOptions& opt) {
  return shear(p, prepare(p, opt), opt);
}

std::string snapshot_stem(const Params& p, const std::string& dir) {
  return fmt::format("{}/{}d_L{}_seed{}_trial{}_S{:g}", dir, p.dim, p.L, p.seed, p.trial, p.sigma);
}

nlohmann::json to_json(const StageResult& s) {
  return {{"outcome", to_string(s.outcome)},
          {"reason", s.reason},
          {"steps", s.steps},
          {"time", s.time},
          {"grain_residual", s.grain_residual},
          {"plate_residual", s.plate_residual},
          {"neighbor_builds", s.neighbor_builds},
          {"wall_s", s.wall_s},
          {"max_inertial", s.max_inertial},
          {"mean_inertial", s.mean_inertial}};
}

nlohmann::json to_json(const TrialResult& r) {
  nlohmann::json j;
  j["version"] = version_string();
  j["status"] = to_string(r.outcome);
  j["censored"] = r.censored();
  j["reason"] = r.reason;
  j[r.strain_key] = r.strain_ms;
  j["y_initial"] = r.y_initial;
  j["y_final"] = r.y_final;
  j["plate_dx"] = r.plate_dx;
  j["max_grain_force"] = r.max_grain_force();
  j["max_plate_force"] = r.max_plate_force();
  j["prepare"] = to_json(r.prep);
  j["shear"] = to_json(r.shear);
  j["wall_s"] = r.wall_s;
  if (r.micro_initial) j["micro_initial"] = measure::to_json(*r.micro_initial);
  if (r.micro_final) j["micro_final"] = measure::to_json(*r.micro_final);
  if (r.flow_profile) j["flow_profile"] = to_json(*r.flow_profile);
  j["params"] = io::params_to_json(r.params);
  return j;
}

nlohmann::json strain_ms_of(const nlohmann::json& result) {
  for (const char* key : {"delta_ms", "gamma_ms"})
    if (const auto it = result.find(key); it != result.end() && it->is_number()) return *it;
  return nullptr;
}

}  // namespace ys::protocol
