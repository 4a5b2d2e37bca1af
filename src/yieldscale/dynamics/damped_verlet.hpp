// Velocity Verlet with linear drag -B v, drag explicit in the first and implicit in the second
// half kick (docs/protocol.md "Integration"); second order in dt, exact energy decay rate B/m for a
// free particle to O(dt^2):
//   v(t+dt/2) = v(t) (1 - dt B/2m) + (dt/2m) F(t)
//   x(t+dt)   = x(t) + dt v(t+dt/2)
//   v(t+dt)   = (v(t+dt/2) + (dt/2m) F(t+dt)) / (1 + dt B/2m)
// Grains integrate individually; plate particles move rigidly with the Plate. Wall particles
// never move. Per-particle coefficients are precomputed once (no division per step). The step is
// split into pieces so ShearSim can fuse them with the neighbour check and the force loop
// (docs/performance.md). A geometry without plate (riverbed) has no plate to integrate.
#pragma once
#include <algorithm>
#include <optional>
#include <vector>

#include "yieldscale/dynamics/plate.hpp"

namespace ys::dynamics {

template <int D>
class DampedVerlet {
 public:
  DampedVerlet(const System<D>& sys, const std::optional<Plate<D>>& plate, double dt) : dt_(dt) {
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
    if (plate) {
      const double hp = 0.5 * dt * plate->drag / plate->mass;
      plate_explicit_ = 1.0 - hp;
      plate_kick_ = 0.5 * dt / plate->mass;
      plate_implicit_ = 1.0 / (1.0 + hp);
    }
  }

  double dt() const { return dt_; }

  // First half kick with F(t) and the drift of the grains (the force pass then overwrites F;
  // threads > 1 splits the loop, bitwise the same result). Returns the largest squared
  // displacement from ref (the positions at the last neighbour build), so the Verlet-list check
  // costs no pass of its own.
  double kick_drift_grains(System<D>& sys, const Vec<D>* ref, int threads = 1) const {
    Vec<D>* pos = sys.pos.data();
    Vec<D>* vel = sys.vel.data();
    const Vec<D>* frc = sys.force.data();
    const double* ex = explicit_.data();
    const double* kk = kick_.data();
    const long n = static_cast<long>(sys.n_grains);
    const double dt = dt_;  // a local: the stores to pos and vel could alias the member
    // always_inline: a call per grain otherwise, whenever the translation unit has grown past
    // GCC's inlining budget (it happened when ShearSim gained a second contact law: -8 %).
    auto body = [&](long i, double& disp2) __attribute__((always_inline)) {
      const Vec<D> v = vel[i] * ex[i] + frc[i] * kk[i];
      vel[i] = v;
      pos[i] += v * dt;
      const double d2 = norm2(pos[i] - ref[i]);
      disp2 = d2 > disp2 ? d2 : disp2;
    };
    double disp2 = 0.0;
    if (threads <= 1) {  // the default path (campaign threads): no OpenMP region
      // Two running maxima (grains even and odd; docs/performance.md); the maximum is the same
      // (ignoring NaN either way).
      double odd = 0.0;
      long i = 0;
      for (; i + 1 < n; i += 2) {
        body(i, disp2);
        body(i + 1, odd);
      }
      if (i < n) body(i, disp2);
      disp2 = odd > disp2 ? odd : disp2;
    } else {
#pragma omp parallel for schedule(static) num_threads(threads) reduction(max : disp2)
      for (long i = 0; i < n; ++i) body(i, disp2);
    }
    return disp2;
  }

  // The same with the drag relative to the affine flow of the wall-free cell (periodic_shear):
  // -B (v - u(y)), u(y) = V y / H (V the cell's velocity: tilt rate, height rate), so
  //   v(t+dt/2) = u + (v(t) - u)(1 - dt B/2m) + (dt/2m) F(t).
  // u is continuous across the Lees-Edwards boundary (u(H) - u(0) = V, the image's velocity),
  // so the drag is the same for a grain and its image (docs/protocol.md "Wall-free simple shear").
  double kick_drift_grains_affine(System<D>& sys, const Vec<D>* ref, const Vec<D>& V, double H,
                                  int threads = 1) const {
    Vec<D>* pos = sys.pos.data();
    Vec<D>* vel = sys.vel.data();
    const Vec<D>* frc = sys.force.data();
    const double* ex = explicit_.data();
    const double* kk = kick_.data();
    const long n = static_cast<long>(sys.n_grains);
    const double dt = dt_;
    const Vec<D> grad = V * (1.0 / H);
    double disp2 = 0.0;
#pragma omp parallel for schedule(static) num_threads(threads) reduction(max \
                                                                         : disp2) if (threads > 1)
    for (long i = 0; i < n; ++i) {
      const Vec<D> u = grad * pos[i][1];
      const Vec<D> v = u + (vel[i] - u) * ex[i] + frc[i] * kk[i];
      vel[i] = v;
      pos[i] += v * dt;
      const double d2 = norm2(pos[i] - ref[i]);
      disp2 = d2 > disp2 ? d2 : disp2;
    }
    return disp2;
  }

  // The plate's first half kick and drift; moves its particles rigidly. Returns their largest
  // squared displacement from ref.
  double kick_drift_plate(System<D>& sys, Plate<D>& plate, const Vec<D>* ref) const {
    plate.v = plate.v * plate_explicit_ + plate.net_force() * plate_kick_;
    const Vec<D> dx = plate.v * dt_;
    plate.x += dx;
    double disp2 = 0.0;
    for (std::size_t k = sys.plate_begin; k < sys.size(); ++k) {
      sys.pos[k] += dx;
      disp2 = std::max(disp2, norm2(sys.pos[k] - ref[k]));
    }
    return disp2;
  }

  // Second half kick of grain i with F(t+dt) = f; returns |f|^2 for the MS residual.
  double kick_grain(std::size_t i, Vec<D>& v, const Vec<D>& f) const {
    v = (v + f * kick_[i]) * implicit_[i];
    return norm2(f);
  }

  // The second half kick relative to the affine flow u at the grain (see
  // kick_drift_grains_affine): v = u + (v(t+dt/2) - u + (dt/2m) F) / (1 + dt B/2m).
  double kick_grain_affine(std::size_t i, Vec<D>& v, const Vec<D>& f, const Vec<D>& u) const {
    v = u + (v - u + f * kick_[i]) * implicit_[i];
    return norm2(f);
  }

  void kick_plate(Plate<D>& plate) const {
    plate.v = (plate.v + plate.net_force() * plate_kick_) * plate_implicit_;
  }

 private:
  double dt_;
  std::vector<double> explicit_, kick_, implicit_;
  double plate_explicit_ = 1.0, plate_kick_ = 0.0, plate_implicit_ = 1.0;
};

}  // namespace ys::dynamics
