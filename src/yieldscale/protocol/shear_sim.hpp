// The state being integrated in one stage of a trial: system, plate, neighbour list, contact law
// and integrator, plus the residuals the MS criterion reads after every step.
// One step is two passes over the particles (docs/performance.md):
//   1. first half kick + drift + clearing F, with the largest displacement since the last
//      neighbour build on the fly;
//   2. (rebuild if that exceeds skin/2) the half-list force loop, with grain i's second half kick
//      and its MS residual |F_i|^2 fused in right after row i (its force is final there).
#pragma once
#include <algorithm>
#include <cmath>

#include "yieldscale/contact/linear_spring.hpp"
#include "yieldscale/contact/pair_forces.hpp"
#include "yieldscale/dynamics/damped_verlet.hpp"
#include "yieldscale/io/params.hpp"
#include "yieldscale/neighbor/verlet_list.hpp"

namespace ys::protocol {

template <int D>
class ShearSim {
 public:
  ShearSim(const Params& p, System<D> sys, dynamics::Plate<D> plate)
      : sys_(std::move(sys)),
        plate_(plate),
        law_{p.K()},
        verlet_(p.ratio() > 1.0 ? p.ratio() : 1.0, p.skin, neighbor::ListLayout::engine),
        integrator_(sys_, plate_, p.dt()) {
    verlet_.rebuild(sys_);
    for (auto& f : sys_.force) f = Vec<D>{};
    forces<false>();
  }

  void step() {
    const Vec<D>* ref = verlet_.reference();
    const double disp2 = std::max(integrator_.kick_drift_grains(sys_, ref),
                                  integrator_.kick_drift_plate(sys_, plate_, ref));
    if (verlet_.exceeds_skin(disp2)) verlet_.rebuild(sys_);
    forces<true>();
    time_ += integrator_.dt();
    ++steps_;
  }

  // MS residuals (PROTOCOL.md): largest grain net force; plate net force per plate particle.
  double grain_residual() const { return std::sqrt(grain_fmax2_); }
  double plate_residual() const {
    return norm(plate_.net_force()) / static_cast<double>(sys_.n_plate());
  }
  double min_gap_ratio() const { return min_gap_ratio_; }

  System<D>& system() { return sys_; }
  const System<D>& system() const { return sys_; }
  dynamics::Plate<D>& plate() { return plate_; }
  const dynamics::Plate<D>& plate() const { return plate_; }
  const contact::LinearSpring& law() const { return law_; }
  const neighbor::VerletList<D>& verlet() const { return verlet_; }
  double time() const { return time_; }
  long steps() const { return steps_; }
  double dt() const { return integrator_.dt(); }

 private:
  // Contact forces of every particle (grain forces arrive cleared); with Kick, each grain's
  // second half kick fused in.
  template <bool Kick>
  void forces() {
    const auto& nl = verlet_.list();
    const Vec<D>* pos = sys_.pos.data();
    const double* dia = sys_.diameter.data();
    Vec<D>* frc = sys_.force.data();
    Vec<D>* vel = sys_.vel.data();
    const std::size_t n_grains = sys_.n_grains, n = sys_.size();
    for (std::size_t i = n_grains; i < n; ++i) frc[i] = Vec<D>{};
    double fmax2 = 0.0, min_ratio2 = 1.0;
    for (std::size_t i = 0; i < n_grains; ++i) {
      const Vec<D> f = frc[i] + contact::row_force(i, pos, dia, frc, nl, law_, min_ratio2);
      frc[i] = f;
      const double f2 = Kick ? integrator_.kick_grain(i, vel[i], f) : norm2(f);
      fmax2 = (f2 > fmax2 || f2 != f2) ? f2 : fmax2;  // a NaN sticks, so failures are seen
    }
    for (std::size_t i = n_grains; i < n; ++i)  // wall and plate rows: grain partners only
      frc[i] += contact::row_force(i, pos, dia, frc, nl, law_, min_ratio2);
    grain_fmax2_ = fmax2;
    min_gap_ratio_ = std::sqrt(min_ratio2);
    plate_.gather_contact_force(sys_);
    if constexpr (Kick) integrator_.kick_plate(plate_);
  }

  System<D> sys_;
  dynamics::Plate<D> plate_;
  contact::LinearSpring law_;
  neighbor::VerletList<D> verlet_;
  dynamics::DampedVerlet<D> integrator_;
  double grain_fmax2_ = 0.0;
  double min_gap_ratio_ = 1.0;
  double time_ = 0.0;
  long steps_ = 0;
};

}  // namespace ys::protocol
