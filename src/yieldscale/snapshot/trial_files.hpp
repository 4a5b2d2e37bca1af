// The snapshot files of a trial (protocol::SnapshotWriter): extended XYZ (extxyz.hpp) and LAMMPS
// data (lammps_data.hpp) of the initial and final packings, and the frames of the shear stage's
// trajectory. Set TrialOptions::snapshot_writer = &io::snapshot_files() with snapshot_dir.
#pragma once
#include "yieldscale/protocol/trial.hpp"

namespace ys::snapshot {

const protocol::SnapshotWriter& snapshot_files();

}  // namespace ys::snapshot
