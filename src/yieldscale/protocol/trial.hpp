// One trial of the simple-shear protocol (docs/protocol.md "Protocol (one trial)"):
//   1. prepare(): sparse random grains, plate load p only, integrate to MS -> Packing;
//      depends only on (seed, dim, L, trial) and the physics keys, so it serves every Sigma.
//   2. shear(): from a Packing (velocities zeroed), apply tau = Sigma p, integrate to MS again.
//   3. gamma_ms = plate x displacement / ((y_initial + y_final)/2).
// The geometry (geometry/geometries.hpp: simple shear, riverbed) supplies the systems of both
// stages, the strain measure and the height; the trial dispatches on it once.
// Riverbed (p.geometry == "riverbed", 2D; docs/protocol.md "Riverbed geometry (2D)"): prepare()
// sediments the grains under gravity g' = 1 at Sigma' = 0 (no plate) until MS; shear() applies the
// fluid force B_i v0 y_i/H, v0 = Sigma'/Gamma', until MS again, censored at t_max or when the
// mean grain displacement reaches gamma_max. TrialResult.strain_ms then holds delta_ms (its JSON
// name), the mean unwrapped x displacement of the grains between the two MS states (units D), and
// y_initial / y_final the bed height (top of the highest grain above the wall centres); plate_dx
// is 0.
#pragma once
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "yieldscale/core/version.hpp"
#include "yieldscale/geometry/simple_shear.hpp"
#include "yieldscale/io/params.hpp"
#include "yieldscale/measure/microstructure.hpp"
#include "yieldscale/protocol/flow_profile.hpp"
#include "yieldscale/protocol/shear_sim.hpp"
#include "yieldscale/protocol/stage.hpp"

namespace ys::protocol {

// A stored MS packing: enough to rebuild the system exactly (wall and plate lattices are implied).
struct Packing {
  int dim = 2;
  int L = 0;
  std::vector<double> pos;       // grain centres, dim per grain, wrapped into the box
  std::vector<double> diameter;  // per grain
  double plate_x = 0.0;          // plate lattice offset along x (unwrapped)
  double plate_y = 0.0;          // plate height above the wall (riverbed: the bed height)
  double plate_z = 0.0;          // plate lattice offset along z (3D; the plate translates freely)
  StageResult prep;              // how the preparation went

  std::size_t n_grains() const { return diameter.size(); }
};

struct TrialResult {
  Params params;
  Outcome outcome = Outcome::failed;
  std::string reason;
  // The geometry's strain measure at MS (for censored trials the strain reached, a lower bound),
  // named strain_key in the JSON: "gamma_ms" (simple shear) or "delta_ms" (riverbed: the mean
  // grain displacement). strain_ms_of() reads either from a trial's JSON.
  double strain_ms = 0.0;
  std::string strain_key = "gamma_ms";
  double y_initial = 0.0, y_final = 0.0, plate_dx = 0.0;
  StageResult prep, shear;
  double wall_s = 0.0;
  // Microstructure of the two MS packings (if measured; the final one only at MS). Typed: their
  // JSON (measure::to_json) is written only where a result leaves as text (to_json below).
  std::optional<measure::MicroRecord> micro_initial, micro_final;
  // Simple shear: the shear stage's displacement by height band (flow_profile.hpp).
  std::optional<FlowProfileRecord> flow_profile;

