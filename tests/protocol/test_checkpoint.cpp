// Checkpoints of a running stage (protocol/checkpoint.hpp) resume bitwise: a trial interrupted
// in-process (the checkpoint sink throws, as a kill would stop it) and continued from its last
// checkpoint gives the very result of the uninterrupted trial, in either stage, in 2D, 3D and the
// riverbed. Also: the blob round trip, and the step and wall-clock limits of a stage.
#include <bit>
#include <optional>

#include <gtest/gtest.h>

#include "yieldscale/protocol/trial.hpp"

namespace ys {
namespace {

struct Interrupted {};

// to_json without the wall-clock fields (the only ones that may differ).
nlohmann::json comparable(const protocol::TrialResult& r) {
  nlohmann::json j = protocol::to_json(r);
  j.erase("wall_s");
  j["prepare"].erase("wall_s");
  j["shear"].erase("wall_s");
  return j;
}

// Runs the trial, interrupting it at the n-th checkpoint of `stage` (every 1024 steps), then
// resumes from that checkpoint (through its bytes) and returns the result.
protocol::TrialResult interrupted_then_resumed(const Params& p, const std::string& stage, int n,
                                               long* steps_at_interrupt) {
  std::optional<protocol::Checkpoint> saved;
  int seen = 0;
  protocol::TrialOptions opt;
  opt.checkpoint_every_s = 1e-12;  // at every check (every 1024 steps)
  opt.checkpoint = [&](const protocol::Checkpoint& c) {
    if (c.stage != stage) return;
    saved = protocol::decode_checkpoint(protocol::encode_checkpoint(c));
    if (++seen == n) throw Interrupted{};
  };
  EXPECT_THROW(protocol::run_trial(p, opt), Interrupted)
      << "the trial ended before checkpoint " << n;
  EXPECT_TRUE(saved.has_value());
  *steps_at_interrupt = saved ? saved->steps : -1;
  protocol::TrialOptions resume;
  resume.resume = &*saved;
  return protocol::run_trial(p, resume);
}

void expect_bitwise_resume(const Params& p, const std::string& stage, int n) {
  const protocol::TrialResult ref = protocol::run_trial(p);
  ASSERT_NE(ref.outcome, protocol::Outcome::failed) << ref.reason;
  long at = 0;
  const protocol::TrialResult r = interrupted_then_resumed(p, stage, n, &at);
  EXPECT_GT(at, 0);
  EXPECT_EQ(comparable(r).dump(), comparable(ref).dump()) << "stage " << stage << " at step " << at;
  EXPECT_EQ(std::bit_cast<std::uint64_t>(r.strain_ms), std::bit_cast<std::uint64_t>(ref.strain_ms));
}

Params small_2d() {
  Params p;
  p.L = 6;
  p.sigma = 0.3;
  p.f_tol = 1e-4;
  p.gamma_max = 1.0;
  return p;
}

TEST(Checkpoint, BlobRoundTripIsExact) {
  protocol::Checkpoint c;
  c.stage = "shear";
  c.dim = 3;
  c.pos = {0.1, 0.2, 0.3, 1.0 / 3.0, -0.0, 1e-300};
  c.ref = {1, 2, 3, 4, 5, 6};
  c.vel = {-1, -2, -3, -4, -5, std::nextafter(1.0, 2.0)};
  c.plate_x = {1.5, 2.5, 3.5};
  c.plate_v = {1e-9, 0, 0};
  c.time = 12.25;
  c.mean_dx = 0.125;
  c.steps = 123456789;
  c.n_builds = 42;
  c.book = {3, 13.5, 0.001, 0.0007, 9.5};
  c.code_version = "yieldscale test";
  const auto bytes = protocol::encode_checkpoint(c);
  const auto d = protocol::decode_checkpoint(bytes);
  EXPECT_EQ(protocol::encode_checkpoint(d), bytes);
  EXPECT_EQ(d.stage, "shear");
  EXPECT_EQ(d.steps, 123456789);
  EXPECT_EQ(std::bit_cast<std::uint64_t>(d.vel[5]), std::bit_cast<std::uint64_t>(c.vel[5]));
  auto cut = bytes;
  cut.pop_back();
  EXPECT_THROW(protocol::decode_checkpoint(cut), std::runtime_error);
}

TEST(Checkpoint, ShearStageResumesBitwise2D) { expect_bitwise_resume(small_2d(), "shear", 5); }

TEST(Checkpoint, PreparationResumesBitwise2D) { expect_bitwise_resume(small_2d(), "prepare", 20); }

TEST(Checkpoint, ShearStageResumesBitwise3D) {
  Params p = small_2d();
  p.dim = 3;
  p.L = 4;
  expect_bitwise_resume(p, "shear", 3);
}

TEST(Checkpoint, RiverbedResumesBitwise) {  // no plate, body force, no-slip wall, mean_dx
  Params p;
  p.geometry = "riverbed";
  p.L = 8;
  p.sigma = 0.6;
  p.f_tol = 1e-4;
  p.gamma_max = 2.0;
  expect_bitwise_resume(p, "shear", 4);
}

TEST(StageLimits, StepLimitCensorsWithItsReason) {
  Params p = small_2d();
  p.max_steps = 1000;
  const auto r = protocol::run_trial(p);
  EXPECT_EQ(r.outcome, protocol::Outcome::censored);
  EXPECT_EQ(r.reason, "preparation: max_steps = 1000 reached");
  EXPECT_EQ(r.prep.steps, 1000);
  EXPECT_EQ(protocol::to_json(r)["params"]["max_steps"], 1000);
  // A limit the trial never reaches changes nothing.
  Params q = small_2d();
  const auto ref = protocol::run_trial(q);
  q.max_steps = 1000000000;
  nlohmann::json a = comparable(ref), b = comparable(protocol::run_trial(q));
  a["params"].erase("max_steps");
  b["params"].erase("max_steps");
  EXPECT_EQ(a.dump(), b.dump());
}

TEST(StageLimits, ShearStepLimitAppliesToTheShearStage) {
  Params p = small_2d();
  const auto k = protocol::prepare(p);  // no limit
  ASSERT_EQ(k.prep.outcome, protocol::Outcome::ms);
  p.max_steps = 5000;  // counted per stage: the shear's own steps
  p.sigma = 2.0;       // flows: far more than 5000 steps to gamma_max
  p.gamma_max = 10.0;
  const auto r = protocol::shear(p, k);
  EXPECT_EQ(r.outcome, protocol::Outcome::censored);
  EXPECT_EQ(r.shear.steps, 5000);
  EXPECT_EQ(r.reason, "max_steps = 5000 reached");
  EXPECT_GT(r.strain_ms, 0.0);  // the strain reached, a lower bound
}

TEST(StageLimits, WallClockLimitCensorsWithItsReason) {
  Params p;
  p.L = 30;  // a preparation of many seconds
  p.max_wall_s = 0.2;
  const auto r = protocol::run_trial(p);
  EXPECT_EQ(r.outcome, protocol::Outcome::censored);
  EXPECT_NE(r.reason.find("max_wall_s = 0.2 reached"), std::string::npos) << r.reason;
  EXPECT_GE(r.prep.wall_s, 0.2);
  EXPECT_LT(r.prep.wall_s, 5.0);
}

TEST(StageLimits, WallClockLimitHoldsForLargeSystems) {
  // 1.6e5 grains: a step takes milliseconds, so the clock is read every few steps (1024 steps
  // here would overshoot the limit by seconds).
  Params p;
  p.L = 400;
  p.max_wall_s = 0.3;
  const auto k = protocol::prepare(p);
  EXPECT_EQ(k.prep.outcome, protocol::Outcome::censored);
  EXPECT_GE(k.prep.wall_s, 0.3);
  // The check that cannot be fooled by a loaded machine: the stage stopped before one old
  // clock interval of 1024 steps (the limit is crossed within ~100 steps on an idle core). The
  // wall bound is loose, as in WallClockLimitCensorsWithItsReason: a step under load took 0.15 s.
  EXPECT_LT(k.prep.steps, 1024);
  EXPECT_LT(k.prep.wall_s, 5.0) << "after " << k.prep.steps << " steps";
}

}  // namespace
}  // namespace ys
