// Contacts of one configuration and the rattler analysis of an MS packing (docs/protocol.md
// "Measurements at every MS packing"; docs/microstructure.md).
//
// A contact is a pair with r < D_ij, the support of the linear spring (contact/linear_spring.hpp).
// Pairs that never interact (wall-wall, plate-plate, wall-plate) are never contacts. Each contact
// is stored once, with i < j in the system's index order (so a boundary contact has the grain as
// i and the wall or plate particle as j), r = x_j (periodic image) - x_i and f = the force on j
// exerted by i (parallel to r for a repulsive spring).
#pragma once
#include <cstdint>
#include <vector>

#include "yieldscale/contact/contact_law.hpp"
#include "yieldscale/core/system.hpp"

namespace ys::measure {

template <int D>
struct Contact {
  std::uint32_t i = 0, j = 0;
  Vec<D> r{};         // x_j + image shift - x_i
  double dist = 0.0;  // |r|
  double dij = 0.0;   // (D_i + D_j)/2
  Vec<D> f{};         // force on j from i: K (1 - |r|/D_ij) r/|r|
};

template <int D>
struct ContactSet {
  std::vector<Contact<D>> grain;  // grain-grain
  std::vector<Contact<D>> wall;   // grain (i) - wall particle (j)
  std::vector<Contact<D>> plate;  // grain (i) - plate particle (j)
};

// All contacts of sys with spring constant K. Periodic in x (and z) with period sys.box.L, as the
// engine; y is open unless y_period > 0, in which case y is treated as periodic with that period
// too (bulk tests on hand-built lattices; the engine never does this). Every periodic image of a
// pair within reach is a separate contact, as in the force loop.
template <int D>
ContactSet<D> find_contacts(const System<D>& sys, double K, double y_period = 0.0);
// The same with a given contact law (contact_law; the K version is the linear spring).
template <int D>
ContactSet<D> find_contacts(const System<D>& sys, const contact::ContactLaw& law,
                            double y_period = 0.0);

struct RattlerInfo {
  std::vector<std::uint8_t> rattler;  // per grain: 1 if removed as a rattler
  std::size_t n_rattlers = 0;
  std::size_t n_contacts_backbone = 0;           // grain-grain contacts between non-rattlers
  std::size_t n_boundary_contacts_backbone = 0;  // wall + plate contacts of non-rattlers
  double Z = 0.0;  // 2 n_contacts_backbone / (n_grains - n_rattlers); 0 if all are rattlers
  double Z_with_boundary = 0.0;  // (2 n_contacts_backbone + n_boundary_backbone) / non-rattlers
};

// Iterative rattler removal: a grain with fewer than d + 1 contacts, counting its grain-grain
// contacts with grains not (yet) removed plus all its wall and plate contacts, is a rattler;
// removing it can make its neighbours rattlers, so repeat until none is left.
template <int D>
RattlerInfo find_rattlers(std::size_t n_grains, const ContactSet<D>& c);

// The same on bare data (tests): gg pairs (i, j) with i, j < n_grains, boundary contact counts per
// grain, threshold = minimum number of contacts of a non-rattler (d + 1).
RattlerInfo find_rattlers(std::size_t n_grains,
                          const std::vector<std::pair<std::uint32_t, std::uint32_t>>& gg,
                          const std::vector<int>& boundary_contacts, int threshold);

extern template ContactSet<2> find_contacts<2>(const System<2>&, double, double);
extern template ContactSet<3> find_contacts<3>(const System<3>&, double, double);
extern template ContactSet<2> find_contacts<2>(const System<2>&, const contact::ContactLaw&,
                                               double);
extern template ContactSet<3> find_contacts<3>(const System<3>&, const contact::ContactLaw&,
                                               double);
extern template RattlerInfo find_rattlers<2>(std::size_t, const ContactSet<2>&);
extern template RattlerInfo find_rattlers<3>(std::size_t, const ContactSet<3>&);

}  // namespace ys::measure
