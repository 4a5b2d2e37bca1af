// A cell grid over the grains placed so far, for the sparse random start (place_sparse): the
// candidates that could overlap a new grain are those in the 3^d cells around it (3 x 3 in 2D,
// 3 x 3 x 3 in 3D; fewer along a periodic axis with fewer than 3 cells), so a placement costs
// O(1) instead of O(N) (O(N^2) for the whole start). Cells are at least the largest contact
// distance wide (with a margin against rounding in the cell index), so every pair closer than
// its contact distance under any periodic image is visited; place_sparse then applies the very
// same overlap test as the brute-force search did (the same arithmetic per image), so the
// accept/reject decisions, and with them the random draws and the placements, are unchanged bit
// for bit. Along an axis of at least 3 cells only the image the cell offset names can overlap
// (any other is at least two cell widths, i.e. more than a contact distance, away), so only that
// image is tested; with fewer cells every image is, as before.
#pragma once
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "yieldscale/core/vec.hpp"

namespace ys::geometry {

template <int D>
class PlacementGrid {
 public:
  // x (and z) periodic over [0, L); y over [y_lo, y_hi]; width: the largest contact distance.
  PlacementGrid(double L, double y_lo, double y_hi, double width, std::size_t capacity)
      : L_(L), y_lo_(y_lo) {
    const double w = width * (1.0 + 1e-6) + 1e-12;  // rounding margin
    for (int a = 0; a < D; ++a) {
      const double extent = a == 1 ? std::max(y_hi - y_lo, w) : L;
      n_[a] = std::max(1, static_cast<int>(std::floor(extent / w)));
      inv_[a] = n_[a] / extent;
    }
    std::size_t cells = 1;
    for (int a = 0; a < D; ++a) cells *= static_cast<std::size_t>(n_[a]);
    head_.assign(cells, kNone);
    next_.reserve(capacity);
  }

  void insert(const Vec<D>& x, std::uint32_t id) {
    const std::size_t c = cell_index(coords(x));
    if (next_.size() <= id) next_.resize(id + 1, kNone);
    next_[id] = head_[c];
    head_[c] = id;
  }

  // Calls visit(id, images) for every inserted grain in the cells around x until visit returns
  // false; returns false when stopped. images[a] (a = x, z) is the periodic image shift that can
  // bring that grain within one cell width of x along a (-1, 0, +1: the image (placed - x) + L
  // images[a]), or 2 when the axis has fewer than 3 cells and every image must be tried.
  template <class Visit>
  bool for_near(const Vec<D>& x, Visit&& visit) const {
    const auto c = coords(x);
    std::array<std::array<int, 3>, D> span{}, image{};
    std::array<int, D> count{};
    for (int a = 0; a < D; ++a) {
      if (a == 1) {  // open axis: clip
        for (int o = -1; o <= 1; ++o)
          if (c[a] + o >= 0 && c[a] + o < n_[a]) span[a][count[a]++] = c[a] + o;
      } else if (n_[a] < 3) {  // every cell once, every image
        for (int k = 0; k < n_[a]; ++k) {
          image[a][count[a]] = 2;
          span[a][count[a]++] = k;
        }
      } else {  // a neighbour across the seam sits one box length away: its image shift
        for (int o = -1; o <= 1; ++o) {
          const int k = c[a] + o;
          image[a][count[a]] = k < 0 ? -1 : k >= n_[a] ? 1 : 0;
          span[a][count[a]++] = (k + n_[a]) % n_[a];
        }
      }
    }
    std::array<int, D> at{};
    for (;;) {
      std::array<int, D> cc{};
      std::array<int, 2> im{2, 2};  // x, z
      for (int a = 0; a < D; ++a) cc[a] = span[a][at[a]];
      im[0] = image[0][at[0]];
      if constexpr (D == 3) im[1] = image[2][at[2]];
      for (std::uint32_t id = head_[cell_index(cc)]; id != kNone; id = next_[id])
        if (!visit(id, im)) return false;
      int a = 0;
      for (; a < D; ++a) {
        if (++at[a] < count[a]) break;
        at[a] = 0;
      }
      if (a == D) return true;
    }
  }

 private:
  static constexpr std::uint32_t kNone = 0xffffffffu;

  std::array<int, D> coords(const Vec<D>& x) const {
    std::array<int, D> c{};
    for (int a = 0; a < D; ++a) {
      const double u = a == 1 ? (x[a] - y_lo_) * inv_[a] : x[a] * inv_[a];
      c[a] = std::clamp(static_cast<int>(std::floor(u)), 0, n_[a] - 1);
    }
    return c;
  }
  std::size_t cell_index(const std::array<int, D>& c) const {
    std::size_t idx = 0;
    for (int a = D - 1; a >= 0; --a)
      idx = idx * static_cast<std::size_t>(n_[a]) + static_cast<std::size_t>(c[a]);
    return idx;
  }

  double L_, y_lo_;
  std::array<int, D> n_{};
  std::array<double, D> inv_{};
  std::vector<std::uint32_t> head_, next_;
};

}  // namespace ys::geometry
