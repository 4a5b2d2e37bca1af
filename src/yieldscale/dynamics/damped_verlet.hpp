// Velocity Verlet with linear drag -B v, drag explicit in the first and implicit in the second
// half kick (PROTOCOL.md "Integration"); second order in dt, exact energy decay rate B/m for a
// free particle to O(dt^2):
//   v(t+dt/2) = v(t) (1 - dt B/2m) + (dt/2m) F(t)
//   x(t+dt)   = x(t) + dt v(t+dt/2)
//   v(t+dt)   = (v(t+dt/2) + (dt/2m) F(t+dt)) / (1 + dt B/2m)
// Grains integrate individually; plate particles move rigidly with the Plate. Wall particles
// never move. Per-particle coefficients are precomputed once (no division per step).
#pragma once
#include <vector>

#include "yieldscale/dynamics/plate.hpp"

namespace ys::dynamics {

template <int D>
class DampedVerlet {
 public:
  DampedVerlet(const System<D>& sys, const Plate<D>& plate, double dt) : dt_(dt) {
    const std::size_t n = sys.n_grains;
    explicit_.resize(n);
    kick_.resize(n);
    implicit_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      const double h = 0.5 * dt * sys.drag[i] / sys.mass[i];
      explicit_[i] = 1.0 - h;
      kick_[i] = 0.5 * dt / sys.mass[i];
      implicit_[i] = 1.0 / (1.0 + h);
    }
    const double hp = 0.5 * dt * plate.drag / plate.mass;
    plate_explicit_ = 1.0 - hp;
    plate_kick_ = 0.5 * dt / plate.mass;
    plate_implicit_ = 1.0 / (1.0 + hp);
  }

  double dt() const { return dt_; }

  // First half kick with F(t) and the drift.
  void kick_drift(System<D>& sys, Plate<D>& plate) const {
    const std::size_t n = sys.n_grains;
    for (std::size_t i = 0; i < n; ++i) {
      Vec<D>& v = sys.vel[i];
      v = v * explicit_[i] + sys.force[i] * kick_[i];
      sys.pos[i] += v * dt_;
    }
    plate.v = plate.v * plate_explicit_ + plate.net_force() * plate_kick_;
    const Vec<D> dx = plate.v * dt_;
    plate.x += dx;
    for (std::size_t k = sys.plate_begin; k < sys.size(); ++k) sys.pos[k] += dx;
  }

  // Second half kick with F(t+dt). Returns the largest squared net force on a grain (the MS
  // residual comes for free here).
  double kick(System<D>& sys, Plate<D>& plate) const {
    const std::size_t n = sys.n_grains;
    double fmax2 = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      Vec<D>& v = sys.vel[i];
      const Vec<D>& f = sys.force[i];
      v = (v + f * kick_[i]) * implicit_[i];
      const double f2 = norm2(f);
      fmax2 = (f2 > fmax2 || f2 != f2) ? f2 : fmax2;  // a NaN sticks, so failures are seen
    }
    plate.v = (plate.v + plate.net_force() * plate_kick_) * plate_implicit_;
    return fmax2;
  }

 private:
  double dt_;
  std::vector<double> explicit_, kick_, implicit_;
  double plate_explicit_ = 1.0, plate_kick_ = 0.0, plate_implicit_ = 1.0;
};

}  // namespace ys::dynamics
