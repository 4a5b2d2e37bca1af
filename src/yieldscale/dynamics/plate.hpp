// The stress-controlled top plate: a rigid body made of the system's plate particles, translating
// in every direction, no rotation (docs/protocol.md; App. A, Eq. "Wall Motion"):
//   M a = sum_contacts F + F_ext - B_plate v,   M = m L^(d-1), B_plate = B L^(d-1),
//   F_ext = (tau x_hat - p y_hat) L^(d-1).
#pragma once
#include "yieldscale/core/system.hpp"

namespace ys::dynamics {

template <int D>
struct Plate {
  Vec<D> x{};  // unwrapped position of the plate (x: displacement; y: height above wall)
  Vec<D> v{};
  Vec<D> f_contact{};  // sum of contact forces on the plate particles
  Vec<D> f_ext{};
  double mass = 1.0;
  double drag = 1.0;
  double area = 1.0;  // L^(d-1): the MS criterion's plate force is per D^(d-1) of this area

  Vec<D> net_force() const { return f_contact + f_ext; }

  // Sets f_ext for the applied load per area (tau along x, p along -y) over area L^(d-1).
  void set_load(double tau, double p, double over_area) {
    f_ext = Vec<D>{};
    f_ext[0] = tau * over_area;
    f_ext[1] = -p * over_area;
  }

  void gather_contact_force(const System<D>& sys) {
    Vec<D> s{};
    for (std::size_t k = sys.plate_begin; k < sys.size(); ++k) s += sys.force[k];
    f_contact = s;
  }
};

}  // namespace ys::dynamics
