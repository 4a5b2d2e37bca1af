// Verlet list with a skin: rebuilt (cell list) when the largest displacement since the last build
// exceeds half the skin, so no pair closer than the contact distance is ever missed.
#pragma once
#include <vector>

#include "yieldscale/neighbor/cell_list.hpp"

namespace ys::neighbor {

template <int D>
class VerletList {
 public:
  // contact_max: the largest contact distance D_ij in the system.
  VerletList(double contact_max, double skin) : skin_(skin), cutoff_(contact_max + skin) {}

  // Wraps positions into the box, then builds. Returns the per-particle wrap shifts applied.
  void rebuild(System<D>& sys) {
    for (auto& p : sys.pos) sys.box.wrap(p);
    cells_.build(sys, cutoff_, list_);
    ref_ = sys.pos;
    ++n_builds_;
  }

  bool needs_rebuild(const System<D>& sys) const {
    const double lim2 = 0.25 * skin_ * skin_;
    const std::size_t n = sys.size();
    for (std::size_t i = 0; i < n; ++i)
      if (norm2(sys.pos[i] - ref_[i]) > lim2) return true;
    return false;
  }

  // Rebuilds if needed; true when it did.
  bool update(System<D>& sys) {
    if (ref_.size() == sys.size() && !needs_rebuild(sys)) return false;
    rebuild(sys);
    return true;
  }

  const NeighborList<D>& list() const { return list_; }
  long n_builds() const { return n_builds_; }
  double skin() const { return skin_; }
  double cutoff() const { return cutoff_; }

 private:
  double skin_;
  double cutoff_;
  NeighborList<D> list_;
  CellList<D> cells_;
  std::vector<Vec<D>> ref_;
  long n_builds_ = 0;
};

}  // namespace ys::neighbor
