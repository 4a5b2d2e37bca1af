// Verlet list with a skin: a pair is listed when closer than its own D_ij + skin (cells are sized
// for the largest D_ij + skin), and the list is rebuilt (cell list) when the largest displacement
// since the last build exceeds half the skin, so no pair closer than its contact distance is ever
// missed (an unlisted pair was >= D_ij + skin apart and each grain moved < skin/2).
// The engine layout (what ShearSim integrates) also sorts the grains spatially at every rebuild
// (grain_sort.hpp); the plain layout leaves the particle order alone (tests, analysis).
#pragma once
#include <algorithm>
#include <vector>

#include "yieldscale/neighbor/cell_list.hpp"
#include "yieldscale/neighbor/grain_sort.hpp"

namespace ys::neighbor {

enum class ListLayout { plain, engine };

template <int D>
class VerletList {
 public:
  // contact_max: the largest contact distance D_ij in the system.
  VerletList(double contact_max, double skin, ListLayout layout = ListLayout::plain)
      : skin_(skin), cutoff_(contact_max + skin), layout_(layout) {}

  // Wraps positions into the box, sorts the grains (engine layout), then builds.
  void rebuild(System<D>& sys) {
    for (auto& p : sys.pos) sys.box.wrap(p);
    if (layout_ == ListLayout::engine) {
      cells_.bin(sys, cutoff_);
      sorter_.apply(sys, cells_.order());
    }
    cells_.build(sys, cutoff_, list_, skin_);  // per-pair cutoff D_ij + skin
    ref_ = sys.pos;
    ++n_builds_;
  }

  bool needs_rebuild(const System<D>& sys) const {
    const std::size_t n = sys.size();
    double m = 0.0;
    for (std::size_t i = 0; i < n; ++i) m = std::max(m, norm2(sys.pos[i] - ref_[i]));
    return exceeds_skin(m);
  }
  // max_disp2: the largest squared displacement since the last build (the integrator's drift
  // computes it on the fly, see DampedVerlet::kick_drift).
  bool exceeds_skin(double max_disp2) const { return max_disp2 > 0.25 * skin_ * skin_; }

  // Rebuilds if needed; true when it did.
  bool update(System<D>& sys) {
    if (ref_.size() == sys.size() && !needs_rebuild(sys)) return false;
    rebuild(sys);
    return true;
  }

  // The image shifts of the current box (a sheared box's tilt and height move between builds;
  // the listed pairs and their image codes stay).
  void set_shifts(const Box<D>& box) { list_.set_shifts(box); }

  const NeighborList<D>& list() const { return list_; }
  const Vec<D>* reference() const { return ref_.data(); }  // positions at the last build
  long n_builds() const { return n_builds_; }
  // A resumed stage (protocol::ShearSim::restore) continues the count it had.
  void set_n_builds(long n) { n_builds_ = n; }
  double skin() const { return skin_; }
  double cutoff() const { return cutoff_; }

 private:
  double skin_;
  double cutoff_;
  ListLayout layout_;
  NeighborList<D> list_;
  CellList<D> cells_;
  GrainSorter<D> sorter_;
  std::vector<Vec<D>> ref_;
  long n_builds_ = 0;
};

}  // namespace ys::neighbor
