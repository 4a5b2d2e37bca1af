#include "yieldscale/neighbor/cell_list.hpp"

#include <algorithm>
#include <cmath>

namespace ys::neighbor {

template <int D>
int CellList<D>::coord(const Vec<D>& p, int a) const {
  const double origin = a == 1 ? ymin_ : 0.0;
  return std::clamp(static_cast<int>((p[a] - origin) * inv_w_[a]), 0, nc_[a] - 1);
}

template <int D>
void CellList<D>::bin(const System<D>& sys, double cutoff) {
  const std::size_t n = sys.size();
  double ymax = 0.0;
  ymin_ = 0.0;
  if (n > 0 && !sys.box.is_periodic(1)) {
    ymin_ = ymax = sys.pos[0][1];
    for (const auto& p : sys.pos) {
      ymin_ = std::min(ymin_, p[1]);
      ymax = std::max(ymax, p[1]);
    }
  }
  for (int a = 0; a < D; ++a) {
    if (sys.box.is_periodic(a)) {
      const double La = sys.box.length(a);  // L, or the sheared box's height H along y
      nc_[a] = std::max(1, static_cast<int>(std::floor(La / cutoff)));
      inv_w_[a] = nc_[a] / La;
    } else {
      nc_[a] = std::max(1, static_cast<int>(std::floor((ymax - ymin_) / cutoff)) + 1);
      inv_w_[a] = 1.0 / cutoff;
    }
  }
  std::size_t n_cells = 1;
  for (int a = 0; a < D; ++a) n_cells *= static_cast<std::size_t>(nc_[a]);
  cell_of_.resize(n);
  cell_start_.assign(n_cells + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    int idx = 0;
    for (int a = D - 1; a >= 0; --a) idx = idx * nc_[a] + coord(sys.pos[i], a);
    cell_of_[i] = static_cast<std::uint32_t>(idx);
    ++cell_start_[cell_of_[i] + 1];
  }
  for (std::size_t c = 0; c < n_cells; ++c) cell_start_[c + 1] += cell_start_[c];
  cell_items_.resize(n);
  std::vector<std::uint32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (std::size_t i = 0; i < n; ++i)
    cell_items_[fill[cell_of_[i]]++] = static_cast<std::uint32_t>(i);
}

// Lees-Edwards (sheared box): a cell one period up or down is searched around x - o_y tilt_x
// (and z - o_y tilt_z), the point that the image shift brings next to p. With the tilt folded
// into [-L/2, L/2] at the build and cells at least the cutoff wide, the three cells around that
// point hold every partner, and a partner within the cutoff is always at an x image -1, 0 or 1
// when the cutoff is below L/2 (the geometry checks it); cells that would need image +-2 are
// beyond the cutoff and skipped.
template <int D>
template <class Visit>
void CellList<D>::for_stencil_sheared(const Box<D>& box, const Vec<D>& p, Visit&& visit) const {
  const int cy = coord(p, 1);
  auto floor_div = [](int c, int n) { return c >= 0 ? c / n : -((-c + n - 1) / n); };
  for (int dz = -1; dz <= (D == 3 ? 1 : -1); ++dz)
    for (int dy = -1; dy <= 1; ++dy) {
      int y = cy + dy, oy = 0;
      if (y < 0) {
        y += nc_[1];
        oy = -1;
      } else if (y >= nc_[1]) {
        y -= nc_[1];
        oy = 1;
      }
      int base[D]{};
      for (int a = 0; a < D; a += 2)  // x and z
        base[a] = oy == 0 ? coord(p, a)
                          : static_cast<int>(std::floor(
                                (p[a] - oy * (a == 0 ? box.tilt_x : box.tilt_z)) * inv_w_[a]));
      int zc = 0, oz = 0;
      if constexpr (D == 3) {
        const int c = base[2] + dz;
        oz = floor_div(c, nc_[2]);
        zc = c - oz * nc_[2];
        if (oz < -1 || oz > 1) continue;
      }
      for (int dx = -1; dx <= 1; ++dx) {
        const int c = base[0] + dx;
        const int ox = floor_div(c, nc_[0]);
        if (ox < -1 || ox > 1) continue;
        const int xc = c - ox * nc_[0];
        int img[D]{};
        img[0] = ox;
        img[1] = oy;
        int cell = xc + nc_[0] * y;
        if constexpr (D == 3) {
          img[2] = oz;
          cell += nc_[0] * nc_[1] * zc;
        }
        visit(cell, NeighborList<D>::code_of(img));
      }
    }
}

template <int D>
template <class Visit>
void CellList<D>::for_stencil(const Box<D>& box, const Vec<D>& p, Visit&& visit) const {
  if (box.sheared) {
    for_stencil_sheared(box, p, visit);
    return;
  }
  constexpr int n_stencil = (D == 2) ? 9 : 27;
  std::array<int, D> ci{};
  for (int a = 0; a < D; ++a) ci[a] = coord(p, a);
  for (int s = 0; s < n_stencil; ++s) {
    int img[D]{};
    int cell = 0, stride = 1, rest = s;
    bool inside = true;
    for (int a = 0; a < D; ++a, rest /= 3) {
      int c = ci[a] + rest % 3 - 1;
      if (box.is_periodic(a)) {
        if (c < 0) {
          c += nc_[a];
          img[a] = -1;
        } else if (c >= nc_[a]) {
          c -= nc_[a];
          img[a] = +1;
        }
      } else if (c < 0 || c >= nc_[a]) {
        inside = false;
        break;
      }
      cell += c * stride;
      stride *= nc_[a];
    }
    if (inside) visit(cell, NeighborList<D>::code_of(img));
  }
}

template <int D>
void CellList<D>::build(const System<D>& sys, double cutoff, NeighborList<D>& nl,
                        double pair_skin) {
  bin(sys, cutoff);
  const std::size_t n = sys.size();
  nl.cutoff = cutoff;
  nl.pair_skin = pair_skin;
  nl.set_shifts(sys.box);
  nl.offset.assign(n + 1, 0);
  nl.j.clear();
  nl.image.clear();
  const double rc2 = cutoff * cutoff;
  const bool per_pair = pair_skin >= 0.0;  // diameters are read only then
  for (std::size_t i = 0; i < n; ++i) {
    nl.offset[i] = static_cast<std::uint32_t>(nl.j.size());
    const Vec<D> pi = sys.pos[i];
    const Kind ki = sys.kind[i];
    const double ri = per_pair ? 0.5 * sys.diameter[i] : 0.0;
    for_stencil(sys.box, pi, [&](int cell, int code) {
      const Vec<D> sh = nl.shift[code];
      for (std::uint32_t q = cell_start_[cell]; q < cell_start_[cell + 1]; ++q) {
        const std::uint32_t k = cell_items_[q];
        if (k <= i || !interacting(ki, sys.kind[k])) continue;
        if (within(norm2(sys.pos[k] + sh - pi), rc2, per_pair ? ri + 0.5 * sys.diameter[k] : 0.0,
                   pair_skin)) {
          nl.j.push_back(k);
          nl.image.push_back(static_cast<std::uint8_t>(code));
        }
      }
    });
  }
  nl.offset[n] = static_cast<std::uint32_t>(nl.j.size());
}

template class CellList<2>;
template class CellList<3>;

}  // namespace ys::neighbor