  bool censored() const { return outcome == Outcome::censored; }
  // The largest net force on a grain / on the plate where the trial stopped: the shear stage's
  // once it ran (or reached MS), else the preparation's (JSON max_grain_force, max_plate_force).
  double max_grain_force() const {
    return shear.steps > 0 || outcome == Outcome::ms ? shear.grain_residual : prep.grain_residual;
  }
  double max_plate_force() const {
    return shear.steps > 0 || outcome == Outcome::ms ? shear.plate_residual : prep.plate_residual;
  }
};

// Where in its stage a snapshot was taken: the step count, simulated time and strain of the
// stage's sim (the row of the --thermo CSV with the same step). A stored packing: all 0.
struct FrameInfo {
  long step = 0;
  double time = 0.0;
  double strain = 0.0;
};

// Writes a trial's snapshot files. The writers live in the snapshot room above this one
// (snapshot/trial_files.hpp: snapshot::snapshot_files(), extended XYZ + LAMMPS data), so the trial
// says what to write through this interface. A null plate: the geometry has none.
class SnapshotWriter {
 public:
  virtual ~SnapshotWriter() = default;
  // <stem>.extxyz and <stem>.data of a stored packing (rebuilt with its plate lattice).
  virtual void packing(const std::string& stem, const Packing& k, const Params& p) const = 0;
  // <stem>.extxyz and <stem>.data of the system as it is.
  virtual void state(const std::string& stem, const System<2>& sys, const dynamics::Plate<2>* plate,
                     const Params& p, const std::string& outcome, const FrameInfo& at) const = 0;
  virtual void state(const std::string& stem, const System<3>& sys, const dynamics::Plate<3>* plate,
                     const Params& p, const std::string& outcome, const FrameInfo& at) const = 0;
  // One "running" frame appended to the multi-frame extended XYZ at path.
  virtual void frame(const std::string& path, const System<2>& sys, const dynamics::Plate<2>* plate,
                     const Params& p, const FrameInfo& at) const = 0;
  virtual void frame(const std::string& path, const System<3>& sys, const dynamics::Plate<3>* plate,
                     const Params& p, const FrameInfo& at) const = 0;
};

using Progress = std::function<void(const std::string& stage, double time, double strain,
                                    double grain_residual, double plate_residual)>;

// What a trial does besides integrating: progress reports, microstructure of the initial and
// final MS packings (on by default), snapshots (extended XYZ + LAMMPS data) of the initial and
// final packings into snapshot_dir and, if snapshot_every > 0, every that many shear steps one
// frame of the multi-frame extended XYZ <stem>_trajectory.extxyz (frames in step order).
// thermo_path: a CSV time series of the shear stage, one row every thermo_every steps and at its
// start and end (columns: thermo_columns()).
// Checkpoints (protocol/checkpoint.hpp): `checkpoint` receives the state of the running stage
// about every checkpoint_every_s of wall time (stage "prepare" or "shear"); `resume`, if set,
// continues the stage it names from that state instead of from the start (bitwise the same
// result as an uninterrupted run; a checkpoint of the other stage is ignored).
struct TrialOptions {
  Progress progress;
  bool measure = true;
  std::string snapshot_dir;
  long snapshot_every = 0;
  const SnapshotWriter* snapshot_writer =
      nullptr;  // needed with snapshot_dir (snapshot::snapshot_files())
  std::string thermo_path;
  long thermo_every = 100;
  std::function<void(const Checkpoint&)> checkpoint;
  double checkpoint_every_s = 0.0;
  const Checkpoint* resume = nullptr;
};

// Columns of the thermo CSV: step, time, strain, plate position and velocity (x, y), largest
// grain net force, kinetic energy (grains and plate), contacts (grain-grain, -wall, -plate).
const char* thermo_columns();

Packing prepare(const Params& p, const Progress& progress = {});
Packing prepare(const Params& p, const TrialOptions& opt);
// The stage limits of a parameter set (f_tol, t_max, max_steps, max_wall_s; gamma_max for the
// shear stage only).
StageLimits stage_limits(const Params& p, bool shear_stage);

// The live simulation of a packing under Sigma = sigma (velocities zero, plate load
// (sigma p, -p) per area): what shear() integrates; tests and measurements use it directly.
template <int D>
ShearSim<D> make_sim(const Params& p, const Packing& packing, double sigma);
// What make_sim builds the sim from: the packing's system (and plate, body force) as its
// geometry builds it; the snapshot writers of a Packing use it too. dim and L must match.
template <int D>
geometry::Built<D> build_packing(const Params& p, const Packing& packing, double sigma);
extern template geometry::Built<2> build_packing<2>(const Params&, const Packing&, double);
extern template geometry::Built<3> build_packing<3>(const Params&, const Packing&, double);
extern template ShearSim<2> make_sim<2>(const Params&, const Packing&, double);
extern template ShearSim<3> make_sim<3>(const Params&, const Packing&, double);

// Shear strain of the plate relative to a start (x0, y0): dx / ((y0 + y)/2) (docs/protocol.md step 3).
template <int D>
double plate_strain(const ShearSim<D>& sim, double x0, double y0) {
  return geometry::SimpleShear<D>::strain(sim.plate(), 0.0, x0, y0);
}
TrialResult shear(const Params& p, const Packing& packing, const TrialOptions& opt);
TrialResult shear(const Params& p, const Packing& packing, const Progress& progress = {});
TrialResult run_trial(const Params& p, const TrialOptions& opt);
TrialResult run_trial(const Params& p, const Progress& progress = {});
// Snapshot file stem of a trial: DIR/<dim>d_L<L>_seed<seed>_trial<t>_S<sigma>.
std::string snapshot_stem(const Params& p, const std::string& dir);

nlohmann::json to_json(const StageResult& s);
nlohmann::json to_json(const TrialResult& r);
// The strain measure of a trial's JSON: "delta_ms" (riverbed) or "gamma_ms" (simple shear, and
// riverbed results written before the rename); null when neither is a number.
nlohmann::json strain_ms_of(const nlohmann::json& result);
using ys::version_string;  // core/version.hpp

}  // namespace ys::protocol
