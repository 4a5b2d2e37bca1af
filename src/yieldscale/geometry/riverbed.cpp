#include "yieldscale/geometry/riverbed.hpp"

#include <algorithm>

namespace ys::geometry {

System<2> assemble_riverbed(const Params& p, const std::vector<Vec<2>>& grains,
                            const std::vector<double>& diameters) {
  System<2> sys;
  sys.box.L = p.L;
  add_grains<2>(sys, p, grains, diameters);
  sys.wall_begin = sys.size();
  for (int ix = 0; ix < p.L; ++ix) sys.add(Vec<2>{ix + 0.5, 0.0}, 1.0, 1.0, p.B(), Kind::wall);
  sys.plate_begin = sys.size();  // no plate particles
  return sys;
}

double bed_height(const System<2>& sys) {
  double h = 0.0;
  for (std::size_t i = 0; i < sys.n_grains; ++i)
    h = std::max(h, sys.pos[i][1] + 0.5 * sys.diameter[i]);
  return h;
}

}  // namespace ys::geometry
