// Deterministic random numbers for the resampling methods (bootstrap, GOF p-values).
// Only the engine (std::mt19937_64, fully specified by the standard) is used; the
// distributions are written out here because std::*_distribution may differ between
// standard libraries, and results must be reproducible from the seed alone.
// The engine's generator for the physics is core/rng.hpp's ys::Rng (xoshiro256**); this one
// keeps mt19937_64 because every committed analysis's bootstrap was drawn from it (another
// generator would move every interval by its Monte Carlo noise). The seed mixer is one:
// derive_seed is core's splitmix64.
#pragma once
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <random>

#include "yieldscale/core/rng.hpp"

namespace ys::analysis {

class ResampleRng {
 public:
  explicit ResampleRng(std::uint64_t seed) : engine_(seed) {}
  // Uniform in [0, 1) with 53 random bits.
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  // Exponential with the given mean, by inversion.
  double exponential(double mean) { return -mean * std::log1p(-uniform()); }
  // Index in [0, n); the modulo bias (n / 2^64) is negligible for sample sizes.
  std::size_t index(std::size_t n) { return static_cast<std::size_t>(engine_() % n); }

 private:
  std::mt19937_64 engine_;
};

// Derives an independent stream seed from a base seed and a stream number: core's splitmix64
// from the state seed + stream * golden (its first output, as the analysis always drew).
inline std::uint64_t derive_seed(std::uint64_t seed, std::uint64_t stream) {
  std::uint64_t state = seed + 0x9E3779B97F4A7C15ULL * stream;
  return splitmix64(state);
}

}  // namespace ys::analysis
