// End-to-end runs of `yieldscale campaign` (the executable): job counts, kill -9 and resume,
// extension, refused physics changes, bad files, status and export.
#include <chrono>
#include <thread>

#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <nlohmann/json.hpp>
#include <sstream>

#include "campaign_test_util.hpp"

namespace ys::campaign::test {
namespace {

const std::string kGrid = campaign_toml("[3, 4]", "[0.1, 0.3, 0.5]", 3);  // 18 tiny trials

std::string run_ok(const std::string& file, const std::string& jobs = "1") {
  const RunResult r = yieldscale({"campaign", "run", file, "--jobs", jobs});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return r.err;
}

TEST(CampaignRun, OneAndTwoJobsGiveIdenticalRows) {
  const TempDir dir;
  write_file(dir / "a.toml", kGrid);
  write_file(dir / "b.toml", kGrid);
  EXPECT_EQ(ran_trials(run_ok(dir / "a.toml", "1")), 18);
  EXPECT_EQ(ran_trials(run_ok(dir / "b.toml", "2")), 18);
  const auto a = comparable_rows(dir / "a.db");
  EXPECT_EQ(a.size(), 18u);
  EXPECT_EQ(a, comparable_rows(dir / "b.db"));
  // A rerun of a finished campaign does nothing.
  EXPECT_EQ(ran_trials(run_ok(dir / "a.toml", "2")), 0);
  EXPECT_EQ(a, comparable_rows(dir / "a.db"));
}

TEST(CampaignRun, KillNineThenRerunLosesAndDuplicatesNothing) {
  const TempDir dir;
  // Larger trials (L 6, 7), so the run can be caught in the middle.
  const std::string grid = campaign_toml("[6, 7]", "[0.1, 0.3, 0.5]", 3);
  write_file(dir / "ref.toml", grid);
  write_file(dir / "k.toml", grid);
  run_ok(dir / "ref.toml", "2");
  const long total = count_trials(dir / "ref.db");
  ASSERT_EQ(total, 18);

  const pid_t pid =
      spawn_yieldscale({"campaign", "run", dir / "k.toml", "--jobs", "2"}, dir / "err");
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (count_trials(dir / "k.db") < 4 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the run finished before it was killed";
  const long stored = count_trials(dir / "k.db");
  EXPECT_GE(stored, 4);
  EXPECT_LT(stored, total);

  EXPECT_EQ(ran_trials(run_ok(dir / "k.toml", "2")), total - stored);
  EXPECT_EQ(comparable_rows(dir / "k.db"), comparable_rows(dir / "ref.db"));
}

TEST(CampaignRun, ExtendingRunsOnlyTheNewTrials) {
  const TempDir dir;
  write_file(dir / "c.toml", campaign_toml("[3]", "[0.1, 0.3]", 2));
  const std::string first = run_ok(dir / "c.toml");
  EXPECT_EQ(ran_trials(first), 4);
  EXPECT_NE(first.find("(2 packings prepared, 0 reused)"), std::string::npos) << first;
  const auto old_rows = comparable_rows(dir / "c.db");

  write_file(dir / "c.toml", kGrid);  // more sizes, Sigma values and trials
  const std::string second = run_ok(dir / "c.toml", "2");
  EXPECT_EQ(ran_trials(second), 18 - 4);
  // L 3 trials 0, 1 reuse their stored packings; L 3 trial 2 and L 4 trials 0..2 are new.
  EXPECT_NE(second.find("(4 packings prepared, 2 reused)"), std::string::npos) << second;
  write_file(dir / "fresh.toml", kGrid);
  run_ok(dir / "fresh.toml");
  const auto rows = comparable_rows(dir / "c.db");
  EXPECT_EQ(rows, comparable_rows(dir / "fresh.db"));
  for (const auto& r : old_rows) EXPECT_NE(std::find(rows.begin(), rows.end(), r), rows.end());
}

TEST(CampaignRun, ChangedPhysicsIsRefusedAndTheDbUntouched) {
  const TempDir dir;
  write_file(dir / "c.toml", kGrid);
  run_ok(dir / "c.toml", "2");
  const std::string bytes = read_file(dir / "c.db");
  write_file(dir / "c.toml", campaign_toml("[3, 4]", "[0.1]", 3, "kappa = 2000\n"));
  const RunResult r = yieldscale({"campaign", "run", dir / "c.toml"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("key 'kappa': the database has 1000.0, the campaign file has 2000.0"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(read_file(dir / "c.db"), bytes);
}

TEST(CampaignRun, BadFilesExitTwoAndLeaveTheDbUnchanged) {
  const TempDir dir;
  write_file(dir / "c.toml", campaign_toml("[3]", "[0.1]", 1));
  run_ok(dir / "c.toml");
  const std::string bytes = read_file(dir / "c.db");
  const std::pair<std::string, std::string> cases[] = {
      {campaign_toml("[3]", "[0.1]", 1, "gamma_maxx = 2\n"),
       "unknown key 'gamma_maxx' (did you mean 'gamma_max'?)"},
      {campaign_toml("[3]", "[]", 1), "key 'sigma' is an empty list"},
      {campaign_toml("[3]", "[0.1]", -1), "key 'trials' = -1 is not allowed"}};
  for (const auto& [text, message] : cases) {
    write_file(dir / "c.toml", text);
    const RunResult r = yieldscale({"campaign", "run", dir / "c.toml"});
    EXPECT_EQ(r.exit_code, 2) << message;
    EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
    EXPECT_EQ(read_file(dir / "c.db"), bytes);
  }
  const RunResult missing = yieldscale({"campaign", "run", dir / "missing.toml"});
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("cannot read the campaign file"), std::string::npos) << missing.err;

  // A database of another schema version: refused by run, status and export, never modified.
  write_file(dir / "c.toml", campaign_toml("[3]", "[0.1]", 1));
  ASSERT_EQ(run_program("/usr/bin/sqlite3",
                        {dir / "c.db", "UPDATE meta SET value = '7' WHERE key = 'schema_version'"})
                .exit_code,
            0);
  const std::string v7 = read_file(dir / "c.db");
  for (const auto& args : std::vector<std::vector<std::string>>{
           {"campaign", "run", dir / "c.toml"},
           {"campaign", "status", dir / "c.db"},
           {"campaign", "export", dir / "c.db", "--format", "csv"}}) {
    const RunResult r = yieldscale(args);
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("schema version 7"), std::string::npos) << r.err;
    EXPECT_EQ(read_file(dir / "c.db"), v7);
  }
}

TEST(CampaignRun, StatusAndExport) {
  const TempDir dir;
  write_file(dir / "c.toml", campaign_toml("[3]", "[0.1, 0.3]", 2));
  run_ok(dir / "c.toml", "2");
  write_file(dir / "c.toml", campaign_toml("[3]", "[0.1, 0.3, 0.5]", 2));  // not run yet
  const RunResult st = yieldscale({"campaign", "status", dir / "c.toml"});
  EXPECT_EQ(st.exit_code, 0) << st.err;
  EXPECT_NE(st.out.find("4/6"), std::string::npos) << st.out;
  EXPECT_NE(st.out.find("0/2"), std::string::npos) << st.out;
  const RunResult st_db = yieldscale({"campaign", "status", dir / "c.db"});  // the stored grid
  EXPECT_EQ(st_db.exit_code, 0) << st_db.err;
  EXPECT_NE(st_db.out.find("2/2"), std::string::npos) << st_db.out;
  EXPECT_NE(st_db.out.find("4/4"), std::string::npos) << st_db.out;
  const RunResult csv = yieldscale({"campaign", "export", dir / "c.db", "--format", "csv"});
  EXPECT_EQ(csv.exit_code, 0) << csv.err;
  EXPECT_EQ(std::count(csv.out.begin(), csv.out.end(), '\n'), 5);
  EXPECT_EQ(csv.out.rfind("L,sigma,trial,dim,status", 0), 0u);
  // Flat columns for pandas: geometry, seed, the physics keys, the microstructure of both MS
  // packings; every row as many fields as the header.
  std::istringstream lines(csv.out);
  std::string header, line;
  std::getline(lines, header);
  for (const char* col :
       {",geometry,", ",seed,", ",kappa,", ",initial_phi_ms,", ",initial_Z,", ",initial_lambda_x,",
        ",initial_sigma_xy,", ",initial_R_xy,", ",final_phi_ms,", ",final_rho_x,"})
    EXPECT_NE(header.find(col), std::string::npos) << col << " in " << header;
  EXPECT_EQ(header.find("result"), std::string::npos);
  EXPECT_EQ(header.find("tensors"), std::string::npos);
  const auto fields = std::count(header.begin(), header.end(), ',');
  while (std::getline(lines, line))
    EXPECT_EQ(std::count(line.begin(), line.end(), ','), fields) << line;
  const RunResult js =
      yieldscale({"campaign", "export", dir / "c.db", "--format", "json", "-o", dir / "out.json"});
  EXPECT_EQ(js.exit_code, 0) << js.err;
  const auto rows = nlohmann::json::parse(read_file(dir / "out.json"));
  ASSERT_EQ(rows.size(), 4u);
  // The same flat columns as the CSV (issue 36): the parameters are columns, no nested result.
  EXPECT_FALSE(rows[0].contains("result"));
  EXPECT_EQ(rows[0]["seed"], 7);
  EXPECT_EQ(rows[0].size(), static_cast<std::size_t>(fields + 1));
  EXPECT_EQ(yieldscale({"campaign", "export", dir / "c.db", "--format", "xml"}).exit_code, 2);
}

}  // namespace
}  // namespace ys::campaign::test
