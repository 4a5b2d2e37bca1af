// `mpirun -n 3 yieldscale campaign run` gives the rows of a single-process run.
#include <gtest/gtest.h>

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
  const RunResult mpi = run_program(YS_MPIEXEC, {"-n", "3", "--oversubscribe", YS_EXE, "campaign",
                                                 "run", dir / "mpi.toml"}, root_env);
  ASSERT_EQ(mpi.exit_code, 0) << mpi.err;
  EXPECT_EQ(ran_trials(mpi.err), 18) << mpi.err;
  EXPECT_EQ(comparable_rows(dir / "mpi.db"), comparable_rows(dir / "one.db"));
  // A rerun under MPI finds nothing to do; a refused change stops every rank with exit code 2.
  const RunResult again = run_program(YS_MPIEXEC, {"-n", "3", "--oversubscribe", YS_EXE,
                                                   "campaign", "run", dir / "mpi.toml"}, root_env);
  EXPECT_EQ(ran_trials(again.err), 0) << again.err;
  write_file(dir / "mpi.toml", campaign_toml("[3, 4]", "[0.1]", 3, "Gamma = 4\n"));
  const RunResult refused = run_program(YS_MPIEXEC, {"-n", "3", "--oversubscribe", YS_EXE,
                                                     "campaign", "run", dir / "mpi.toml"}, root_env);
  EXPECT_NE(refused.exit_code, 0);
  EXPECT_NE(refused.err.find("key 'Gamma'"), std::string::npos) << refused.err;
}

}  // namespace
}  // namespace ys::campaign::test
