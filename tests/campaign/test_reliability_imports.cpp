// Reliability cases of issue 35: no hang on a NaN strain, analysis outputs that survive a full
// disk, imports that check every row (and build a new store aside, and respect the lease), stores
// read on a read-only file system, damaged rows named, damaged packings prepared again, a WAL that
// fits a small disk. Each test failed before its fix.
#include <sys/mount.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <functional>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "campaign_test_util.hpp"

namespace ys::campaign::test {
namespace {

namespace fs = std::filesystem;

std::string sql(const std::string& db, const std::string& query) {
  const RunResult r = run_program("/usr/bin/sqlite3", {db, query});
  EXPECT_EQ(r.exit_code, 0) << query << ": " << r.err;
  return r.out;
}

void run_ok(const std::string& file) {
  const RunResult r = yieldscale({"campaign", "run", file, "--jobs", "1"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
}

// yieldscale under `timeout`: a hang is exit 124, not a stuck test.
RunResult yieldscale_within(int seconds, const std::vector<std::string>& args) {
  std::vector<std::string> a{std::to_string(seconds), YS_EXE};
  a.insert(a.end(), args.begin(), args.end());
  return run_program("/usr/bin/timeout", a);
}

void expect_refused(const RunResult& r, const std::vector<std::string>& parts) {
  EXPECT_EQ(r.exit_code, 2) << r.err;
  for (const auto& p : parts) EXPECT_NE(r.err.find(p), std::string::npos) << p << "\n" << r.err;
}

std::vector<std::string> files_in(const std::string& dir) {
  std::vector<std::string> v;
  for (const auto& f : fs::directory_iterator(dir)) v.push_back(f.path().filename().string());
  std::sort(v.begin(), v.end());
  return v;
}

// A small finished campaign c.db in dir (L 3 and 4, two Sigma, 3 trials: 12 rows) and its dump.
void small_store(const TempDir& dir) {
  write_file(dir / "c.toml", campaign_toml("[3, 4]", "[0.1, 0.3]", 3));
  run_ok(dir / "c.toml");
  ASSERT_EQ(yieldscale({"campaign", "dump", dir / "c.db", "-o", dir / "d.jsonl"}).exit_code, 0);
}

// The dump's text with line `n` (1 = the header) edited by f.
std::string edit_line(const std::string& text, int n,
                      const std::function<void(nlohmann::json&)>& f) {
  std::string out;
  std::size_t at = 0;
  for (int k = 1; at < text.size(); ++k) {
    const std::size_t nl = text.find('\n', at);
    std::string line = text.substr(at, nl - at);
    if (k == n) {
      nlohmann::json j = nlohmann::json::parse(line);
      f(j);
      line = j.dump();
    }
    out += line + "\n";
    at = nl + 1;
  }
  return out;
}

TEST(Issue35, ANullOrInfiniteStrainIsRefusedNamingTheTrialNotHungOn) {
  const TempDir dir;
  small_store(dir);
  for (const char* value : {"NULL", "1e999"}) {
    sql(dir / "c.db", "UPDATE trials SET gamma_ms = " + std::string(value) +
                          " WHERE L = 4 AND sigma = 0.1 AND trial = 2");
    const RunResult r = yieldscale_within(60, {"analyze", dir / "c.db", "-o", dir / "an"});
    expect_refused(r, {"c.db: trial (L 4, Sigma 0.1, trial 2) has status 'ms' but gamma_ms = "});
  }
  EXPECT_FALSE(fs::exists(dir / "an/analysis.json"));
}

TEST(Issue35, AnAnalysisThatCannotBeWrittenLeavesTheOldFiles) {
  const TempDir dir;
  small_store(dir);
  ASSERT_EQ(yieldscale({"analyze", dir / "c.db", "-o", dir / "an"}).exit_code, 0);
  const auto names = files_in(dir / "an");
  ASSERT_EQ(names, (std::vector<std::string>{"analysis.json", "fss_scan.csv", "points.csv"}));
  std::vector<std::string> old;
  for (const auto& n : names) old.push_back(read_file(dir / ("an/" + n)));
  ASSERT_GT(old[0].size(), 20000u);
  // More trials (another analysis), written under a 40 kB file size limit (the -shm file needs 32 kB): every write past it
  // fails (EFBIG), as on a full disk. The previous analysis must survive whole.
  write_file(dir / "c.toml", campaign_toml("[3, 4]", "[0.1, 0.3, 0.5]", 3));
  run_ok(dir / "c.toml");
  const RunResult r = run_program(
      "/bin/bash", {"-c", "ulimit -f 40; trap '' XFSZ; exec \"$0\" analyze \"$1\" -o \"$2\"",
                    YS_EXE, dir / "c.db", dir / "an"});
  EXPECT_NE(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("writing '" + dir.path + "/an/analysis.json' failed"), std::string::npos)
      << r.err;
  EXPECT_EQ(files_in(dir / "an"), names) << "no temporary left behind";
  for (std::size_t i = 0; i < names.size(); ++i)
    EXPECT_EQ(read_file(dir / ("an/" + names[i])), old[i]) << names[i];
}

TEST(Issue35, ImportChecksEveryRowAgainstItsHeaderNamingLineKeyAndValue) {
  const TempDir dir;
  small_store(dir);
  const std::string good = read_file(dir / "d.jsonl");
  struct Case {
    int line;
    std::function<void(nlohmann::json&)> edit;
    std::vector<std::string> message;
  };
  const std::vector<Case> cases{
      {1,
       [](auto& j) { j["config"]["kappa"] = 2000.0; },
       {"bad.jsonl:2: trial (L 3, Sigma 0.1, trial 0) is not of the dump's physics: key 'kappa': "
        "the dump's header has 2000.0, line 2 has 1000.0"}},
      {4, [](auto& j) { j["params"]["seed"] = 8; }, {"bad.jsonl:4:", "key 'seed'"}},
      {4, [](auto& j) { j["params"]["dim"] = 3; }, {"bad.jsonl:4:", "key 'dim'"}},
      {5,
       [](auto& j) { j["params"]["L"] = 5; },
       {"bad.jsonl:5: key 'params.L' = 5 is not allowed (allowed: the header's grid, L in [3,4])"}},
      {5, [](auto& j) { j["params"]["sigma"] = 0.2; }, {"bad.jsonl:5: key 'params.sigma' = 0.2"}},
      {5,
       [](auto& j) { j["params"]["trial"] = 3; },
       {"bad.jsonl:5: key 'params.trial' = 3 is not allowed (allowed: the header's grid, 0 <= "
        "trial < 3)"}},
      {6,
       [](auto& j) { j["status"] = "bogus"; },
       {"bad.jsonl:6: key 'status' = \"bogus\" is not allowed (allowed: \"ms\", \"censored\" or "
        "\"failed\")"}},
      {6,
       [](auto& j) { j["gamma_ms"] = "abc"; },
       {"bad.jsonl:6: key 'gamma_ms' = \"abc\" is not allowed (allowed: a finite real"}},
      {6, [](auto& j) { j["censored"] = "no"; }, {"bad.jsonl:6: key 'censored' = \"no\""}},
      {6, [](auto& j) { j.erase("params"); }, {"bad.jsonl:6: not a trial result: key 'params'"}},
      {1, [](auto& j) { j.erase("config"); }, {"bad.jsonl:1: the header has no 'config'"}},
  };
  for (const auto& c : cases) {
    write_file(dir / "bad.jsonl", edit_line(good, c.line, c.edit));
    expect_refused(yieldscale({"campaign", "import", dir / "new.db", dir / "bad.jsonl"}),
                   c.message);
    EXPECT_FALSE(fs::exists(dir / "new.db")) << c.message[0];
  }
  for (const auto& f : files_in(dir.path))
    EXPECT_EQ(f.find("new.db"), std::string::npos) << "left behind: " << f;
  // The good dump: every row in, the same rows.
  const RunResult ok = yieldscale({"campaign", "import", dir / "new.db", dir / "d.jsonl"});
  ASSERT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_EQ(comparable_rows(dir / "new.db"), comparable_rows(dir / "c.db"));
}

TEST(Issue35, AFailedImportLeavesNoNewStoreAndTheOldStoreAsItWas) {
  const TempDir dir;
  small_store(dir);
  const std::string good = read_file(dir / "d.jsonl");
  // The last of 12 rows is bad: the 11 before it must not land anywhere.
  write_file(dir / "bad.jsonl", edit_line(good, 13, [](auto& j) { j["status"] = "bogus"; }));
  expect_refused(yieldscale({"campaign", "import", dir / "new.db", dir / "bad.jsonl"}),
                 {"bad.jsonl:13:"});
  EXPECT_FALSE(fs::exists(dir / "new.db"));
  // Into an existing store: a store of L 3 only, then the dump of both sizes with its bad row.
  write_file(dir / "s.toml", campaign_toml("[3]", "[0.1, 0.3]", 3));
  run_ok(dir / "s.toml");
  const auto rows = comparable_rows(dir / "s.db");
  ASSERT_EQ(rows.size(), 6u);
  expect_refused(yieldscale({"campaign", "import", dir / "s.db", dir / "bad.jsonl"}),
                 {"bad.jsonl:13:"});
  EXPECT_EQ(comparable_rows(dir / "s.db"), rows);
}

TEST(Issue35, ImportRespectsTheRunnerLease) {
  const TempDir dir;
  small_store(dir);
  write_file(dir / "s.toml", campaign_toml("[3]", "[0.1, 0.3]", 3));
  run_ok(dir / "s.toml");
  sql(dir / "s.db",
      "INSERT INTO runners VALUES (1, 'node-17', 4242, strftime('%s','now'), "
      "strftime('%s','now'))");
  expect_refused(yieldscale({"campaign", "import", dir / "s.db", dir / "d.jsonl"}),
                 {"campaign import: refused, nothing imported",
                  "another `campaign run` is writing this database (host node-17, pid 4242"});
  EXPECT_EQ(count_trials(dir / "s.db"), 6);
  sql(dir / "s.db", "DELETE FROM runners");
  const RunResult ok = yieldscale({"campaign", "import", dir / "s.db", dir / "d.jsonl"});
  ASSERT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_EQ(count_trials(dir / "s.db"), 12);
  EXPECT_EQ(sql(dir / "s.db", "SELECT COUNT(*) FROM runners"), "0\n") << "the lease is given back";
}

TEST(Issue35, DumpAndExportNameADamagedRowAndWriteNothing) {
  const TempDir dir;
  small_store(dir);
  sql(dir / "c.db",
      "UPDATE trials SET result = substr(result, 1, 100) || 'XXXX' || substr(result, 105) "
      "WHERE L = 3 AND sigma = 0.3 AND trial = 1");
  expect_refused(yieldscale({"campaign", "dump", dir / "c.db", "-o", dir / "out.jsonl.gz"}),
                 {"c.db: trial (L 3, Sigma 0.3, trial 1) is damaged", "nothing was written"});
  EXPECT_FALSE(fs::exists(dir / "out.jsonl.gz"));
  for (const char* format : {"csv", "json"})
    expect_refused(
        yieldscale({"campaign", "export", dir / "c.db", "--format", format, "-o", dir / "o.txt"}),
        {"c.db: trial (L 3, Sigma 0.3, trial 1) has a damaged result"});
  EXPECT_FALSE(fs::exists(dir / "o.txt"));
}

TEST(Issue35, ADamagedPackingIsPreparedAgainWithANote) {
  const TempDir dir;
  write_file(dir / "ref.toml", campaign_toml("[3, 4]", "[0.1, 0.3, 0.5]", 2));
  run_ok(dir / "ref.toml");
  write_file(dir / "c.toml", campaign_toml("[3, 4]", "[0.1, 0.3]", 2));
  run_ok(dir / "c.toml");
  sql(dir / "c.db", "UPDATE packings SET data = substr(data, 1, 40) WHERE L = 4 AND trial = 1");
  sql(dir / "c.db", "UPDATE packings SET prep = '{broken' WHERE L = 3 AND trial = 0");
  write_file(dir / "c.toml", campaign_toml("[3, 4]", "[0.1, 0.3, 0.5]", 2));
  const RunResult r = yieldscale({"campaign", "run", dir / "c.toml", "--jobs", "2"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("the stored packing of (L 4, trial 1) is damaged"), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("the stored packing of (L 3, trial 0) is damaged"), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("2 packings prepared, 2 reused"), std::string::npos) << r.err;
  EXPECT_EQ(comparable_rows(dir / "c.db"), comparable_rows(dir / "ref.db"))
      << "the packing prepared again is bitwise the lost one";
  EXPECT_EQ(sql(dir / "c.db", "SELECT COUNT(*) FROM packings"), "4\n");
}

TEST(Issue35, MissingTablesAndNonDatabasesAreNamed) {
  const TempDir dir;
  small_store(dir);
  fs::copy_file(dir / "c.db", dir / "t.db");
  sql(dir / "t.db", "DROP TABLE trials");
  for (const char* cmd : {"status", "export"})
    expect_refused(yieldscale({"campaign", cmd, dir / "t.db"}),
                   {"t.db: the campaign database lacks table 'trials'"});
  expect_refused(yieldscale({"analyze", dir / "t.db"}), {"lacks table 'trials'"});
  fs::copy_file(dir / "c.db", dir / "k.db");
  sql(dir / "k.db", "ALTER TABLE trials DROP COLUMN plate_dx");  // not one the readers need
  EXPECT_EQ(yieldscale({"campaign", "status", dir / "k.db"}).exit_code, 0);
  sql(dir / "k.db", "ALTER TABLE trials DROP COLUMN reason");
  expect_refused(yieldscale({"campaign", "status", dir / "k.db"}),
                 {"lacks column 'reason' of table 'trials'"});
  write_file(dir / "junk.db", std::string("\x01\x02junk\0\xff binary", 16));
  for (const char* cmd : {"status", "run"})
    expect_refused(yieldscale({"campaign", cmd, dir / "junk.db"}),
                   {"junk.db: not a yieldscale campaign database"});
  expect_refused(yieldscale({"campaign", "run", dir / "c.db"}),
                 {"c.db: is an SQLite database, not a campaign file"});
}

TEST(Issue35, ExportDefaultsToCsvAndItsJsonHasTheSameFlatColumns) {
  const TempDir dir;
  small_store(dir);
  const RunResult csv = yieldscale({"campaign", "export", dir / "c.db"});
  ASSERT_EQ(csv.exit_code, 0) << csv.err;
  const std::string header = csv.out.substr(0, csv.out.find('\n'));
  EXPECT_EQ(header.rfind("L,sigma,trial,dim,status,", 0), 0u) << header;
  const RunResult js = yieldscale({"campaign", "export", dir / "c.db", "--format", "json"});
  ASSERT_EQ(js.exit_code, 0) << js.err;
  const auto rows = nlohmann::ordered_json::parse(js.out);
  ASSERT_EQ(rows.size(), 12u);
  std::string keys;
  for (const auto& [k, v] : rows[0].items()) {
    keys += (keys.empty() ? "" : ",") + k;
    EXPECT_FALSE(v.is_structured()) << k;
  }
  EXPECT_EQ(keys, header);
  // The export is `analyze` input: its extra columns are ignored with one note.
  write_file(dir / "t.csv", csv.out);
  const RunResult an = yieldscale({"analyze", dir / "t.csv", "-o", dir / "an"});
  ASSERT_EQ(an.exit_code, 0) << an.err;
  EXPECT_NE(an.err.find("note: " + dir.path + "/t.csv: ignoring "), std::string::npos) << an.err;
}

// Root only: a read-only bind mount of a directory holding a store (what a cluster's read-only
// snapshot looks like); as user nobody where mounting is not possible.
TEST(Issue35, AStoreOnAReadOnlyFileSystemIsRead) {
  if (geteuid() != 0) GTEST_SKIP() << "needs root to mount a read-only file system";
  const TempDir dir;
  small_store(dir);
  fs::create_directory(dir / "src");
  fs::create_directory(dir / "ro");
  fs::copy_file(dir / "c.db", dir / "src/c.db");
  fs::copy_file(dir / "c.toml", dir / "src/c.toml");
  if (::mount((dir / "src").c_str(), (dir / "ro").c_str(), nullptr, MS_BIND, nullptr) != 0 ||
      ::mount(nullptr, (dir / "ro").c_str(), nullptr, MS_BIND | MS_REMOUNT | MS_RDONLY, nullptr) !=
          0) {
    ::umount((dir / "ro").c_str());
    GTEST_SKIP() << "cannot mount here";
  }
  struct Unmount {
    std::string p;
    ~Unmount() { ::umount(p.c_str()); }
  } unmount{dir / "ro"};
  EXPECT_EQ(yieldscale({"campaign", "status", dir / "ro/c.db"}).exit_code, 0);
  const RunResult ex = yieldscale({"campaign", "export", dir / "ro/c.db"});
  EXPECT_EQ(ex.exit_code, 0) << ex.err;
  EXPECT_EQ(ex.out, yieldscale({"campaign", "export", dir / "c.db"}).out);
  EXPECT_EQ(yieldscale({"campaign", "dump", dir / "ro/c.db", "-o", dir / "r.jsonl"}).exit_code, 0);
  EXPECT_EQ(read_file(dir / "r.jsonl"), read_file(dir / "d.jsonl"));
  const RunResult an = yieldscale({"analyze", dir / "ro/c.db", "-o", dir / "an"});
  EXPECT_EQ(an.exit_code, 0) << an.err;
  const RunResult est = yieldscale({"campaign", "estimate", dir / "ro/c.toml"});
  EXPECT_EQ(est.exit_code, 0) << est.err;
  expect_refused(yieldscale({"campaign", "run", dir / "ro/c.toml"}),
                 {"the campaign database is read-only"});
  write_file(dir / "src/n.toml", campaign_toml("[3]", "[0.1]", 1));
  expect_refused(
      yieldscale({"campaign", "run", dir / "ro/n.toml"}),
      {"ro/n.db: cannot create the campaign database: the directory", "is not writable"});
  expect_refused(yieldscale({"campaign", "import", dir / "ro/m.db", dir / "d.jsonl"}),
                 {"is not writable"});
}

// Root only: a small tmpfs. A campaign whose store is about 700 kB completes with 250 kB to
// spare (the WAL stays small), and one on a disk too small fails with "the disk is full" and
// resumes once there is room, to the rows of an uninterrupted run.
TEST(Issue35, ASmallDiskIsEnoughAndAFullOneFailsCleanlyAndResumes) {
  if (geteuid() != 0) GTEST_SKIP() << "needs root to mount a small file system";
  const TempDir dir;
  const std::string toml = campaign_toml("[3, 4]", "[0.06, 0.08, 0.1, 0.12, 0.2, 0.3, 0.5]", 10);
  write_file(dir / "ref.toml", toml);
  run_ok(dir / "ref.toml");
  const long store_kb = static_cast<long>(fs::file_size(dir / "ref.db") / 1024);
  fs::create_directory(dir / "m");
  auto mount_kb = [&](long kb) {
    return ::mount("tmpfs", (dir / "m").c_str(), "tmpfs", 0,
                   ("size=" + std::to_string(kb) + "k").c_str()) == 0;
  };
  if (!mount_kb(store_kb + 250)) GTEST_SKIP() << "cannot mount here";
  {
    struct Unmount {
      std::string p;
      ~Unmount() { ::umount(p.c_str()); }
    } unmount{dir / "m"};
    write_file(dir / "m/c.toml", toml);
    const RunResult r = yieldscale({"campaign", "run", dir / "m/c.toml", "--jobs", "2"});
    EXPECT_EQ(r.exit_code, 0) << "store " << store_kb << " kB: " << r.err;
  }
  ASSERT_TRUE(mount_kb(store_kb / 2));
  struct Unmount {
    std::string p;
    ~Unmount() { ::umount(p.c_str()); }
  } unmount{dir / "m"};
  write_file(dir / "m/c.toml", toml);
  const RunResult full = yieldscale({"campaign", "run", dir / "m/c.toml", "--jobs", "2"});
  EXPECT_EQ(full.exit_code, 1);
  EXPECT_NE(full.err.find("the disk is full: the transaction was rolled back"), std::string::npos)
      << full.err;
  EXPECT_EQ(sql(dir / "m/c.db", "PRAGMA integrity_check"), "ok\n");
  ASSERT_EQ(::mount(nullptr, (dir / "m").c_str(), "tmpfs", MS_REMOUNT,
                    ("size=" + std::to_string(4 * store_kb) + "k").c_str()),
            0);
  run_ok(dir / "m/c.toml");
  EXPECT_EQ(comparable_rows(dir / "m/c.db"), comparable_rows(dir / "ref.db"));
}

TEST(Issue35, AGzipDumpCutShortOrWithTrailingBytesIsRefused) {
  const TempDir dir;
  small_store(dir);
  ASSERT_EQ(yieldscale({"campaign", "dump", dir / "c.db", "-o", dir / "d.jsonl.gz"}).exit_code, 0);
  const std::string gz = read_file(dir / "d.jsonl.gz");
  // Without the 8-byte trailer (CRC and length) every line is still there: refused all the same.
  write_file(dir / "cut.jsonl.gz", gz.substr(0, gz.size() - 8));
  expect_refused(yieldscale({"campaign", "import", dir / "n.db", dir / "cut.jsonl.gz"}),
                 {"cut.jsonl.gz: the gzip stream is cut short"});
  write_file(dir / "junk.jsonl.gz", gz + "garbage\n");
  expect_refused(yieldscale({"campaign", "import", dir / "n.db", dir / "junk.jsonl.gz"}),
                 {"junk.jsonl.gz: 8 bytes of trailing garbage after the end of the gzip stream"});
  std::string flipped = gz;
  flipped[gz.size() / 2] = static_cast<char>(flipped[gz.size() / 2] ^ 0x55);
  write_file(dir / "flip.jsonl.gz", flipped);
  const RunResult f = yieldscale({"campaign", "import", dir / "n.db", dir / "flip.jsonl.gz"});
  EXPECT_EQ(f.exit_code, 2) << f.err;
  write_file(dir / "two.jsonl.gz", gz + gz);  // two dumps joined: named as such
  expect_refused(yieldscale({"campaign", "import", dir / "n.db", dir / "two.jsonl.gz"}),
                 {"two.jsonl.gz:14: a second dump header"});
  EXPECT_FALSE(fs::exists(dir / "n.db"));
  const RunResult ok = yieldscale({"campaign", "import", dir / "n.db", dir / "d.jsonl.gz"});
  ASSERT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_EQ(count_trials(dir / "n.db"), 12);
}

}  // namespace
}  // namespace ys::campaign::test
