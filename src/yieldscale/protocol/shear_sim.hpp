// The state being integrated in one stage of a trial: system, plate, neighbour list, contact law
// and integrator, plus the residuals the MS criterion reads after every step.
// One step is three passes (docs/performance.md):
//   1. first half kick + drift, with the largest displacement since the last neighbour build on
//      the fly;
//   2. (rebuild if that exceeds skin/2) one flat, branchless pass over the half list's pairs
//      storing each pair's force (contact/pair_kernel.hpp);
//   3. per particle the sum of its pair forces, with the grain's second half kick and the MS
//      residual max |F_i|^2 fused in.
// set_threads(t > 1) splits passes 1-3 over t threads with bitwise the same results.
// The sim is built from a geometry's Built (geometry/geometry.hpp): system, optional plate, body
// force. An enabled dynamics::BodyForce (riverbed) is added to each grain's contact sum in pass
// 3, so it is part of F in both half kicks and of the MS residual; then the sim also accumulates
// the mean grain x displacement (mean_displacement()). Without a plate (riverbed) plate() is
// empty and plate_residual() = 0.
// bottom_wall = "no_slip" (Params::no_slip_bottom(); the riverbed's default): a grain in contact
// with a wall particle has no tangential motion: in pass 3 its velocity and net force along x
// (and z) are set to zero, i.e. the wall supplies whatever tangential force holds it (infinite
// wall friction); the normal (y) balance is unchanged and is all that such a grain contributes to
// the MS residual.
// Wall-free simple shear (geometry periodic_shear, a Lees-Edwards box: core/box.hpp): the plate
// is the cell. Its x (and z) is the unwrapped tilt, its y the height H; it has no particles. Its
// contact force is the sum, over the pairs that cross the y boundary, of o_y times the force on
// the image partner (-dU/d(tilt, H): the force the grains exert on the image one period up), so
// it integrates exactly like a plate; after its drift the box's tilt, height and the list's image
// shifts follow, and the Verlet check adds half the change of the image shift since the build.
// The contact law is the one contact_law names (contact/contact_law.hpp), chosen at
// construction; each step resolves it once (std::visit around the force passes), so every law
// runs its own inlined instantiation of the kernel.
#pragma once
#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

#include "yieldscale/contact/contact_law.hpp"
#include "yieldscale/contact/pair_forces.hpp"  // compute_contact_forces (energies, tests)
#include "yieldscale/contact/pair_kernel.hpp"
#include "yieldscale/dynamics/body_force.hpp"
#include "yieldscale/dynamics/damped_verlet.hpp"
#include "yieldscale/geometry/geometry.hpp"
#include "yieldscale/io/params.hpp"
#include "yieldscale/neighbor/verlet_list.hpp"
#include "yieldscale/protocol/checkpoint.hpp"

namespace ys::protocol {

template <int D>
class ShearSim {
 public:
  ShearSim(const Params& p, System<D> sys, std::optional<dynamics::Plate<D>> plate,
           dynamics::BodyForce body = {})
      : sys_(std::move(sys)),
        plate_(plate),
        body_(body),
        law_(contact::make_law(p.contact_law, p.K())),
        no_slip_(p.no_slip_bottom()),
        affine_drag_(sys_.box.sheared && plate_ && p.grain_drag == "affine"),
        verlet_(p.contact_max(), p.skin, neighbor::ListLayout::engine),
        integrator_(sys_, plate_, p.dt()) {
    rebuild();
    for (auto& f : sys_.force) f = Vec<D>{};
    forces<false>();
  }
  ShearSim(const Params& p, geometry::Built<D> b)
      : ShearSim(p, std::move(b.system), b.plate, b.body) {}

