// Dumps (campaign/store_dump.hpp): a store rebuilt from its dump and resumed equals one never
// dumped; cluster jobs' dumps merge; other physics and conflicting rows are refused untouched.
#include <gtest/gtest.h>

#include "campaign_test_util.hpp"
#include "yieldscale/campaign/store.hpp"
#include "yieldscale/campaign/store_dump.hpp"
#include "yieldscale/io/key_table.hpp"

namespace ys::campaign::test {
namespace {

void run_ok(const std::string& file) {
  const RunResult r = yieldscale({"campaign", "run", file, "--jobs", "2"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
}

TEST(StoreDump, RebuiltStoreResumesToTheUninterruptedResult) {
  const TempDir dir;
  // The reference: the whole grid in one go.
  write_file(dir / "ref.toml", campaign_toml("[3, 4]", "[0.1, 0.3]", 3));
  run_ok(dir / "ref.toml");
  // A first chunk (fewer trials), dumped; the database is lost; rebuilt from the dump on
  // "another machine" (a new path), then the full grid resumed there.
  write_file(dir / "a.toml", campaign_toml("[3, 4]", "[0.1, 0.3]", 2));
  run_ok(dir / "a.toml");
  const RunResult d = yieldscale({"campaign", "dump", dir / "a.db", "-o", dir / "a.jsonl.gz"});
  ASSERT_EQ(d.exit_code, 0) << d.err;
  EXPECT_NE(d.err.find("8 trials written"), std::string::npos) << d.err;
  const RunResult i = yieldscale({"campaign", "import", dir / "b.db", dir / "a.jsonl.gz"});
  ASSERT_EQ(i.exit_code, 0) << i.err;
  EXPECT_NE(i.err.find("8 trials read, 8 added"), std::string::npos) << i.err;
  EXPECT_EQ(comparable_rows(dir / "b.db"), comparable_rows(dir / "a.db"));
  write_file(dir / "b.toml", campaign_toml("[3, 4]", "[0.1, 0.3]", 3));
  const RunResult r = yieldscale({"campaign", "run", dir / "b.toml", "--jobs", "2"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(ran_trials(r.err), 4);  // only trial 2 of each point; the packings re-prepared
  EXPECT_EQ(comparable_rows(dir / "b.db"), comparable_rows(dir / "ref.db"));
}

// One dump per size (--size): together they rebuild the store; a size's file is the same bytes
// when dumped again (so a finished size's committed file does not change from chunk to chunk).
TEST(StoreDump, PerSizeDumpsRebuildTheStoreAndRepeatBytewise) {
  const TempDir dir;
  write_file(dir / "a.toml", campaign_toml("[3, 4]", "[0.1, 0.3]", 2));
  run_ok(dir / "a.toml");
  for (const char* L : {"3", "4"}) {
    const RunResult d = yieldscale({"campaign", "dump", dir / "a.db", "-o",
                                    dir / (std::string("L") + L + ".jsonl.gz"), "--size", L});
    ASSERT_EQ(d.exit_code, 0) << d.err;
    EXPECT_NE(d.err.find(std::string("4 trials of L = ") + L + " written"), std::string::npos)
        << d.err;
  }
  const std::string first = read_file(dir / "L3.jsonl.gz");
  ASSERT_EQ(yieldscale({"campaign", "dump", dir / "a.db", "-o", dir / "L3.jsonl.gz", "--size", "3"})
                .exit_code,
            0);
  EXPECT_EQ(read_file(dir / "L3.jsonl.gz"), first);
  const RunResult i =
      yieldscale({"campaign", "import", dir / "b.db", dir / "L3.jsonl.gz", dir / "L4.jsonl.gz"});
  ASSERT_EQ(i.exit_code, 0) << i.err;
  EXPECT_EQ(comparable_rows(dir / "b.db"), comparable_rows(dir / "a.db"));
  const RunResult none =
      yieldscale({"campaign", "dump", dir / "a.db", "-o", dir / "L5.jsonl.gz", "--size", "5"});
  EXPECT_EQ(none.exit_code, 2);
  EXPECT_NE(none.err.find("has no trials of that size (it has L = 3, 4)"), std::string::npos)
      << none.err;
  EXPECT_TRUE(read_file(dir / "L5.jsonl.gz").empty());
  const RunResult bad =
      yieldscale({"campaign", "dump", dir / "a.db", "-o", dir / "x.jsonl.gz", "--size", "4x"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("--size '4x' is not allowed"), std::string::npos) << bad.err;
}

TEST(StoreDump, JobsOfOneCampaignMergeAndOverlapsMustAgree) {
  const TempDir dir;
  write_file(dir / "j1.toml", campaign_toml("[3]", "[0.1, 0.3]", 2));
  write_file(dir / "j2.toml", campaign_toml("[3]", "[0.1, 0.3]", 3));  // overlaps j1
  run_ok(dir / "j1.toml");
  run_ok(dir / "j2.toml");
  for (const char* j : {"j1", "j2"})
    ASSERT_EQ(yieldscale({"campaign", "dump", dir / (std::string(j) + ".db"), "-o",
                          dir / (std::string(j) + ".jsonl")})
                  .exit_code,
              0);
  const RunResult m =
      yieldscale({"campaign", "import", dir / "m.db", dir / "j1.jsonl", dir / "j2.jsonl"});
  ASSERT_EQ(m.exit_code, 0) << m.err;
  EXPECT_NE(m.err.find("10 trials read, 6 added, 4 already stored"), std::string::npos) << m.err;
  EXPECT_EQ(comparable_rows(dir / "m.db"), comparable_rows(dir / "j2.db"));

  // A row that disagrees with the stored one: refused, nothing added.
  std::string text = read_file(dir / "j1.jsonl");
  const auto pos = text.find("\"status\":\"ms\"");
  ASSERT_NE(pos, std::string::npos);
  text.replace(pos, 13, "\"status\":\"failed\"");
  write_file(dir / "bad.jsonl", text);
  const std::string before = read_file(dir / "j2.db");
  const RunResult c = yieldscale({"campaign", "import", dir / "j2.db", dir / "bad.jsonl"});
  EXPECT_EQ(c.exit_code, 2);
  EXPECT_NE(c.err.find("in the database but failed"), std::string::npos) << c.err;
  EXPECT_EQ(count_trials(dir / "j2.db"), 6);
}

TEST(StoreDump, OtherPhysicsTruncatedAndForeignFilesAreRefused) {
  const TempDir dir;
  write_file(dir / "a.toml", campaign_toml("[3]", "[0.1]", 2));
  write_file(dir / "k.toml", campaign_toml("[3]", "[0.1]", 2, "kappa = 2000\n"));
  run_ok(dir / "a.toml");
  run_ok(dir / "k.toml");
  ASSERT_EQ(yieldscale({"campaign", "dump", dir / "k.db", "-o", dir / "k.jsonl.gz"}).exit_code, 0);
  const std::string bytes = read_file(dir / "a.db");
  const RunResult r = yieldscale({"campaign", "import", dir / "a.db", dir / "k.jsonl.gz"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("key 'kappa'"), std::string::npos) << r.err;
  EXPECT_EQ(read_file(dir / "a.db"), bytes);

  ASSERT_EQ(yieldscale({"campaign", "dump", dir / "a.db", "-o", dir / "a.jsonl"}).exit_code, 0);
  std::string text = read_file(dir / "a.jsonl");
  write_file(dir / "cut.jsonl", text.substr(0, text.rfind('\n', text.size() - 2) + 1));
  const RunResult t = yieldscale({"campaign", "import", dir / "n.db", dir / "cut.jsonl"});
  EXPECT_EQ(t.exit_code, 2);
  EXPECT_NE(t.err.find("truncated dump (1 trials of 2)"), std::string::npos) << t.err;
  write_file(dir / "x.jsonl", "{\"hello\": 1}\n");
  const RunResult x = yieldscale({"campaign", "import", dir / "n.db", dir / "x.jsonl"});
  EXPECT_EQ(x.exit_code, 2);
  EXPECT_NE(x.err.find("not a yieldscale dump"), std::string::npos) << x.err;
  EXPECT_EQ(read_file(dir / "n.db"), "");  // nothing created
  const RunResult o = yieldscale({"campaign", "dump", dir / "a.db", "-o", dir / "a.db"});
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_EQ(read_file(dir / "a.db"), bytes);
}

}  // namespace
}  // namespace ys::campaign::test
