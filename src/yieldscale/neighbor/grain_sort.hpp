// Spatial sorting of the grains at neighbour rebuilds, so that grains close in space are close in
// memory (the force kernel's gathers then hit cache lines already loaded).
//
// The permutation only moves grains among slots of physically identical grains (same diameter,
// mass and drag): the k-th slot of a class receives the class's k-th grain in cell order. So
// diameter, mass, drag and kind stay where they are, and so does everything indexed like them
// (the integrator's per-grain coefficients, the diameters a Packing stores next to the sorted
// positions); only positions, velocities and forces move. Slots of one class are spread evenly
// over [0, n_grains) in a bidisperse system, so index order follows the cell order to within the
// fluctuation of the species mix. A fully polydisperse system has singleton classes and is left
// unsorted. Deterministic: the order depends only on the positions.
#pragma once
#include <map>
#include <tuple>
#include <vector>

#include "yieldscale/core/system.hpp"

namespace ys::neighbor {

template <int D>
class GrainSorter {
 public:
  // spatial: every particle index in cell order (CellList::order()).
  void apply(System<D>& sys, const std::vector<std::uint32_t>& spatial) {
    const std::size_t n = sys.n_grains;
    if (class_of_.size() != n) classify(sys);
    std::vector<std::uint32_t> cursor(class_begin_.begin(), class_begin_.end() - 1);
    source_.resize(n);
    for (const std::uint32_t i : spatial)
      if (i < n) source_[slots_[cursor[class_of_[i]]++]] = i;
    std::vector<Vec<D>> scratch;  // transient: not kept between rebuilds (memory per grain)
    permute(sys.pos, scratch);
    permute(sys.vel, scratch);
    permute(sys.force, scratch);
  }

 private:
  void classify(const System<D>& sys) {
    const std::size_t n = sys.n_grains;
    std::map<std::tuple<double, double, double>, std::uint32_t> ids;
    class_of_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      const auto key = std::make_tuple(sys.diameter[i], sys.mass[i], sys.drag[i]);
      class_of_[i] = ids.try_emplace(key, static_cast<std::uint32_t>(ids.size())).first->second;
    }
    class_begin_.assign(ids.size() + 1, 0);
    for (const std::uint32_t c : class_of_) ++class_begin_[c + 1];
    for (std::size_t c = 0; c < ids.size(); ++c) class_begin_[c + 1] += class_begin_[c];
    std::vector<std::uint32_t> fill(class_begin_.begin(), class_begin_.end() - 1);
    slots_.resize(n);
    for (std::size_t i = 0; i < n; ++i)
      slots_[fill[class_of_[i]]++] = static_cast<std::uint32_t>(i);
  }

  void permute(std::vector<Vec<D>>& a, std::vector<Vec<D>>& scratch) const {
    scratch.assign(a.begin(), a.begin() + static_cast<std::ptrdiff_t>(source_.size()));
    for (std::size_t k = 0; k < source_.size(); ++k) a[k] = scratch[source_[k]];
  }

  std::vector<std::uint32_t> class_of_;     // class of the grain slot i
  std::vector<std::uint32_t> class_begin_;  // CSR over classes into slots_
  std::vector<std::uint32_t> slots_;        // slot indices grouped by class, ascending
  std::vector<std::uint32_t> source_;       // new slot k takes the grain now at source_[k]
};

}  // namespace ys::neighbor
