#include "yieldscale/neighbor/cell_list.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace ys::neighbor {

template <int D>
void CellList<D>::build(const System<D>& sys, double cutoff, NeighborList<D>& nl) {
  const std::size_t n = sys.size();
  const double L = sys.box.L;
  double ymin = 0.0, ymax = 0.0;
  if (n > 0) {
    ymin = ymax = sys.pos[0][1];
    for (const auto& p : sys.pos) {
      ymin = std::min(ymin, p[1]);
      ymax = std::max(ymax, p[1]);
    }
  }
  std::array<int, D> nc{};
  std::array<double, D> inv_w{};
  for (int a = 0; a < D; ++a) {
    if (Box<D>::periodic(a)) {
      nc[a] = std::max(1, static_cast<int>(std::floor(L / cutoff)));
      inv_w[a] = nc[a] / L;
    } else {
      nc[a] = std::max(1, static_cast<int>(std::floor((ymax - ymin) / cutoff)) + 1);
      inv_w[a] = 1.0 / cutoff;
    }
  }
  auto coord = [&](const Vec<D>& p, int a) {
    const double origin = Box<D>::periodic(a) ? 0.0 : ymin;
    return std::clamp(static_cast<int>((p[a] - origin) * inv_w[a]), 0, nc[a] - 1);
  };
  auto linear = [&](const std::array<int, D>& c) {
    int idx = 0;
    for (int a = D - 1; a >= 0; --a) idx = idx * nc[a] + c[a];
    return idx;
  };
  int n_cells = 1;
  for (int a = 0; a < D; ++a) n_cells *= nc[a];

  // Counting sort of particles into cells (stable: index order within a cell).
  cell_of_.resize(n);
  cell_start_.assign(static_cast<std::size_t>(n_cells) + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    std::array<int, D> c{};
    for (int a = 0; a < D; ++a) c[a] = coord(sys.pos[i], a);
    cell_of_[i] = static_cast<std::uint32_t>(linear(c));
    ++cell_start_[cell_of_[i] + 1];
  }
  for (int c = 0; c < n_cells; ++c) cell_start_[c + 1] += cell_start_[c];
  cell_items_.resize(n);
  {
    std::vector<std::uint32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
    for (std::size_t i = 0; i < n; ++i) cell_items_[fill[cell_of_[i]]++] = static_cast<std::uint32_t>(i);
  }

  nl.cutoff = cutoff;
  nl.set_shifts(L);
  nl.offset.assign(n + 1, 0);
  nl.j.clear();
  nl.image.clear();
  const double rc2 = cutoff * cutoff;
  constexpr int n_stencil = (D == 2) ? 9 : 27;
  for (std::size_t i = 0; i < n; ++i) {
    nl.offset[i] = static_cast<std::uint32_t>(nl.j.size());
    std::array<int, D> ci{};
    for (int a = 0; a < D; ++a) ci[a] = coord(sys.pos[i], a);
    const Vec<D> pi = sys.pos[i];
    const Kind ki = sys.kind[i];
    for (int s = 0; s < n_stencil; ++s) {
      std::array<int, D> cj{};
      std::array<int, 3> img{0, 0, 0};
      bool inside = true;
      int rest = s;
      for (int a = 0; a < D; ++a) {
        const int o = rest % 3 - 1;
        rest /= 3;
        int c = ci[a] + o;
        if (Box<D>::periodic(a)) {
          if (c < 0) { c += nc[a]; img[a] = -1; }
          else if (c >= nc[a]) { c -= nc[a]; img[a] = +1; }
        } else if (c < 0 || c >= nc[a]) {
          inside = false;
          break;
        }
        cj[a] = c;
      }
      if (!inside) continue;
      const int code = NeighborList<D>::code_of(img[0], D == 3 ? img[2] : 0);
      const Vec<D> sh = nl.shift[code];
      const int cell = linear(cj);
      for (std::uint32_t q = cell_start_[cell]; q < cell_start_[cell + 1]; ++q) {
        const std::uint32_t k = cell_items_[q];
        if (k <= i || !interacting(ki, sys.kind[k])) continue;
        const Vec<D> d = sys.pos[k] + sh - pi;
        if (norm2(d) < rc2) {
          nl.j.push_back(k);
          nl.image.push_back(static_cast<std::uint8_t>(code));
        }
      }
    }
  }
  nl.offset[n] = static_cast<std::uint32_t>(nl.j.size());
}

template class CellList<2>;
template class CellList<3>;

}  // namespace ys::neighbor
