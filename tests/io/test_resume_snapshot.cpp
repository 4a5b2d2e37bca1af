// A trial resumed from its initial snapshot gives bitwise the same shear stage as the
// uninterrupted trial; the final snapshot holds the final packing.
#include <gtest/gtest.h>

#include <filesystem>

#include "yieldscale/protocol/trial.hpp"
#include "yieldscale/snapshot/extxyz.hpp"
#include "yieldscale/snapshot/trial_files.hpp"

namespace ys {
namespace {

nlohmann::json comparable(const protocol::TrialResult& r) {
  nlohmann::json j = protocol::to_json(r);
  j.erase("wall_s");
  j.erase("prepare");  // the snapshot holds the packing, not the preparation's step counts
  j["shear"].erase("wall_s");
  return j;
}

template <int D>
void resume_matches(int L) {
  Params p;
  p.dim = D;
  p.L = L;
  p.sigma = 0.1;
  p.seed = 8;
  const auto dir = std::filesystem::temp_directory_path() / ("ys_resume_" + std::to_string(D));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  protocol::TrialOptions opt;
  opt.snapshot_dir = dir.string();
  opt.snapshot_writer = &snapshot::snapshot_files();
  const auto full = protocol::run_trial(p, opt);
  ASSERT_EQ(full.outcome, protocol::Outcome::ms);
  const std::string stem = protocol::snapshot_stem(p, dir.string());
  for (const char* f : {"_initial.extxyz", "_initial.data", "_final.extxyz", "_final.data"})
    EXPECT_TRUE(std::filesystem::exists(stem + f)) << f;
  const auto k = snapshot::read_snapshot(stem + "_initial.extxyz");
  const auto resumed = protocol::shear(p, k, protocol::TrialOptions{});
  EXPECT_EQ(comparable(resumed), comparable(full));
  EXPECT_EQ(resumed.strain_ms, full.strain_ms);  // bitwise
  const auto fin = snapshot::read_snapshot(stem + "_final.extxyz");
  EXPECT_EQ(fin.plate_y, full.y_final);
  std::filesystem::remove_all(dir);
}

TEST(ResumeSnapshot, Bitwise2D) { resume_matches<2>(6); }
TEST(ResumeSnapshot, Bitwise3D) { resume_matches<3>(4); }

}  // namespace
}  // namespace ys
