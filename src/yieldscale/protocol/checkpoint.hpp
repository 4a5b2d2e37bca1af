// The state of a running stage, enough to continue it bitwise (campaigns store it every
// checkpoint_every_s of wall time, docs/campaigns.md "Checkpoints"):
//   - the integrator's state: every particle's position and velocity (grains in their current,
//     spatially sorted order), the plate's unwrapped position and velocity, time, step count,
//     the riverbed's accumulated mean displacement;
//   - the neighbour state: every particle's position at the last neighbour build, and the
//     wall-free cell's tilt and height then (periodic_shear; the list is
//     rebuilt from those on restore, which gives the very list in use: the grain sort of sorted
//     positions is the identity), and the build count;
//   - run_to_ms's bookkeeping (StageBook): builds and plate height at the stage start, the
//     inertial-number sums, the wall time spent before the checkpoint.
// Forces are not stored: they are a function of the positions and the list and are recomputed
// exactly on restore (ShearSim::restore). The code version is part of the blob: a checkpoint of
// another build is not resumed (the campaign starts that trial afresh).
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace ys::protocol {

// run_to_ms's running totals (protocol/stage.hpp).
struct StageBook {
  long builds0 = 0;           // neighbour builds of the sim when the stage started
  double h0 = 0.0;            // plate height when the stage started
  double inertial_sum = 0.0;  // sum over steps of the inertial number
  double max_inertial = 0.0;
  double wall_before = 0.0;  // wall seconds of the stage before this (resumed) run
};

struct Checkpoint {
  std::string stage;  // "prepare" | "shear"
  int dim = 2;
  std::vector<double> pos, ref, vel;  // every particle, dim values each
  std::array<double, 3> plate_x{}, plate_v{};
  std::array<double, 3> plate_ref{};  // the wall-free cell (tilt, height) at the last build
  double time = 0.0;
  double mean_dx = 0.0;
  long steps = 0;
  long n_builds = 0;
  StageBook book;
  std::vector<double> observers;  // sums of the stage's read-only observers (the flow profile)
  std::string code_version;       // protocol::version_string() of the build that wrote it

  std::size_t n_particles() const {
    return dim > 0 ? pos.size() / static_cast<std::size_t>(dim) : 0;
  }
};

// Exact bytes (raw IEEE doubles, little-endian host order as the packing BLOB); decode throws
// std::runtime_error on a truncated or foreign blob.
std::vector<std::uint8_t> encode_checkpoint(const Checkpoint& c);
Checkpoint decode_checkpoint(const std::vector<std::uint8_t>& bytes);

}  // namespace ys::protocol
