// Half neighbour list in compressed-row form: for particle i, entries [offset[i], offset[i+1])
// hold (j, image code) with j > i, meaning the pair (i, j + shift[code]). Storing the periodic
// image explicitly makes any box with L > cutoff correct (several images of one pair may appear
// in a small box) and keeps rounding out of the force kernel. A half list evaluates the law once
// per pair: the law's sqrt and two divisions are what a step costs (docs/performance.md).
#pragma once
#include <cstdint>
#include <vector>

#include "yieldscale/core/system.hpp"
#include "yieldscale/core/vec.hpp"

namespace ys::neighbor {

// The listing rule of both builders: r^2 < cutoff^2 and, with pair_skin >= 0,
// r < D_ij + pair_skin as well (per-pair cutoff of the Verlet list).
inline bool within(double r2, double cutoff2, double dij, double pair_skin) {
  if (r2 >= cutoff2) return false;
  if (pair_skin < 0.0) return true;
  const double rc = dij + pair_skin;
  return r2 < rc * rc;
}

template <int D>
struct NeighborList {
  // Image offsets -1, 0, +1 per axis; the offset along y is used only in a bulk box.
  static constexpr int n_codes = (D == 2) ? 9 : 27;
  static constexpr int center = n_codes / 2;  // image 0
  std::vector<std::uint32_t> offset;          // size n + 1
  std::vector<std::uint32_t> j;
  std::vector<std::uint8_t> image;
  Vec<D> shift[n_codes]{};
  double cutoff = 0.0;      // contact distance bound + skin used at build
  double pair_skin = -1.0;  // >= 0: a pair is listed only within its own D_ij + pair_skin

  std::size_t n_pairs() const { return j.size(); }

  void set_shifts(const Box<D>& box) {
    if (box.sheared) {  // Lees-Edwards: the y images carry the tilt (core/box.hpp)
      for (int c = 0; c < n_codes; ++c) {
        int o[D], rest = c;
        for (int a = 0; a < D; ++a, rest /= 3) o[a] = rest % 3 - 1;
        shift[c] = box.image_shift(o);
      }
      return;
    }
    for (int c = 0; c < n_codes; ++c) {
      Vec<D> s{};
      int rest = c;
      for (int a = 0; a < D; ++a, rest /= 3)
        s[a] = box.is_periodic(a) ? box.L * static_cast<double>(rest % 3 - 1) : 0.0;
      shift[c] = s;
    }
  }
  // Whether code c is an image the box has (a y offset only in a bulk or sheared box).
  static bool valid_code(const Box<D>& box, int c) {
    return box.bulk || box.sheared || (c / 3) % 3 == 1;
  }
  // The y offset (-1, 0, 1) of image code c.
  static constexpr int y_offset(int c) { return (c / 3) % 3 - 1; }
  // Image code of per-axis offsets o[a] in {-1, 0, 1}.
  static constexpr int code_of(const int (&o)[D]) {
    int c = 0;
    for (int a = D - 1; a >= 0; --a) c = 3 * c + (o[a] + 1);
    return c;
  }
};

// Pairs that never need a force: wall-wall, plate-plate and wall-plate (fixed or rigid together).
inline bool interacting(Kind a, Kind b) { return a == Kind::grain || b == Kind::grain; }

}  // namespace ys::neighbor