  void step() {
    const Vec<D>* ref = verlet_.reference();
    double disp2 = affine_drag_ ? integrator_.kick_drift_grains_affine(sys_, ref, plate_->v,
                                                                       sys_.box.H, threads_)
                                : integrator_.kick_drift_grains(sys_, ref, threads_);
    if (plate_) disp2 = std::max(disp2, integrator_.kick_drift_plate(sys_, *plate_, ref));
    if (cell()) disp2 = follow_cell(disp2);
    if (body_.enabled) {
      // Mean x displacement of the grains: x moved by dt v(t+dt/2) this step. A sum over all
      // grains, so invariant under the spatial sort and the wrapping at rebuilds.
      double s = 0.0;
      for (std::size_t i = 0; i < sys_.n_grains; ++i) s += sys_.vel[i][0];
      if (sys_.n_grains > 0) mean_dx_ += integrator_.dt() * s / static_cast<double>(sys_.n_grains);
    }
    if (verlet_.exceeds_skin(disp2)) rebuild();
    forces<true>();
    time_ += integrator_.dt();
    ++steps_;
  }

  // Threads inside this one system (default 1: campaigns run one trial per thread). Any count
  // gives bitwise the same trajectory (contact/pair_kernel.hpp); used by bench/bulk_scaling.
  void set_threads(int threads) {
    threads_ = std::max(1, threads);
    prepare_kernel();
  }
  int threads() const { return threads_; }

  // Forces pass A's path (contact/pair_kernel.hpp; tests and benchmarks): same trajectory.
  void set_pass_a(contact::PassA path) {
    kernel_.set_pass_a(path);
    prepare_kernel();
  }
  bool pass_a_batched() const { return kernel_.batched(); }
  // The vector width of pass A's batched stage (contact/spring_law_batch.hpp; default
  // contact::simd_default(), i.e. the CPU's widest or YS_SIMD): tests and benchmarks. Any width
  // gives the same trajectory.
  void set_simd(contact::SimdWidth w) {
    kernel_.set_simd(w);
    prepare_kernel();
  }
  contact::SimdWidth simd() const { return kernel_.simd(); }

  // MS residuals (docs/protocol.md): largest grain net force; plate net force per D^(d-1) of
  // plate area (= per plate particle of a touching lattice; docs/boundaries.md), so the
  // criterion does not change with the plate's particle spacing.
  double grain_residual() const { return std::sqrt(grain_fmax2_); }
  double plate_residual() const {
    if (!plate_ || (sys_.n_plate() == 0 && !cell())) return 0.0;  // riverbed: no plate
    return norm(plate_->net_force()) / plate_->area;
  }
  // Mean unwrapped x displacement of the grains since construction (only with a body force).
  double mean_displacement() const { return mean_dx_; }
  const dynamics::BodyForce& body_force() const { return body_; }
  double min_gap_ratio() const { return min_gap_ratio_; }

  System<D>& system() { return sys_; }
  const System<D>& system() const { return sys_; }
  // The rigid plate, if the geometry has one.
  std::optional<dynamics::Plate<D>>& plate() { return plate_; }
  const std::optional<dynamics::Plate<D>>& plate() const { return plate_; }
  // Whether the plate is the wall-free cell (periodic_shear).
  bool cell() const { return sys_.box.sheared && plate_.has_value(); }
  // Kinetic energy the Lees-Edwards velocity remaps added, and how many there were (tests).
  double remap_work() const { return remap_work_; }
  long n_remaps() const { return n_remaps_; }
  const contact::ContactLaw& law() const { return law_; }
  const neighbor::VerletList<D>& verlet() const { return verlet_; }
  double time() const { return time_; }
  long steps() const { return steps_; }
  double dt() const { return integrator_.dt(); }

