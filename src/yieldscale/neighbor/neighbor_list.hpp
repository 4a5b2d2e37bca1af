// Half neighbour list in compressed-row form: for particle i, entries [offset[i], offset[i+1])
// hold (j, image code) with j > i, meaning the pair (i, j + shift[code]). Storing the periodic
// image explicitly makes any box with L > cutoff correct (several images of one pair may appear
// in a small box) and keeps rounding out of the force kernel.
#pragma once
#include <cstdint>
#include <vector>

#include "yieldscale/core/system.hpp"
#include "yieldscale/core/vec.hpp"

namespace ys::neighbor {

template <int D>
struct NeighborList {
  static constexpr int n_codes = (D == 2) ? 3 : 9;  // image offsets -1, 0, +1 per periodic axis
  std::vector<std::uint32_t> offset;                // size n + 1
  std::vector<std::uint32_t> j;
  std::vector<std::uint8_t> image;
  Vec<D> shift[n_codes]{};
  double cutoff = 0.0;  // contact distance bound + skin used at build

  std::size_t n_pairs() const { return j.size(); }

  void set_shifts(double L) {
    for (int c = 0; c < n_codes; ++c) {
      Vec<D> s{};
      s[0] = L * static_cast<double>(c % 3 - 1);
      if constexpr (D == 3) s[2] = L * static_cast<double>(c / 3 - 1);
      shift[c] = s;
    }
  }
  // Image code of offsets (ox, oz) in {-1, 0, 1}; oz is ignored in 2D.
  static constexpr int code_of(int ox, int oz) { return D == 2 ? ox + 1 : (ox + 1) + 3 * (oz + 1); }
};

// Pairs that never need a force: wall-wall, plate-plate and wall-plate (fixed or rigid together).
inline bool interacting(Kind a, Kind b) { return a == Kind::grain || b == Kind::grain; }

}  // namespace ys::neighbor
