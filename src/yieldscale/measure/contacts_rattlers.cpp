#include "yieldscale/measure/contacts_rattlers.hpp"

#include <algorithm>
#include <cmath>

#include "yieldscale/contact/contact_law.hpp"
#include "yieldscale/neighbor/cell_list.hpp"

namespace ys::measure {
namespace {

template <int D>
void add_contact(ContactSet<D>& out, const System<D>& sys, const contact::ContactLaw& law,
                 std::size_t i, std::size_t j, const Vec<D>& r) {
  const double dij = 0.5 * (sys.diameter[i] + sys.diameter[j]);
  const double r2 = norm2(r);
  if (!(r2 < dij * dij) || r2 <= 0.0) return;
  Contact<D> c;
  c.i = static_cast<std::uint32_t>(i);
  c.j = static_cast<std::uint32_t>(j);
  c.r = r;
  c.dist = std::sqrt(r2);
  c.dij = dij;
  // Identical arithmetic to contact/pair_forces.hpp.
  c.f = r * std::visit([&](const auto& l) { return l.force_over_r(c.dist, dij); }, law);
  const Kind kj = sys.kind[j];
  (kj == Kind::grain ? out.grain : kj == Kind::wall ? out.wall : out.plate).push_back(c);
}

}  // namespace

template <int D>
ContactSet<D> find_contacts(const System<D>& sys, double K, double y_period) {
  return find_contacts(sys, contact::ContactLaw{contact::LinearSpring{K}}, y_period);
}

template <int D>
ContactSet<D> find_contacts(const System<D>& sys, const contact::ContactLaw& law, double y_period) {
  ContactSet<D> out;
  double dmax = 0.0;
  for (double d : sys.diameter) dmax = std::max(dmax, d);
  if (sys.size() < 2 || dmax <= 0.0) return out;
  const double L = sys.box.L;
  if (y_period > 0.0) {
    // All pairs, all images in {-1, 0, 1}^D (tests on small hand-built lattices).
    const int ny = 3, nz = D == 3 ? 3 : 1;
    for (std::size_t i = 0; i < sys.size(); ++i)
      for (std::size_t j = i + 1; j < sys.size(); ++j) {
        if (!neighbor::interacting(sys.kind[i], sys.kind[j])) continue;
        for (int ix = -1; ix <= 1; ++ix)
          for (int iy = 0; iy < ny; ++iy)
            for (int iz = 0; iz < nz; ++iz) {
              Vec<D> r = sys.pos[j] - sys.pos[i];
              r[0] += L * ix;
              r[1] += y_period * (iy - 1);
              if constexpr (D == 3) r[2] += L * (iz - 1);
              add_contact(out, sys, law, i, j, r);
            }
      }
    return out;
  }
  // Engine geometry: the cell list with explicit image shifts on wrapped positions.
  System<D> w;
  w.box = sys.box;
  if (w.box.sheared) w.box.fold_tilt();
  w.pos = sys.pos;
  for (auto& x : w.pos) w.box.wrap(x);
  w.kind = sys.kind;
  neighbor::NeighborList<D> nl;
  neighbor::CellList<D> cl;
  cl.build(w, dmax, nl);
  for (std::size_t i = 0; i < sys.size(); ++i)
    for (std::uint32_t k = nl.offset[i]; k < nl.offset[i + 1]; ++k) {
      const std::uint32_t j = nl.j[k];
      const Vec<D> r = w.pos[j] + nl.shift[nl.image[k]] - w.pos[i];
      if (j < i) {  // keep i < j (the list is a half list with j > i; guard anyway)
        add_contact(out, sys, law, j, i, Vec<D>{} - r);
      } else {
        add_contact(out, sys, law, i, j, r);
      }
    }
  return out;
}

RattlerInfo find_rattlers(std::size_t n_grains,
                          const std::vector<std::pair<std::uint32_t, std::uint32_t>>& gg,
                          const std::vector<int>& boundary_contacts, int threshold) {
  RattlerInfo info;
  info.rattler.assign(n_grains, 0);
  std::vector<int> count(n_grains, 0);
  std::vector<std::vector<std::uint32_t>> nbr(n_grains);
  for (std::size_t g = 0; g < n_grains && g < boundary_contacts.size(); ++g)
    count[g] = boundary_contacts[g];
  for (const auto& [i, j] : gg) {
    ++count[i];
    ++count[j];
    nbr[i].push_back(j);
    nbr[j].push_back(i);
  }
  std::vector<std::uint32_t> stack;
  for (std::size_t g = 0; g < n_grains; ++g)
    if (count[g] < threshold) {
      info.rattler[g] = 1;
      stack.push_back(static_cast<std::uint32_t>(g));
    }
  while (!stack.empty()) {
    const std::uint32_t g = stack.back();
    stack.pop_back();
    for (std::uint32_t h : nbr[g]) {  // one decrement per contact (several images count twice)
      --count[h];
      if (!info.rattler[h] && count[h] < threshold) {
        info.rattler[h] = 1;
        stack.push_back(h);
      }
    }
  }
  for (std::size_t g = 0; g < n_grains; ++g) info.n_rattlers += info.rattler[g];
  for (const auto& [i, j] : gg)
    if (!info.rattler[i] && !info.rattler[j]) ++info.n_contacts_backbone;
  for (std::size_t g = 0; g < n_grains && g < boundary_contacts.size(); ++g)
    if (!info.rattler[g])
      info.n_boundary_contacts_backbone += static_cast<std::size_t>(boundary_contacts[g]);
  const std::size_t n_back = n_grains - info.n_rattlers;
  if (n_back > 0) {
    info.Z = 2.0 * static_cast<double>(info.n_contacts_backbone) / static_cast<double>(n_back);
    info.Z_with_boundary = (2.0 * static_cast<double>(info.n_contacts_backbone) +
                            static_cast<double>(info.n_boundary_contacts_backbone)) /
                           static_cast<double>(n_back);
  }
  return info;
}

template <int D>
RattlerInfo find_rattlers(std::size_t n_grains, const ContactSet<D>& c) {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> gg;
  gg.reserve(c.grain.size());
  for (const auto& k : c.grain) gg.emplace_back(k.i, k.j);
  std::vector<int> b(n_grains, 0);
  for (const auto& k : c.wall) ++b[k.i];
  for (const auto& k : c.plate) ++b[k.i];
  return find_rattlers(n_grains, gg, b, D + 1);
}

template ContactSet<2> find_contacts<2>(const System<2>&, double, double);
template ContactSet<3> find_contacts<3>(const System<3>&, double, double);
template ContactSet<2> find_contacts<2>(const System<2>&, const contact::ContactLaw&, double);
template ContactSet<3> find_contacts<3>(const System<3>&, const contact::ContactLaw&, double);
template RattlerInfo find_rattlers<2>(std::size_t, const ContactSet<2>&);
template RattlerInfo find_rattlers<3>(std::size_t, const ContactSet<3>&);

}  // namespace ys::measure
