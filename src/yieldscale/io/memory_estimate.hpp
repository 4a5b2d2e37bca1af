// Memory a trial needs, estimated before anything is allocated, and the memory this process may
// use; a trial that cannot fit is refused with both figures (exit 2) instead of dying with
// std::bad_alloc (or being killed by the OOM killer) part-way.
// The estimate counts the engine's arrays per particle (System, integrator, Verlet reference,
// cell list, grain sort, the packing and placement copies: about 240 B in 2D, 300 B in 3D) and
// per neighbour pair (list, image code, the kernel's pair data: 45 B in 2D, 53 B in 3D, times 1.5
// for vector growth) at the densest packing's pair count with the skin (4.5 pairs per grain in
// 2D, 7.3 in 3D, half list); docs/performance.md has the measured resident sizes.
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
