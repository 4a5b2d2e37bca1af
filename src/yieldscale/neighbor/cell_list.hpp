// Cell-list construction of the half neighbour list. Cells are at least `cutoff` wide, so the
// 3^D stencil around a particle's cell holds every partner; periodic axes with fewer than three
// cells visit the same cell under different images, which is exactly the set of images needed.
// Positions must be wrapped into the box before building (VerletList does it).
#pragma once
#include <vector>

#include "yieldscale/neighbor/neighbor_list.hpp"

namespace ys::neighbor {

template <int D>
class CellList {
 public:
  void build(const System<D>& sys, double cutoff, NeighborList<D>& nl);

 private:
  std::vector<std::uint32_t> cell_of_;
  std::vector<std::uint32_t> cell_start_;
  std::vector<std::uint32_t> cell_items_;
};

extern template class CellList<2>;
extern template class CellList<3>;

}  // namespace ys::neighbor
