// Deterministic random numbers for the resampling methods (bootstrap, GOF p-values).
// Only the engine (std::mt19937_64, fully specified by the standard) is used; the
// distributions are written out here because std::*_distribution may differ between
// standard libraries, and results must be reproducible from the seed alone.
#pragma once
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <random>

namespace ys::analysis {

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}
  // Uniform in [0, 1) with 53 random bits.
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  // Exponential with the given mean, by inversion.
  double exponential(double mean) { return -mean * std::log1p(-uniform()); }
  // Index in [0, n); the modulo bias (n / 2^64) is negligible for sample sizes.
  std::size_t index(std::size_t n) { return static_cast<std::size_t>(engine_() % n); }

 private:
  std::mt19937_64 engine_;
};

// Derives an independent stream seed from a base seed and a stream number (splitmix64).
inline std::uint64_t derive_seed(std::uint64_t seed, std::uint64_t stream) {
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ULL * (stream + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

}  // namespace ys::analysis
