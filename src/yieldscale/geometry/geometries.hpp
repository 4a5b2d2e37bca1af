// The geometries, listed once: visit_geometry(p, f) calls f with the geometry type that
// Params::geometry and Params::dim name (geometry.hpp), so a trial dispatches once. Adding a
// geometry: its type in its own files (geometry.hpp lists the members) and one line here.
#pragma once
#include <fmt/format.h>

#include "yieldscale/geometry/periodic_shear.hpp"
#include "yieldscale/geometry/riverbed.hpp"
#include "yieldscale/geometry/simple_shear.hpp"
#include "yieldscale/io/key_table.hpp"

namespace ys::geometry {

template <class F>
decltype(auto) visit_geometry(const Params& p, F&& f) {
  if (p.riverbed()) {
    if (p.dim != 2)
      throw io::ConfigError(fmt::format(
          "key 'geometry' = 'riverbed' needs dim = 2, not dim = {} (allowed: 'shear' in 2D or 3D, "
          "'riverbed' in 2D)",
          p.dim));
    return f(Riverbed{});
  }
  if (p.periodic_shear()) {
    if (p.dim == 2) return f(PeriodicShear<2>{});
    return f(PeriodicShear<3>{});
  }
  if (p.dim == 2) return f(SimpleShear<2>{});
  return f(SimpleShear<3>{});
}

}  // namespace ys::geometry
