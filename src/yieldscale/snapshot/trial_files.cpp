#include "yieldscale/snapshot/trial_files.hpp"

#include "yieldscale/snapshot/extxyz.hpp"
#include "yieldscale/snapshot/lammps_data.hpp"

namespace ys::snapshot {
namespace {

class SnapshotFiles final : public protocol::SnapshotWriter {
 public:
  void packing(const std::string& stem, const protocol::Packing& k,
               const Params& p) const override {
    write_extxyz(stem + ".extxyz", k, p);
    write_lammps_data(stem + ".data", k, p);
  }
  void state(const std::string& stem, const System<2>& sys, const dynamics::Plate<2>* plate,
             const Params& p, const std::string& outcome,
             const protocol::FrameInfo& at) const override {
    both<2>(stem, sys, plate, p, outcome, at);
  }
  void state(const std::string& stem, const System<3>& sys, const dynamics::Plate<3>* plate,
             const Params& p, const std::string& outcome,
             const protocol::FrameInfo& at) const override {
    both<3>(stem, sys, plate, p, outcome, at);
  }
  void frame(const std::string& path, const System<2>& sys, const dynamics::Plate<2>* plate,
             const Params& p, const protocol::FrameInfo& at) const override {
    write_extxyz<2>(path, sys, plate, p, "running", true, at);
  }
  void frame(const std::string& path, const System<3>& sys, const dynamics::Plate<3>* plate,
             const Params& p, const protocol::FrameInfo& at) const override {
    write_extxyz<3>(path, sys, plate, p, "running", true, at);
  }

 private:
  template <int D>
  static void both(const std::string& stem, const System<D>& sys, const dynamics::Plate<D>* plate,
                   const Params& p, const std::string& outcome, const protocol::FrameInfo& at) {
    write_extxyz<D>(stem + ".extxyz", sys, plate, p, outcome, false, at);
    write_lammps_data<D>(stem + ".data", sys, plate);
  }
};

}  // namespace

const protocol::SnapshotWriter& snapshot_files() {
  static const SnapshotFiles files;
  return files;
}

}  // namespace ys::snapshot