  // The integrator and neighbour state as a Checkpoint (protocol/checkpoint.hpp; stage and book
  // are the caller's).
  Checkpoint save() const {
    Checkpoint c;
    c.dim = D;
    const std::size_t n = sys_.size();
    const Vec<D>* ref = verlet_.reference();
    c.pos.resize(n * D);
    c.ref.resize(n * D);
    c.vel.resize(n * D);
    for (std::size_t i = 0; i < n; ++i)
      for (int a = 0; a < D; ++a) {
        c.pos[i * D + a] = sys_.pos[i][a];
        c.ref[i * D + a] = ref[i][a];
        c.vel[i * D + a] = sys_.vel[i][a];
      }
    for (int a = 0; a < D; ++a) {
      c.plate_x[a] = plate_ ? plate_->x[a] : 0.0;
      c.plate_v[a] = plate_ ? plate_->v[a] : 0.0;
      c.plate_ref[a] = cell_ref_[a];
    }
    c.time = time_;
    c.mean_dx = mean_dx_;
    c.steps = steps_;
    c.n_builds = verlet_.n_builds();
    return c;
  }

  // Continues from a Checkpoint of a sim built the same way (same parameters and particles):
  // the list is rebuilt from the positions of the last build (the grain sort of sorted positions
  // is the identity, so it is the very list in use then), then positions, velocities, plate and
  // counters are set and the forces recomputed from them; the next step() is bitwise the step
  // the checkpointed run took.
  void restore(const Checkpoint& c) {
    const std::size_t n = sys_.size();
    if (c.dim != D || c.n_particles() != n)
      throw std::runtime_error("checkpoint does not match this system (dimension or particles)");
    for (std::size_t i = 0; i < n; ++i)
      for (int a = 0; a < D; ++a) {
        sys_.pos[i][a] = c.ref[i * D + a];
        sys_.vel[i][a] = 0.0;
      }
    if (cell())  // the cell as it was at the last build
      for (int a = 0; a < D; ++a) plate_->x[a] = c.plate_ref[a];
    rebuild();
    verlet_.set_n_builds(c.n_builds);
    for (std::size_t i = 0; i < n; ++i)
      for (int a = 0; a < D; ++a) {
        sys_.pos[i][a] = c.pos[i * D + a];
        sys_.vel[i][a] = c.vel[i * D + a];
      }
    if (plate_)
      for (int a = 0; a < D; ++a) {
        plate_->x[a] = c.plate_x[a];
        plate_->v[a] = c.plate_v[a];
      }
    time_ = c.time;
    mean_dx_ = c.mean_dx;
    steps_ = c.steps;
    if (cell()) follow_cell(0.0);
    forces<false>();
  }

 private:
  void rebuild() {
    if (cell()) remap_crossing_grains();
    if (cell()) {  // fold the tilt, remember the cell as built
      cell_ref_ = plate_->x;
      const double L = sys_.box.L;
      fold_x_ = L * std::nearbyint(plate_->x[0] / L);
      if constexpr (D == 3) fold_z_ = L * std::nearbyint(plate_->x[2] / L);
      set_box_from_cell();
    }
    verlet_.rebuild(sys_);
    if (cell()) list_crossing_pairs();
    prepare_kernel();
  }

  // Lees-Edwards: a grain that left through the top (bottom) comes back as its image one period
  // down (up), at x - tilt and with velocity v - V (v + V), V the cell's velocity, so the
  // image trajectory stays continuous; Box::wrap in the rebuild then moves the position. The
  // kinetic energy this changes is summed (remap_work(), for the energy test).
  void remap_crossing_grains() {
    for (std::size_t i = 0; i < sys_.n_grains; ++i) {
      const double n = sys_.box.y_periods(sys_.pos[i][1]);  // as Box::wrap will move it
      if (n == 0.0) continue;
      const Vec<D> v0 = sys_.vel[i];
      sys_.vel[i] -= plate_->v * n;
      remap_work_ += 0.5 * sys_.mass[i] * (norm2(sys_.vel[i]) - norm2(v0));
      ++n_remaps_;
    }
  }

