// The simulation cell: periodic with length L in x (and z in 3D), open in y (the loading
// direction, bounded by the wall and the plate). docs/protocol.md "Simple-shear geometry".
// `bulk` makes y periodic too (a cube of side L without wall or plate: benchmarks and bulk
// studies); the shear geometry never sets it.
// `sheared` makes y periodic with its own period H and Lees-Edwards images: the image one period
// up sits at (x + tilt_x, y + H, z + tilt_z), the wall-free geometry periodic_shear
// (geometry/periodic_shear.hpp, docs/protocol.md "Wall-free simple shear"). tilt_x and tilt_z are
// the cell's offsets folded near [-L/2, L/2] at neighbour builds; the unwrapped tilt (the strain)
// is the cell's dynamical variable (dynamics::Plate as the cell).
#pragma once
#include <cmath>

#include "yieldscale/core/vec.hpp"

namespace ys {

template <int D>
struct Box {
  double L = 10.0;  // periodic length in x (and z)

  bool bulk = false;  // y periodic as well

  bool sheared = false;  // y periodic with period H and Lees-Edwards images
  double H = 0.0;
  double tilt_x = 0.0, tilt_z = 0.0;

  static constexpr bool periodic(int axis) { return axis != 1; }
  bool is_periodic(int axis) const { return periodic(axis) || bulk || sheared; }
  // The period along axis a (y: H in a sheared box).
  double length(int axis) const { return axis == 1 && sheared ? H : L; }
  // The image shift of per-axis offsets o (each -1, 0 or 1; o[1] only in a periodic-y box).
  Vec<D> image_shift(const int (&o)[D]) const {
    Vec<D> s{};
    for (int a = 0; a < D; ++a) s[a] = is_periodic(a) ? length(a) * static_cast<double>(o[a]) : 0.0;
    if (sheared) {
      s[0] += tilt_x * o[1];
      if constexpr (D == 3) s[2] += tilt_z * o[1];
    }
    return s;
  }

  // The periods of H a sheared box's wrap moves y by (what the Lees-Edwards remap of the
  // velocity must use too): floor(y / H), plus one where y - floor(y/H) H rounds to H, so that
  // y = -tiny is left where it is (a rounding below 0) instead of landing on y = H with x moved
  // by the tilt.
  double y_periods(double y) const {
    double n = std::floor(y / H);
    if (n != 0.0 && y - n * H >= H) n += 1.0;
    return n;
  }

  // Folds the tilt into [-L/2, L/2] (the same images: x and z are periodic with L); the cell
  // list needs it folded (neighbor/cell_list.cpp).
  void fold_tilt() {
    tilt_x -= L * std::nearbyint(tilt_x / L);
    tilt_z -= L * std::nearbyint(tilt_z / L);
  }

  // Wraps the periodic coordinates of p into [0, L); returns the image shift applied, so an
  // unwrapped coordinate can be kept by the caller.
  Vec<D> wrap(Vec<D>& p) const {
    Vec<D> shift{};
    if (sheared) {  // y first: crossing it moves x (and z) by the tilt
      const double n = y_periods(p[1]);
      if (n != 0.0) {
        p[1] -= n * H;
        if (p[1] >= H) p[1] -= H;  // rounding guard (y_periods already counts a y that rounds to H)
        p[0] -= n * tilt_x;
        shift[0] += n * tilt_x;
        shift[1] = n * H;
        if constexpr (D == 3) {
          p[2] -= n * tilt_z;
          shift[2] += n * tilt_z;
        }
      }
    }
    for (int a = 0; a < D; ++a) {
      if (!is_periodic(a) || (sheared && a == 1)) continue;
      const double n = std::floor(p[a] / L);
      if (n != 0.0) {
        p[a] -= n * L;
        shift[a] += n * L;
        if (p[a] >= L) p[a] -= L;  // guards p = -tiny -> p = L after rounding
      }
    }
    return shift;
  }

  // Minimum-image separation b - a (valid when |b - a| < L/2 along the periodic axes after
  // rounding; the neighbour lists store explicit image shifts instead and do not rely on this).
  Vec<D> min_image(const Vec<D>& a, const Vec<D>& b) const {
    Vec<D> d = b - a;
    if (sheared) {
      const double n = std::nearbyint(d[1] / H);
      d[1] -= n * H;
      d[0] -= n * tilt_x;
      if constexpr (D == 3) d[2] -= n * tilt_z;
    }
    for (int k = 0; k < D; ++k)
      if (is_periodic(k) && !(sheared && k == 1)) d[k] -= L * std::nearbyint(d[k] / L);
    return d;
  }
};

}  // namespace ys
