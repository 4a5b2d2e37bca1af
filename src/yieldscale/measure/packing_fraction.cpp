#include "yieldscale/measure/packing_fraction.hpp"

namespace ys::measure {

template <int D>
double grain_volume(const System<D>& sys) {
  double v = 0.0;
  for (std::size_t i = 0; i < sys.n_grains; ++i) v += sphere_volume(D, sys.diameter[i]);
  return v;
}

template <int D>
double cell_volume(const System<D>& sys, double H) {
  const double L = sys.box.L;
  return (D == 2 ? L : L * L) * H;
}

template <int D>
double packing_fraction(const System<D>& sys, double H) {
  return grain_volume(sys) / cell_volume(sys, H);
}

template double grain_volume<2>(const System<2>&);
template double grain_volume<3>(const System<3>&);
template double cell_volume<2>(const System<2>&, double);
template double cell_volume<3>(const System<3>&, double);
template double packing_fraction<2>(const System<2>&, double);
template double packing_fraction<3>(const System<3>&, double);

}  // namespace ys::measure
