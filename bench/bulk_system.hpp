// The periodic 3D bulk the scaling and micro benchmarks use: n bidisperse grains (1 : ratio, half
// small) at random in a cube of side L periodic along every axis, no wall, no plate.
#pragma once
#include <cmath>

#include "yieldscale/core/rng.hpp"
#include "yieldscale/core/system.hpp"
#include "yieldscale/io/params.hpp"

inline ys::System<3> bulk_system(long n, double L, const ys::Params& p) {
  ys::System<3> sys;
  sys.box.L = L;
  sys.box.bulk = true;
  ys::Rng rng(1234);
  for (long i = 0; i < n; ++i) {
    const double d = (i % 2 == 0) ? 1.0 : p.ratio();
    const ys::Vec<3> x{{rng.uniform(0, L), rng.uniform(0, L), rng.uniform(0, L)}};
    sys.add(x, d, std::pow(d, 3), p.B(), ys::Kind::grain);
  }
  sys.n_grains = sys.wall_begin = sys.plate_begin = sys.size();
  return sys;
}