  // The box's tilt and height from the cell's (unwrapped tilt less the fold of the last build).
  void set_box_from_cell() {
    sys_.box.tilt_x = plate_->x[0] - fold_x_;
    sys_.box.H = plate_->x[1];
    if constexpr (D == 3) sys_.box.tilt_z = plate_->x[2] - fold_z_;
  }
  // After the cell's drift: box and image shifts follow; returns the squared displacement the
  // Verlet check reads, (max grain displacement + |image shift change| / 2)^2, so no crossing
  // pair closer than its contact distance is missed (relative motion <= 2 d + |ds| <= skin).
  double follow_cell(double disp2) {
    set_box_from_cell();
    verlet_.set_shifts(sys_.box);
    const double ds = norm(plate_->x - cell_ref_);
    const double d = std::sqrt(disp2) + 0.5 * ds;
    return d * d;
  }
  // The pairs of the list across the y boundary, with their y offset (the cell's force).
  void list_crossing_pairs() {
    const auto& nl = verlet_.list();
    crossing_.clear();
    for (std::size_t k = 0; k < nl.n_pairs(); ++k) {
      const int oy = neighbor::NeighborList<D>::y_offset(nl.image[k]);
      if (oy != 0) crossing_.push_back({static_cast<std::uint32_t>(k), oy});
    }
  }
  // The cell's contact force: sum over crossing pairs of o_y times the force on the partner's
  // image (pass A stores the force on j, in pair order: the same sum for any thread count).
  Vec<D> cell_contact_force() const {
    const Vec<D>* fv = kernel_.pair_force();
    Vec<D> f{};
    for (const auto& c : crossing_) f += fv[c.k] * static_cast<double>(c.oy);
    return f;
  }
  // The kernel's per-pair data for the current list (after a rebuild, or a new thread count or
  // pass-A path).
  void prepare_kernel() {
    kernel_.prepare(verlet_.list(), sys_.diameter.data(), sys_.size(), threads_);
  }

  // Contact forces of every particle, with (Kick) each grain's second half kick and the MS
  // residual fused into the per-particle sum (contact/pair_kernel.hpp): pass A per pair, pass B
  // per particle, either split over threads without changing any addition.
  template <bool Kick>
  void forces() {
    std::visit(
        [this](const auto& law) {
          if (affine_drag_) forces<Kick, true>(law);  // the wall-free cell's affine drag
          else forces<Kick, false>(law);
        },
        law_);
  }
  template <bool Kick, bool Affine, class Law>
  void forces(const Law& law) {
    const auto& nl = verlet_.list();
    const Vec<D>* pos = sys_.pos.data();
    Vec<D>* frc = sys_.force.data();
    Vec<D>* vel = sys_.vel.data();
    const double* mass = sys_.mass.data();
    const double* drag = sys_.drag.data();
    const dynamics::BodyForce body = body_;
    const std::size_t n_grains = sys_.n_grains;
    const std::uint32_t* off = nl.offset.data();
    auto fold = contact::PairKernel<D>::max_nan_sticky;  // NaN sticks
    const long n = static_cast<long>(sys_.size());
    double fmax2 = 0.0, min_ratio = 1.0;
    const bool no_slip = no_slip_;
    const Vec<D> grad = Affine ? plate_->v * (1.0 / sys_.box.H) : Vec<D>{};
    // Pass B's end for particle i, whose contact forces sum to fc: the physics of one grain, in
    // order, fused into the sum so F is not read back from memory (docs/performance.md, which
    // also says why the lambda captures by value). Returns |F_i|^2 for the MS residual.
    auto finish = [=, this](std::size_t i, const Vec<D>& fc) {
      if (i >= n_grains) {  // wall and plate particles: the contact force (the plate sums it)
        frc[i] = fc;
        return 0.0;
      }
      Vec<D> f = body.enabled ? fc + body.at<D>(mass[i], drag[i], pos[i]) : fc;  // 1. body force
      if (no_slip) hold_if_on_wall(i, vel[i], f);  // 2. the bottom wall's boundary condition
      frc[i] = f;                                  // 3. F(t + dt)
      // 4. the second half kick (not in the first force pass of a stage; the wall-free cell's
      // affine drag relative to u(y) = V y / H); 5. the MS residual.
      if constexpr (Kick && Affine)
        return integrator_.kick_grain_affine(i, vel[i], f, grad * pos[i][1]);
      return Kick ? integrator_.kick_grain(i, vel[i], f) : norm2(f);
    };
    if (threads_ <= 1) {  // the default path (campaign threads): no OpenMP region
      // Large systems go by blocks of rows: pass A on the block's pairs, then pass B on its
      // particles (their pairs all lie in rows up to theirs), so the pair forces are summed
      // while still in cache. Small ones (all in cache anyway) take one block.
      const long block =
          n > static_cast<long>(contact::PairKernel<D>::in_cache_max) ? 2048 : std::max(n, 1L);
      for (long b0 = 0; b0 < n; b0 += block) {
        const long b1 = std::min(n, b0 + block);
        min_ratio = std::min(min_ratio, kernel_.evaluate_pairs(pos, nl, law, off[b0], off[b1]));
        fmax2 = fold(fmax2, kernel_.sum_forces(nl, b0, b1, finish));
      }
    } else {
      min_ratio = kernel_.evaluate(pos, nl, law, threads_);
#pragma omp parallel num_threads(threads_)
      {
#if defined(_OPENMP)
        const long t = omp_get_thread_num(), nt = omp_get_num_threads();
#else
        const long t = 0, nt = 1;
#endif
        const long chunk = (n + nt - 1) / nt;
        const long p0 = std::min(n, t * chunk), p1 = std::min(n, p0 + chunk);
        const double m = p0 < p1 ? kernel_.sum_forces(nl, p0, p1, finish) : 0.0;
#pragma omp critical(ys_fmax)
        fmax2 = fold(m, fmax2);
      }
    }
    grain_fmax2_ = fmax2;
    min_gap_ratio_ = min_ratio;
    if (plate_) {
      if (cell()) plate_->f_contact = cell_contact_force();
      else plate_->gather_contact_force(sys_);
      if constexpr (Kick) integrator_.kick_plate(*plate_);
    }
  }

