// `mpirun -n 3 yieldscale campaign run` gives the rows of a single-process run, and resumes a
// trial killed mid-way from its checkpoint (rank 0 ships it to a worker) bitwise.
#include <chrono>
#include <filesystem>
#include <thread>

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>

#include "campaign_test_util.hpp"

namespace ys::campaign::test {
namespace {

TEST(CampaignMpi, ThreeRanksGiveTheRowsOfOneProcess) {
  const TempDir dir;
  const std::string grid = campaign_toml("[3, 4]", "[0.1, 0.3, 0.5]", 3);
  write_file(dir / "one.toml", grid);
  write_file(dir / "mpi.toml", grid);
  const RunResult one = yieldscale({"campaign", "run", dir / "one.toml", "--jobs", "1"});
  ASSERT_EQ(one.exit_code, 0) << one.err;
  const std::vector<std::string> root_env{"OMPI_ALLOW_RUN_AS_ROOT=1",
                                          "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1"};
  const RunResult mpi = run_program(
      YS_MPIEXEC, {"-n", "3", "--oversubscribe", YS_EXE, "campaign", "run", dir / "mpi.toml"},
      root_env);
  ASSERT_EQ(mpi.exit_code, 0) << mpi.err;
  EXPECT_EQ(ran_trials(mpi.err), 18) << mpi.err;
  EXPECT_EQ(comparable_rows(dir / "mpi.db"), comparable_rows(dir / "one.db"));
  // A rerun under MPI finds nothing to do; a refused change stops every rank with exit code 2.
  const RunResult again = run_program(
      YS_MPIEXEC, {"-n", "3", "--oversubscribe", YS_EXE, "campaign", "run", dir / "mpi.toml"},
      root_env);
  EXPECT_EQ(ran_trials(again.err), 0) << again.err;
  write_file(dir / "mpi.toml", campaign_toml("[3, 4]", "[0.1]", 3, "Gamma = 4\n"));
  const RunResult refused = run_program(
      YS_MPIEXEC, {"-n", "3", "--oversubscribe", YS_EXE, "campaign", "run", dir / "mpi.toml"},
      root_env);
  EXPECT_NE(refused.exit_code, 0);
  EXPECT_NE(refused.err.find("key 'Gamma'"), std::string::npos) << refused.err;
}

TEST(CampaignMpi, ResumesACheckpointBitwise) {
  const TempDir dir;
  const std::string grid = campaign_toml("[16]", "[0.3]", 1, "checkpoint_every_s = 0.2\n");
  write_file(dir / "ref.toml", grid);
  write_file(dir / "k.toml", grid);
  const RunResult ref = yieldscale({"campaign", "run", dir / "ref.toml", "--jobs", "1"});
  ASSERT_EQ(ref.exit_code, 0) << ref.err;
  // A thread run killed once a checkpoint is stored and no row is.
  const pid_t pid =
      spawn_yieldscale({"campaign", "run", dir / "k.toml", "--jobs", "1"}, dir / "err");
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (std::chrono::steady_clock::now() < deadline) {
    if (std::filesystem::exists(dir / "k.db")) {
      const RunResult q = run_program(
          "/usr/bin/sqlite3", {"-readonly", dir / "k.db", "SELECT COUNT(*) FROM checkpoints"});
      if (q.exit_code == 0 && !q.out.empty() && q.out != "0\n") break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the run finished before it was killed";
  ASSERT_EQ(count_trials(dir / "k.db"), 0);
  const std::vector<std::string> root_env{"OMPI_ALLOW_RUN_AS_ROOT=1",
                                          "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1"};
  const RunResult mpi = run_program(
      YS_MPIEXEC, {"-n", "2", "--oversubscribe", YS_EXE, "campaign", "run", dir / "k.toml"},
      root_env);
  ASSERT_EQ(mpi.exit_code, 0) << mpi.err;
  EXPECT_NE(mpi.err.find("stages resumed"), std::string::npos) << mpi.err;
  EXPECT_EQ(mpi.err.find(" 0 stages resumed"), std::string::npos) << mpi.err;
  EXPECT_EQ(comparable_rows(dir / "k.db"), comparable_rows(dir / "ref.db"));
}

}  // namespace
}  // namespace ys::campaign::test
