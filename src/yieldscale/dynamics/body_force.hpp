// Position-dependent body force of the riverbed (docs/protocol.md "Riverbed geometry (2D)"; paper
// App. A.2), in the units g' = 1, B = Gamma', v0 = Sigma'/Gamma':
//   b_i = -m_i g' y_hat + B_i v0 (y_i / H) x_hat,   H = 5 D, y_i = height above the wall centres.
// The fluid's origin y0 (key fluid_origin, 0 by default) moves the profile's zero:
// B_i v0 max(y_i - y0, 0) / H. With y0 = 0 the force is the expression above to the last bit.
// The fluid drag -B_i v_i is the integrator's own (implicit) drag, so b_i is the fluid force on
// grain i at rest. ShearSim adds b_i to every grain's contact sum, so it enters both half kicks
// and the MS residual ("gravity and the fluid force at rest count in the MS force balance").
// Disabled (the default) it adds nothing and the simple-shear path is unchanged.
#pragma once
#include "yieldscale/core/vec.hpp"

namespace ys::dynamics {

struct BodyForce {
  bool enabled = false;
  double gravity = 0.0;   // g'
  double gradient = 0.0;  // v0 / H: fluid velocity per unit height
  double origin = 0.0;    // y0: height where the fluid is at rest

  // Riverbed body force for Sigma' (g' = 1 unless told otherwise).
  static BodyForce riverbed(double v0, double H, double y0 = 0.0, double g = 1.0) {
    return BodyForce{true, g, v0 / H, y0};
  }

  // b_i for a grain of mass m and drag coefficient b at position x (x[1] = height above the wall).
  template <int D>
  Vec<D> at(double m, double b, const Vec<D>& x) const {
    Vec<D> f{};
    f[0] = origin == 0.0   ? b * gradient * x[1]
           : x[1] > origin ? b * gradient * (x[1] - origin)
                           : 0.0;
    f[1] = -m * gravity;
    return f;
  }
};

}  // namespace ys::dynamics
