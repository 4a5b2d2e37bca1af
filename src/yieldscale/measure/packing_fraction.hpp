// Packing fraction of an MS packing (docs/protocol.md): phi_ms = grain volume / (L^(d-1) H), H the
// plate height above the wall centres (the plate's y coordinate; the wall sits at y = 0).
#pragma once
#include "yieldscale/core/sphere.hpp"
#include "yieldscale/core/system.hpp"

namespace ys::measure {

using ys::sphere_volume;  // core/sphere.hpp

// Sum of grain volumes of sys (grains only).
template <int D>
double grain_volume(const System<D>& sys);

// The reference volume V = L^(d-1) H used by phi_ms and the stress tensor.
template <int D>
double cell_volume(const System<D>& sys, double H);

template <int D>
double packing_fraction(const System<D>& sys, double H);

extern template double grain_volume<2>(const System<2>&);
extern template double grain_volume<3>(const System<3>&);
extern template double cell_volume<2>(const System<2>&, double);
extern template double cell_volume<3>(const System<3>&, double);
extern template double packing_fraction<2>(const System<2>&, double);
extern template double packing_fraction<3>(const System<3>&, double);

}  // namespace ys::measure
