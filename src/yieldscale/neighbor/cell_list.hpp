// Cell-list construction of the neighbour lists. Cells are at least `cutoff` wide, so the 3^D
// stencil around a particle's cell holds every partner; periodic axes with fewer than three
// cells visit the same cell under different images, which is exactly the set of images needed.
// Positions must be wrapped into the box before building (VerletList does it).
#pragma once
#include <array>
#include <vector>

#include "yieldscale/neighbor/neighbor_list.hpp"

namespace ys::neighbor {

template <int D>
class CellList {
 public:
  // Counting sort of the particles into cells (stable: index order within a cell).
  void bin(const System<D>& sys, double cutoff);
  // Particle indices in cell order (x fastest) after bin(): the spatial order grains are sorted by.
  const std::vector<std::uint32_t>& order() const { return cell_items_; }

  // Bins, then lists every pair closer than `cutoff`; with pair_skin >= 0 only those closer than
  // their own D_ij + pair_skin as well (D_ij = mean diameter, the Verlet list's per-pair
  // cutoff: a small-small pair needs no more than 1 + skin however large the large grains are).
  void build(const System<D>& sys, double cutoff, NeighborList<D>& nl, double pair_skin = -1.0);

 private:
  int coord(const Vec<D>& p, int a) const;
  // Calls visit(cell, image code) for the 3^D cells around particle position p.
  template <class Visit>
  void for_stencil(const Box<D>& box, const Vec<D>& p, Visit&& visit) const;
  template <class Visit>
  void for_stencil_sheared(const Box<D>& box, const Vec<D>& p, Visit&& visit) const;

  std::array<int, D> nc_{};
  std::array<double, D> inv_w_{};
  double ymin_ = 0.0;  // origin of the open y axis
  std::vector<std::uint32_t> cell_of_;
  std::vector<std::uint32_t> cell_start_;
  std::vector<std::uint32_t> cell_items_;
};

extern template class CellList<2>;
extern template class CellList<3>;

}  // namespace ys::neighbor
