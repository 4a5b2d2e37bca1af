// Reliability of the store and the runner (issue 17): outputs never overwrite inputs, a damaged
// or read-only database is refused with exit 2 and left as it was, one runner per database
// (leases), a trial killed mid-way resumes bitwise from its checkpoint, and the work plan is lazy.
#include <chrono>
#include <filesystem>
#include <thread>

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "campaign_test_util.hpp"
#include "yieldscale/campaign/work_plan.hpp"

namespace ys::campaign::test {
namespace {

std::string sql(const std::string& db, const std::string& query) {
  const RunResult r = run_program("/usr/bin/sqlite3", {db, query});
  EXPECT_EQ(r.exit_code, 0) << query << ": " << r.err;
  return r.out;
}

long sql_long(const std::string& db, const std::string& query) {
  const std::string out = sql(db, query);
  return out.empty() ? -1 : std::stol(out);
}

void run_ok(const std::string& file) {
  const RunResult r = yieldscale({"campaign", "run", file, "--jobs", "1"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
}

void expect_refused(const RunResult& r, const std::string& message) {
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
}

// One trial lasting seconds (L 16), so that a run can be caught in the middle of it.
std::string long_trial_toml(const std::string& extra) {
  return campaign_toml("[16]", "[0.3]", 1, extra);
}

TEST(Reliability, ExportOntoItsDatabaseIsRefusedAndTheRowsStay) {
  const TempDir dir;
  write_file(dir / "c.toml", campaign_toml("[3]", "[0.1, 0.3]", 2));
  run_ok(dir / "c.toml");
  const std::string bytes = read_file(dir / "c.db");
  const auto rows = comparable_rows(dir / "c.db");
  ASSERT_EQ(rows.size(), 4u);
  for (const std::string& spelling : {dir / "c.db", dir.path + "/./c.db"}) {
    expect_refused(
        yieldscale({"campaign", "export", dir / "c.db", "--format", "csv", "-o", spelling}),
        "refusing to overwrite an input");
    EXPECT_EQ(read_file(dir / "c.db"), bytes);
  }
  EXPECT_EQ(comparable_rows(dir / "c.db"), rows);
  // analyze and report into the database's own path: refused too.
  expect_refused(yieldscale({"analyze", dir / "c.db", "-o", dir / "c.db"}),
                 "refusing to overwrite");
  expect_refused(yieldscale({"report", dir / "c.db", "-o", dir / "c.db"}), "refusing to overwrite");
  EXPECT_EQ(read_file(dir / "c.db"), bytes);
}

TEST(Reliability, AFailedExportLeavesAnExistingOutputAlone) {
  const TempDir dir;
  write_file(dir / "keep.txt", "precious\n");
  expect_refused(yieldscale({"campaign", "export", dir / "missing.db", "--format", "csv", "-o",
                             dir / "keep.txt"}),
                 "no such campaign database");
  EXPECT_EQ(read_file(dir / "keep.txt"), "precious\n");
  // A good export replaces it whole, and leaves no temporary behind.
  write_file(dir / "c.toml", campaign_toml("[3]", "[0.1]", 1));
  run_ok(dir / "c.toml");
  const RunResult r =
      yieldscale({"campaign", "export", dir / "c.db", "--format", "csv", "-o", dir / "keep.txt"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(read_file(dir / "keep.txt").rfind("L,sigma,trial", 0), 0u);
  for (const auto& f : std::filesystem::directory_iterator(dir.path))
    EXPECT_EQ(f.path().filename().string().find(".tmp-"), std::string::npos) << f.path();
  // Into a missing directory: refused before anything runs.
  expect_refused(yieldscale({"campaign", "export", dir / "c.db", "--format", "csv", "-o",
                             dir / "nodir/out.csv"}),
                 "does not exist");
}

TEST(Reliability, ADamagedDatabaseIsRefusedAndNotExtended) {
  const TempDir dir;
  write_file(dir / "c.toml", campaign_toml("[3]", "[0.1, 0.3]", 3));
  run_ok(dir / "c.toml");
  const long page_size = sql_long(dir / "c.db", "PRAGMA page_size");
  const long root =
      sql_long(dir / "c.db", "SELECT rootpage FROM sqlite_master WHERE name = 'trials'");
  ASSERT_GT(root, 1);
  {  // garbage over the trials table's root page (page numbers start at 1)
    std::string bytes = read_file(dir / "c.db");
    ASSERT_GE(static_cast<long>(bytes.size()), root * page_size);
    for (long i = (root - 1) * page_size; i < (root - 1) * page_size + 64; ++i) bytes[i] = '\x7f';
    write_file(dir / "c.db", bytes);
  }
  const std::string damaged = read_file(dir / "c.db");
  write_file(dir / "c.toml", campaign_toml("[3]", "[0.1, 0.3, 0.5]", 3));  // would add 3 rows
  expect_refused(yieldscale({"campaign", "run", dir / "c.toml"}),
                 "the campaign database is damaged");
  EXPECT_EQ(read_file(dir / "c.db"), damaged);
}

TEST(Reliability, ADirectoryGivenAsDatabaseIsNamedSo) {
  const TempDir dir;
  std::filesystem::create_directory(dir / "d.db");
  expect_refused(yieldscale({"campaign", "status", dir / "d.db"}), "is a directory");
  expect_refused(yieldscale({"campaign", "export", dir / "d.db", "--format", "csv"}),
                 "is a directory");
  expect_refused(yieldscale({"analyze", dir / "d.db"}), "is a directory");
  write_file(dir / "c.toml", campaign_toml("[3]", "[0.1]", 1, "db = \"d.db\"\n"));
  expect_refused(yieldscale({"campaign", "run", dir / "c.toml"}), "is a directory");
}

TEST(Reliability, AReadOnlyDatabaseExitsTwo) {
  if (geteuid() != 0 || !std::filesystem::exists("/usr/bin/setpriv"))
    GTEST_SKIP() << "needs root and setpriv to run as another user (root ignores file modes)";
  const TempDir dir;
  ::chmod(dir.path.c_str(), 0755);
  write_file(dir / "c.toml", campaign_toml("[3]", "[0.1]", 1));
  run_ok(dir / "c.toml");
  ::chmod((dir / "c.toml").c_str(), 0644);
  ::chmod((dir / "c.db").c_str(), 0444);
  const std::string bytes = read_file(dir / "c.db");
  write_file(dir / "c.toml", campaign_toml("[3]", "[0.1, 0.3]", 1));
  const RunResult r =
      run_program("/usr/bin/setpriv", {"--reuid=65534", "--regid=65534", "--clear-groups", YS_EXE,
                                       "campaign", "run", dir / "c.toml"});
  expect_refused(r, "the campaign database is read-only");
  EXPECT_EQ(read_file(dir / "c.db"), bytes);
}

TEST(Reliability, ASecondRunnerIsRefusedAndAStaleLeaseTakenOver) {
  const TempDir dir;
  write_file(dir / "c.toml", campaign_toml("[3]", "[0.1]", 1));
  run_ok(dir / "c.toml");
  EXPECT_EQ(sql_long(dir / "c.db", "SELECT COUNT(*) FROM runners"), 0) << "the lease is given back";
  write_file(dir / "c.toml", campaign_toml("[3]", "[0.1, 0.3]", 1));
  // A live runner on another node (renewed just now): refused, nothing run.
  sql(dir / "c.db",
      "INSERT INTO runners VALUES (1, 'node-17', 4242, strftime('%s','now'), "
      "strftime('%s','now'))");
  expect_refused(yieldscale({"campaign", "run", dir / "c.toml"}),
                 "another `campaign run` is writing this database (host node-17, pid 4242");
  EXPECT_EQ(count_trials(dir / "c.db"), 1);
  // That lease, older than the expiry: its runner was killed on its node; taken over.
  sql(dir / "c.db", "UPDATE runners SET renewed_at = strftime('%s','now') - 1000");
  run_ok(dir / "c.toml");
  EXPECT_EQ(count_trials(dir / "c.db"), 2);
  // This host, a process that no longer exists (kill -9, then rerun at once): taken over.
  write_file(dir / "c.toml", campaign_toml("[3]", "[0.1, 0.3, 0.5]", 1));
  char host[256] = {};
  gethostname(host, sizeof host - 1);
  sql(dir / "c.db", std::string("INSERT INTO runners VALUES (1, '") + host +
                        "', 2147483000, strftime('%s','now'), strftime('%s','now'))");
  run_ok(dir / "c.toml");
  EXPECT_EQ(count_trials(dir / "c.db"), 3);
}

TEST(Reliability, TwoRealRunnersOnOneDatabase) {
  const TempDir dir;
  write_file(dir / "c.toml", long_trial_toml(""));
  const pid_t pid =
      spawn_yieldscale({"campaign", "run", dir / "c.toml", "--jobs", "1"}, dir / "err");
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (std::chrono::steady_clock::now() < deadline) {
    if (std::filesystem::exists(dir / "c.db") &&
        run_program("/usr/bin/sqlite3", {"-readonly", dir / "c.db", "SELECT COUNT(*) FROM runners"})
                .out == "1\n")
      break;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  const RunResult second = yieldscale({"campaign", "run", dir / "c.toml", "--jobs", "1"});
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the first run finished before the second started";
  expect_refused(second, "another `campaign run` is writing this database");
  EXPECT_EQ(ran_trials(second.err), -1);
}

TEST(Reliability, ATrialKilledMidwayResumesBitwiseFromItsCheckpoint) {
  const TempDir dir;
  write_file(dir / "ref.toml", long_trial_toml("checkpoint_every_s = 0\n"));
  run_ok(dir / "ref.toml");
  ASSERT_EQ(sql_long(dir / "ref.db", "SELECT COUNT(*) FROM checkpoints"), 0);

  write_file(dir / "k.toml", long_trial_toml("checkpoint_every_s = 0.2\n"));
  long killed_at = -1;
  for (int attempt = 0; attempt < 3 && killed_at < 0; ++attempt) {
    const pid_t pid =
        spawn_yieldscale({"campaign", "run", dir / "k.toml", "--jobs", "1"}, dir / "err");
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    long steps = -1;
    while (std::chrono::steady_clock::now() < deadline) {
      if (!std::filesystem::exists(dir / "k.db")) {  // (sqlite3 would create an empty file)
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
        continue;
      }
      const RunResult q = run_program(
          "/usr/bin/sqlite3", {"-readonly", dir / "k.db", "SELECT MAX(steps) FROM checkpoints"});
      if (q.exit_code == 0 && !q.out.empty() && q.out != "\n" && std::stol(q.out) > 0) {
        steps = std::stol(q.out);
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    kill(pid, SIGKILL);
    int status = 0;
    waitpid(pid, &status, 0);
    ASSERT_TRUE(WIFSIGNALED(status)) << "the run finished before it was killed";
    if (count_trials(dir / "k.db") == 0) killed_at = steps;
  }
  ASSERT_GT(killed_at, 0) << "no checkpoint before the kill";
  EXPECT_EQ(count_trials(dir / "k.db"), 0);

  const RunResult resumed = yieldscale({"campaign", "run", dir / "k.toml", "--jobs", "1"});
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_NE(resumed.err.find("stages resumed"), std::string::npos) << resumed.err;
  EXPECT_EQ(resumed.err.find(" 0 stages resumed"), std::string::npos) << resumed.err;
  EXPECT_EQ(comparable_rows(dir / "k.db"), comparable_rows(dir / "ref.db"));
  EXPECT_EQ(sql_long(dir / "k.db", "SELECT COUNT(*) FROM checkpoints"), 0)
      << "a checkpoint goes with the result that ends it";
}

TEST(Reliability, TheWorkPlanIsLazy) {
  CampaignSpec spec;
  spec.sizes = {3, 5};
  spec.sigmas = {0.1, 0.2};
  spec.trials = 1000000000;
  const std::set<TrialKey> done{
      {5, 0.1, 0}, {5, 0.2, 0}, {3, 0.1, 7}, {4, 0.1, 0}};  // (4: not in the grid)
  const WorkPlan plan(spec, done, {{5, 0}});
  EXPECT_EQ(plan.slots(), 2000000000u);
  EXPECT_EQ(plan.pending(), 4000000000L - 3);
  EXPECT_FALSE(plan.task(0).has_value()) << "L 5 trial 0 is done";
  const auto t = plan.task(1);
  ASSERT_TRUE(t.has_value());
  EXPECT_EQ(t->L, 5);
  EXPECT_EQ(t->trial, 1);
  EXPECT_FALSE(t->stored);
  const auto u = plan.task(1000000007);  // L 3, trial 7: only sigma 0.2 left
  ASSERT_TRUE(u.has_value());
  EXPECT_EQ(u->L, 3);
  EXPECT_EQ(u->sigmas, std::vector<double>{0.2});
  EXPECT_FALSE(plan.task(2000000000u).has_value());
}

}  // namespace
}  // namespace ys::campaign::test
