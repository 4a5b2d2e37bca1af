// Volume (area in 2D) of a d-sphere of diameter d: the grain volume of the sparse start
// (geometry) and of the packing fraction (measure).
#pragma once
#include <numbers>

namespace ys {

inline double sphere_volume(int dim, double d) {
  return dim == 2 ? std::numbers::pi / 4.0 * d * d : std::numbers::pi / 6.0 * d * d * d;
}

}  // namespace ys
