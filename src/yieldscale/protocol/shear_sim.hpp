// The state being integrated in one stage of a trial: system, plate, neighbour list, contact law
// and integrator, plus the residuals the MS criterion reads after every step.
#pragma once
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
        verlet_(p.ratio() > 1.0 ? p.ratio() : 1.0, p.skin),
        integrator_(sys_, plate_, p.dt()) {
    verlet_.rebuild(sys_);
    update_forces();
    grain_fmax2_ = 0.0;
    for (std::size_t i = 0; i < sys_.n_grains; ++i) {
      const double f2 = norm2(sys_.force[i]);
      grain_fmax2_ = (f2 > grain_fmax2_ || f2 != f2) ? f2 : grain_fmax2_;
    }
  }

  void step() {
    integrator_.kick_drift(sys_, plate_);
    verlet_.update(sys_);
    update_forces();
    grain_fmax2_ = integrator_.kick(sys_, plate_);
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
  void update_forces() {
    const auto st = contact::compute_contact_forces(sys_, verlet_.list(), law_);
    min_gap_ratio_ = st.min_gap_ratio;
    plate_.gather_contact_force(sys_);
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
