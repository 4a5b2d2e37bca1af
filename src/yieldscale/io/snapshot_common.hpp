// Shared helpers of the snapshot writers (io/snapshot_extxyz, io/snapshot_lammps).
#pragma once
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "yieldscale/geometry/simple_shear.hpp"
#include "yieldscale/io/key_table.hpp"
#include "yieldscale/protocol/trial.hpp"

namespace ys::io::snapshot_detail {

// The shortest text that reads back (strtod) as the same double: 0.7, not 0.69999999999999996.
inline std::string real(double x) { return fmt::format("{}", x); }

// The System of a stored Packing (as protocol::shear builds it). p.dim and p.L must match.
template <int D>
System<D> assemble_packing(const protocol::Packing& k, const Params& p, dynamics::Plate<D>& plate) {
  if (k.dim != D || k.L != p.L || p.dim != D)
    throw ConfigError(fmt::format("snapshot: packing (dim {}, L {}) does not match params (dim {}, L {})",
                                  k.dim, k.L, p.dim, p.L));
  std::vector<Vec<D>> x(k.n_grains());
  for (std::size_t i = 0; i < x.size(); ++i)
    for (int a = 0; a < D; ++a) x[i][a] = k.pos[i * D + a];
  return geometry::assemble<D>(p, x, k.diameter, k.plate_x, k.plate_y, plate, k.plate_z);
}

// Writes (or appends) text to path or throws ConfigError.
inline void write_text(const std::string& path, const std::string& text, bool append = false) {
  std::FILE* f = std::fopen(path.c_str(), append ? "ab" : "wb");
  if (!f) throw ConfigError(fmt::format("cannot open '{}' for writing", path));
  const bool ok = std::fwrite(text.data(), 1, text.size(), f) == text.size();
  if (std::fclose(f) != 0 || !ok) throw ConfigError(fmt::format("error writing '{}'", path));
}

}  // namespace ys::io::snapshot_detail