  // bottom_wall = "no_slip": grain i touches a wall particle when a pair of its row (walls come
  // after the grains, so grain-wall pairs are in the grain's row) with a wall particle carries a
  // force (pass A stores exact zeros for non-contacts). Then no tangential velocity or force.
  void hold_if_on_wall(std::size_t i, Vec<D>& v, Vec<D>& f) const {
    const auto& nl = verlet_.list();
    const Vec<D>* fv = kernel_.pair_force();
    for (std::uint32_t k = nl.offset[i]; k < nl.offset[i + 1]; ++k) {
      const std::uint32_t j = nl.j[k];
      if (j >= sys_.wall_begin && j < sys_.plate_begin && norm2(fv[k]) > 0.0) {
        for (int a = 0; a < D; ++a)
          if (a != 1) v[a] = f[a] = 0.0;
        return;
      }
    }
  }

  System<D> sys_;
  std::optional<dynamics::Plate<D>> plate_;
  dynamics::BodyForce body_;
  contact::ContactLaw law_;
  bool no_slip_ = false;
  bool affine_drag_ = false;  // periodic_shear with grain_drag = "affine": -B (v - u(y))
  neighbor::VerletList<D> verlet_;
  dynamics::DampedVerlet<D> integrator_;
  contact::PairKernel<D> kernel_;
  int threads_ = 1;
  double grain_fmax2_ = 0.0;
  double min_gap_ratio_ = 1.0;
  double time_ = 0.0;
  double mean_dx_ = 0.0;
  long steps_ = 0;
  // The wall-free cell (cell()): its state at the last build, the fold of its tilt then, the
  // pairs across the y boundary.
  struct Crossing {
    std::uint32_t k;
    int oy;
  };
  Vec<D> cell_ref_{};
  double remap_work_ = 0.0;
  long n_remaps_ = 0;
  double fold_x_ = 0.0, fold_z_ = 0.0;
  std::vector<Crossing> crossing_;
};

}  // namespace ys::protocol
