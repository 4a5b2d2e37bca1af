// Memory a trial needs, estimated before anything is allocated, and the memory this process may
// use; a trial that cannot fit is refused with both figures (exit 2) instead of dying with
// std::bad_alloc (or being killed by the OOM killer) part-way.
// The estimate is per particle, from measured resident sizes with about 40 % to spare:
// 600 B per grain in 3D (docs/performance.md: 419 B per grain for a dense 3D system of 1e6
// grains, everything included) and 450 B in 2D (210 B per grain measured for the sparse start of
// 1e6 2D grains; a dense 2D packing has about 3 half-list pairs per grain at 45 B each), plus
// 300 B per wall and plate particle and 32 MB for the program.
#pragma once
#include <cstdint>
#include <string>

#include "yieldscale/io/params.hpp"

namespace ys::io {

double estimated_trial_bytes(const Params& p);
// min(MemAvailable, the cgroup's memory.max); 0 when unknown (then nothing is refused).
double available_memory_bytes();
// Throws ConfigError when `copies` trials of p (campaign threads) cannot fit, or when the
// particle count exceeds the engine's 32-bit particle indices.
void check_memory(const Params& p, const std::string& where, int copies = 1);

std::string format_bytes(double bytes);  // "1.3 GB"

}  // namespace ys::io
