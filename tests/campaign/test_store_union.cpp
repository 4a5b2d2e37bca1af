// Several stores analysed as one study (campaign/store_union.hpp, `analyze A.db B.db`): what may
// differ between them (the seed; dt_frac only with --allow-mixed dt_frac), what is refused (another physics key, a point in two
// stores, a store given twice or without trials), and the "sources" of analysis.json.
#include <gtest/gtest.h>

#include <fstream>

#include "campaign_test_util.hpp"
#include "yieldscale/campaign/store.hpp"
#include "yieldscale/campaign/store_union.hpp"
#include "yieldscale/io/key_table.hpp"

namespace ys::campaign {
namespace {

using test::TempDir;

// One real tiny trial's result, the template of every stored row below.
const nlohmann::json& template_result() {
  static const nlohmann::json r = [] {
    Params p;
    p.dim = 2;
    p.L = 4;
    p.sigma = 0.2;
    p.f_tol = 1e-4;
    p.gamma_max = 1.0;
    return protocol::to_json(protocol::run_trial(p));
  }();
  return r;
}

nlohmann::json config(double dt_frac, int seed, double kappa = 1000.0) {
  return {{"geometry", "shear"},  {"dim", 2},    {"kappa", kappa}, {"dt_frac", dt_frac},
          {"dt", 0.07 * dt_frac}, {"seed", seed}};
}

// A store holding 3 MS trials at each (L, sigma), gamma_ms = 0.1 (trial + 1) * L.
void make_store(const std::string& path, const nlohmann::json& cfg,
                const std::vector<std::pair<int, double>>& points) {
  auto store = Store::create(path, cfg, "u");
  for (const auto& [L, sigma] : points)
    for (int t = 0; t < 3; ++t) {
      nlohmann::json r = template_result();
      r["params"]["L"] = L;
      r["params"]["sigma"] = sigma;
      r["params"]["trial"] = t;
      r["status"] = "ms";
      r["censored"] = false;
      r["gamma_ms"] = 0.1 * (t + 1) * L;
      store->put(trial_row(r));
    }
}

std::string union_error(const std::vector<std::string>& paths,
                        const std::vector<std::string>& allow_mixed = {}) {
  try {
    load_store_union(paths, allow_mixed);
  } catch (const io::ConfigError& e) {
    return e.what();
  }
  return "(no error)";
}

// One protocol per analysis (issue #34): two time steps only when asked, and then recorded.
TEST(StoreUnion, TwoTimeStepsAreRefusedUnlessAskedAndThenRecorded) {
  const TempDir dir;
  make_store(dir / "a.db", config(0.05, 1), {{4, 0.1}});
  make_store(dir / "b.db", config(0.1, 2), {{6, 0.1}});
  const std::string e = union_error({dir / "a.db", dir / "b.db"});
  EXPECT_NE(e.find("key 'dt_frac'"), std::string::npos) << e;
  EXPECT_NE(e.find("--allow-mixed dt_frac"), std::string::npos) << e;
  EXPECT_EQ(load_store_union({dir / "a.db", dir / "b.db"}, {"dt_frac"}).mixed_keys,
            std::vector<std::string>{"dt_frac"});
  make_store(dir / "c.db", config(0.05, 3), {{8, 0.1}});  // another seed only: always allowed
  EXPECT_TRUE(load_store_union({dir / "a.db", dir / "c.db"}).mixed_keys.empty());
}

TEST(StoreUnion, CombinesStoresThatDifferOnlyInTheTimeStepAndTheSeed) {
  const TempDir dir;
  make_store(dir / "a.db", config(0.05, 1), {{4, 0.1}, {4, 0.2}});
  make_store(dir / "b.db", config(0.1, 2), {{6, 0.1}});
  const StoreUnion u = load_store_union({dir / "a.db", dir / "b.db"}, {"dt_frac"});
  ASSERT_EQ(u.records.size(), 9u);
  // The stores' records in the order given, each as load_trial_records reads it.
  const auto a = load_trial_records(dir / "a.db");
  const auto b = load_trial_records(dir / "b.db");
  // Each store's packings are their own set (other seed or time step: other packings).
  for (std::size_t i = 0; i < 6; ++i) {
    EXPECT_EQ(u.records[i].strain, a[i].strain);
    EXPECT_EQ(u.records[i].packing_set, 0);
  }
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(u.records[6 + i].L, 6);
    EXPECT_EQ(u.records[6 + i].strain, b[i].strain);
    EXPECT_EQ(u.records[6 + i].packing_set, 1);
  }
  ASSERT_EQ(u.sources.size(), 2u);
  EXPECT_EQ(u.sources[0]["path"], dir / "a.db");
  EXPECT_EQ(u.sources[0]["trials"], 6);
  EXPECT_EQ(u.sources[0]["dt_frac"], 0.05);
  EXPECT_EQ(u.sources[1]["dt_frac"], 0.1);
  EXPECT_EQ(u.sources[1]["seed"], 2);
  EXPECT_EQ(u.sources[0]["points"], nlohmann::json::parse("[[2, 4, 0.1], [2, 4, 0.2]]"));
  EXPECT_EQ(u.sources[1]["points"], nlohmann::json::parse("[[2, 6, 0.1]]"));
  EXPECT_EQ(u.source, dir / "a.db" + " + " + dir / "b.db");
}

TEST(StoreUnion, RefusesAnotherPhysicsKeyNamingItAndBothValues) {
  const TempDir dir;
  make_store(dir / "a.db", config(0.05, 1, 1000.0), {{4, 0.1}});
  make_store(dir / "b.db", config(0.05, 1, 200.0), {{6, 0.1}});
  const std::string e = union_error({dir / "a.db", dir / "b.db"});
  EXPECT_NE(e.find("key 'kappa'"), std::string::npos) << e;
  EXPECT_NE(e.find(dir / "a.db" + " has 1000"), std::string::npos) << e;
  EXPECT_NE(e.find(dir / "b.db" + " has 200"), std::string::npos) << e;
  EXPECT_NE(e.find("only in the seed and in the keys named by --allow-mixed"), std::string::npos)
      << e;
}

// A key added to the key table after a store was made counts as its default there, whichever
// store is given first (the rule of config_difference for resumed campaigns).
TEST(StoreUnion, AKeyAStorePredatesCountsAtItsDefaultInEitherOrder) {
  const TempDir dir;
  nlohmann::json newer = config(0.1, 1);
  newer["contact_law"] = "linear";
  make_store(dir / "old.db", config(0.05, 1), {{4, 0.1}});
  make_store(dir / "new.db", newer, {{6, 0.1}});
  EXPECT_EQ(load_store_union({dir / "old.db", dir / "new.db"}, {"dt_frac"}).records.size(), 6u);
  EXPECT_EQ(load_store_union({dir / "new.db", dir / "old.db"}, {"dt_frac"}).records.size(), 6u);
  newer["contact_law"] = "hertz";
  make_store(dir / "hertz.db", newer, {{8, 0.1}});
  EXPECT_NE(union_error({dir / "old.db", dir / "hertz.db"}, {"dt_frac"}).find("key 'contact_law'"),
            std::string::npos);
  EXPECT_NE(union_error({dir / "hertz.db", dir / "old.db"}, {"dt_frac"}).find("key 'contact_law'"),
            std::string::npos);
}

TEST(StoreUnion, RefusesAPointInTwoStoresATwiceGivenStoreAndAnEmptyOne) {
  const TempDir dir;
  make_store(dir / "a.db", config(0.05, 1), {{4, 0.1}, {4, 0.2}});
  make_store(dir / "b.db", config(0.05, 2), {{4, 0.2}, {6, 0.2}});
  const std::string e = union_error({dir / "a.db", dir / "b.db"});
  EXPECT_NE(
      e.find("(shear, dim 2, L 4, Sigma 0.2) is in both " + dir / "a.db" + " and " + dir / "b.db"),
      std::string::npos)
      << e;
  EXPECT_NE(union_error({dir / "a.db", dir / "a.db"}).find("given twice"), std::string::npos);
  Store::create(dir / "empty.db", config(0.1, 3), "e");
  EXPECT_NE(union_error({dir / "a.db", dir / "empty.db"}).find("holds no trials"),
            std::string::npos);
}

TEST(StoreUnion, AnalyzeOfTwoStoresWritesTheirSourcesAndRefusesACsvBeside) {
  const TempDir dir;
  make_store(dir / "a.db", config(0.05, 1), {{4, 0.1}, {4, 0.2}});
  make_store(dir / "b.db", config(0.1, 2), {{6, 0.1}});
  const auto ok = test::yieldscale({"analyze", dir / "a.db", dir / "b.db", "-o", dir / "out",
                                    "--bootstrap", "0", "--allow-mixed", "dt_frac"});
  ASSERT_EQ(ok.exit_code, 0) << ok.err;
  std::ifstream in(dir / "out/analysis.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["source"], dir / "a.db" + " + " + dir / "b.db");
  ASSERT_EQ(j["sources"].size(), 2u);
  EXPECT_EQ(j["sources"][1]["dt_frac"], 0.1);
  EXPECT_EQ(j["mixed_keys"], nlohmann::json::parse(R"(["dt_frac"])"));
  ASSERT_EQ(j["points"].size(), 3u);
  EXPECT_EQ(j["points"][2]["L"], 6);
  EXPECT_EQ(j["points"][2]["n"], 3);
  // mean of 0.6, 1.2, 1.8 (all MS): the store's values, not a template's
  EXPECT_NEAR(j["points"][2]["mean"].get<double>(), 1.2, 1e-12);

  test::write_file(dir / "t.csv", "dim,L,sigma,gamma_ms,censored\n2,4,0.1,0.5,0\n");
  const auto bad = test::yieldscale({"analyze", dir / "a.db", dir / "t.csv", "-o", dir / "o2"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("a CSV file is analysed on its own"), std::string::npos) << bad.err;
  const auto mixed = test::yieldscale({"report", dir / "a.db", dir / "a.db", "-o", dir / "o3"});
  EXPECT_EQ(mixed.exit_code, 2);
  EXPECT_NE(mixed.err.find("given twice"), std::string::npos) << mixed.err;
}

}  // namespace
}  // namespace ys::campaign
