// The simulation cell: periodic with length L in x (and z in 3D), open in y (the loading
// direction, bounded by the wall and the plate). docs/protocol.md "Simple-shear geometry".
// `bulk` makes y periodic too (a cube of side L without wall or plate: benchmarks and bulk
// studies); the shear geometry never sets it.
#pragma once
#include <cmath>

#include "yieldscale/core/vec.hpp"

namespace ys {

template <int D>
struct Box {
  double L = 10.0;  // periodic length in x (and z)

  bool bulk = false;  // y periodic as well

  static constexpr bool periodic(int axis) { return axis != 1; }
  bool is_periodic(int axis) const { return periodic(axis) || bulk; }

  // Wraps the periodic coordinates of p into [0, L); returns the image shift applied, so an
  // unwrapped coordinate can be kept by the caller.
  Vec<D> wrap(Vec<D>& p) const {
    Vec<D> shift{};
    for (int a = 0; a < D; ++a) {
      if (!is_periodic(a)) continue;
      const double n = std::floor(p[a] / L);
      if (n != 0.0) {
        p[a] -= n * L;
        shift[a] = n * L;
        if (p[a] >= L) p[a] -= L;  // guards p = -tiny -> p = L after rounding
      }
    }
    return shift;
  }

  // Minimum-image separation b - a (valid when |b - a| < L/2 along the periodic axes after
  // rounding; the neighbour lists store explicit image shifts instead and do not rely on this).
  Vec<D> min_image(const Vec<D>& a, const Vec<D>& b) const {
    Vec<D> d = b - a;
    for (int k = 0; k < D; ++k)
      if (is_periodic(k)) d[k] -= L * std::nearbyint(d[k] / L);
    return d;
  }
};

}  // namespace ys
