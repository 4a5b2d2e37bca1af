#include "yieldscale/geometry/riverbed.hpp"

#include <algorithm>

namespace ys::geometry {

System<2> assemble_riverbed(const Params& p, const std::vector<Vec<2>>& grains,
                            const std::vector<double>& diameters, dynamics::Plate<2>& plate) {
  System<2> sys;
  sys.box.L = p.L;
  const double B = p.B();
  for (std::size_t i = 0; i < grains.size(); ++i) {
    const double d = diameters[i];
    const double m = d * d;  // m_i = (D_i/D)^2
    const double b = p.drag_scaling == "mass" ? B * m : p.drag_scaling == "diameter" ? B * d : B;
    Vec<2> x = grains[i];
    sys.box.wrap(x);
    sys.add(x, d, m, b, Kind::grain);
  }
  sys.n_grains = grains.size();
  sys.wall_begin = sys.size();
  for (int ix = 0; ix < p.L; ++ix) sys.add(Vec<2>{ix + 0.5, 0.0}, 1.0, 1.0, B, Kind::wall);
  sys.plate_begin = sys.size();  // no plate particles
  plate = dynamics::Plate<2>{};
  plate.mass = 0.0;
  plate.drag = 0.0;
  return sys;
}

double bed_height(const System<2>& sys) {
  double h = 0.0;
  for (std::size_t i = 0; i < sys.n_grains; ++i)
    h = std::max(h, sys.pos[i][1] + 0.5 * sys.diameter[i]);
  return h;
}

}  // namespace ys::geometry
