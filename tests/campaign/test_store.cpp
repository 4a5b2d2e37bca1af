// The store: exact packings, the analysis loader, refusal of foreign files (in process).
#include <gtest/gtest.h>

#include <tuple>

#include "campaign_test_util.hpp"
#include "yieldscale/campaign/packing_blob.hpp"
#include "yieldscale/campaign/sqlite_db.hpp"
#include "yieldscale/campaign/store.hpp"
#include "yieldscale/io/key_table.hpp"

namespace ys::campaign {
namespace {

using test::TempDir;

Params tiny(int trial) {
  Params p;
  p.dim = 2;
  p.L = 4;
  p.sigma = 0.2;
  p.trial = trial;
  p.f_tol = 1e-4;
  p.gamma_max = 1.0;
  return p;
}

std::string without_wall(const protocol::TrialResult& r) {
  nlohmann::json j = protocol::to_json(r);
  j.erase("wall_s");
  j["prepare"].erase("wall_s");
  j["shear"].erase("wall_s");
  return j.dump();
}

TEST(PackingBlob, ShearFromStoredPackingIsBitwiseTheSame) {
  const TempDir dir;
  const Params p = tiny(1);
  const protocol::Packing k = protocol::prepare(p);
  auto store = Store::create(dir / "s.db", {{"f_tol", 1e-4}}, "s");
  store->put_packing(p.L, p.trial, encode_packing(k), protocol::to_json(k.prep));
  store.reset();
  const auto back = Store::open(dir / "s.db", true)->load_packing(p.L, p.trial);
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->pos, k.pos);
  EXPECT_EQ(back->diameter, k.diameter);
  EXPECT_EQ(encode_packing(*back), encode_packing(k));
  EXPECT_EQ(protocol::to_json(back->prep).dump(), protocol::to_json(k.prep).dump());
  EXPECT_EQ(without_wall(protocol::shear(p, *back)), without_wall(protocol::shear(p, k)));
}

// 3D: the plate's z offset travels too (format 2); before, a reused 3D packing sheared with the
// plate lattice at z = 0 and gave another result than the fresh one.
TEST(PackingBlob, ThreeDPackingKeepsThePlateZAndShearsTheSame) {
  Params p = tiny(1);
  p.dim = 3;
  p.L = 4;
  const protocol::Packing k = protocol::prepare(p);
  ASSERT_NE(k.plate_z, 0.0);  // the plate drifts in z during the preparation
  const protocol::Packing back = decode_packing(encode_packing(k), protocol::to_json(k.prep));
  EXPECT_EQ(back.plate_z, k.plate_z);
  EXPECT_EQ(without_wall(protocol::shear(p, back)), without_wall(protocol::shear(p, k)));
}

TEST(PackingBlob, RefusesForeignBytes) {
  const protocol::Packing k = protocol::prepare(tiny(0));
  auto blob = encode_packing(k);
  blob.pop_back();
  EXPECT_THROW(decode_packing(blob, protocol::to_json(k.prep)), std::runtime_error);
  EXPECT_THROW(decode_packing({1, 2, 3}, protocol::to_json(k.prep)), std::runtime_error);
}

// A typed result and its JSON give the same row (what import and the MPI wire store is what a
// thread runner stores), and the store hands it back as it was put: the columns, the JSON text
// byte for byte, the typed microstructure's JSON in it.
TEST(StoreRows, TypedResultAndItsJsonGiveTheSameRow) {
  const TempDir dir;
  Params p = tiny(0);
  p.sigma = 0.05;
  const protocol::TrialResult r = protocol::run_trial(p);
  ASSERT_EQ(r.outcome, protocol::Outcome::ms) << r.reason;
  ASSERT_TRUE(r.micro_initial && r.micro_final && r.flow_profile);
  const TrialRow a = trial_row(r), b = trial_row(protocol::to_json(r));
  const auto columns = [](const TrialRow& x) {
    return std::make_tuple(x.key, x.dim, x.status, x.reason, x.gamma_ms, x.censored, x.y_initial,
                           x.y_final, x.plate_dx, x.prep_steps, x.shear_steps, x.prep_time,
                           x.shear_time, x.grain_residual, x.plate_residual, x.prep_wall_s,
                           x.shear_wall_s, x.wall_s, x.result);
  };
  EXPECT_EQ(columns(a), columns(b));
  EXPECT_EQ(a.result, protocol::to_json(r).dump());
  EXPECT_EQ(nlohmann::json::parse(a.result)["micro_final"], measure::to_json(*r.micro_final));
  EXPECT_EQ(nlohmann::json::parse(a.result)["flow_profile"], protocol::to_json(*r.flow_profile));
  auto store = Store::create(dir / "rows.db", {{"f_tol", 1e-4}}, "rows");
  store->put(r);
  store->put(r);  // the same trial again: the row is kept
  const auto back = store->trials();
  ASSERT_EQ(back.size(), 1u);
  EXPECT_EQ(columns(back[0]), columns(a));
  EXPECT_GT(back[0].finished_at, 0.0);
}

// trials(TrialQuery): one size, the finished trials only, without the text, in stored order.
TEST(StoreRows, QueriesSelectAndOrder) {
  const TempDir dir;
  nlohmann::json base = protocol::to_json(protocol::run_trial(tiny(0)));
  auto row = [&](int L, double sigma, int trial, const char* status) {
    nlohmann::json j = base;
    j["params"]["L"] = L;
    j["params"]["sigma"] = sigma;
    j["params"]["trial"] = trial;
    j["status"] = status;
    j["censored"] = std::string(status) == "censored";
    if (std::string(status) == "failed") j["gamma_ms"] = nullptr;
    return trial_row(j);
  };
  auto store = Store::create(dir / "q.db", {{"f_tol", 1e-4}}, "q");
  store->put(std::vector<TrialRow>{row(6, 0.2, 1, "ms"), row(4, 0.3, 0, "failed"),
                                   row(4, 0.1, 2, "censored"), row(6, 0.2, 0, "ms")});
  auto keys = [](const std::vector<TrialRow>& rows) {
    std::vector<TrialKey> k;
    for (const auto& r : rows) k.push_back(r.key);
    return k;
  };
  EXPECT_EQ(keys(store->trials()),
            (std::vector<TrialKey>{{4, 0.1, 2}, {4, 0.3, 0}, {6, 0.2, 0}, {6, 0.2, 1}}));
  TrialQuery q;
  q.L = 6;
  EXPECT_EQ(keys(store->trials(q)), (std::vector<TrialKey>{{6, 0.2, 0}, {6, 0.2, 1}}));
  q = {};
  q.finished = true;
  q.stored_order = true;
  q.with_result = false;
  const auto finished = store->trials(q);
  EXPECT_EQ(keys(finished), (std::vector<TrialKey>{{6, 0.2, 1}, {4, 0.1, 2}, {6, 0.2, 0}}));
  EXPECT_TRUE(finished[0].result.empty());
  EXPECT_TRUE(store->trials()[1].result.size() > 0 && !store->trials()[1].gamma_ms);
  EXPECT_EQ(store->sizes(), (std::vector<int>{4, 6}));
  const auto points = store->point_summaries();
  ASSERT_EQ(points.size(), 3u);
  EXPECT_EQ(std::make_tuple(points[0].L, points[0].sigma, points[0].done, points[0].censored),
            std::make_tuple(4, 0.1, 1L, 1L));
  EXPECT_EQ(std::make_tuple(points[1].L, points[1].sigma, points[1].done, points[1].failed),
            std::make_tuple(4, 0.3, 1L, 1L));
  EXPECT_EQ(std::make_tuple(points[2].L, points[2].sigma, points[2].done, points[2].ms),
            std::make_tuple(6, 0.2, 2L, 2L));
}

TEST(TrialRecords, FillsGeometryStatusGammaAndMicroFields) {
  const TempDir dir;
  const Params p = tiny(0);
  nlohmann::json r = protocol::to_json(protocol::run_trial(p));
  r["micro_final"] = {{"phi_ms", 0.8}, {"Z", 4}, {"label", "text is skipped"}};
  r["micro_initial"] = {{"phi_ms", 0.75}};
  auto store = Store::create(dir / "r.db", {{"geometry", "shear"}}, "r");
  store->put(trial_row(r));
  store.reset();
  const auto recs = load_trial_records(dir / "r.db");
  ASSERT_EQ(recs.size(), 1u);
  EXPECT_EQ(recs[0].geometry, "shear");
  EXPECT_EQ(recs[0].dim, 2);
  EXPECT_EQ(recs[0].L, 4);
  EXPECT_EQ(recs[0].sigma, 0.2);
  EXPECT_EQ(recs[0].trial, 0);
  EXPECT_EQ(recs[0].strain, r["gamma_ms"].get<double>());
  EXPECT_EQ(recs[0].status,
            r["status"] == "ms" ? analysis::TrialStatus::ms : analysis::TrialStatus::censored);
  EXPECT_EQ(recs[0].fields,
            (std::map<std::string, double>{{"phi_ms", 0.8}, {"Z", 4.0}, {"phi_ms_initial", 0.75}}));
}

std::string open_error(const std::string& path) {
  try {
    load_trial_records(path);
  } catch (const io::ConfigError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(TrialRecords, RefusesMissingForeignAndOtherSchemaWithoutTouchingThem) {
  const TempDir dir;
  EXPECT_NE(open_error(dir / "none.db").find("no such campaign database"), std::string::npos);
  test::write_file(dir / "text.db", "hello, not sqlite\n");
  EXPECT_NE(open_error(dir / "text.db").find("not a yieldscale campaign database"),
            std::string::npos);
  EXPECT_EQ(test::read_file(dir / "text.db"), "hello, not sqlite\n");
  {
    Db other(dir / "other.db", Db::Mode::create);
    other.exec("CREATE TABLE t(x); INSERT INTO t VALUES (1);");
  }
  EXPECT_NE(open_error(dir / "other.db").find("not a yieldscale campaign database"),
            std::string::npos);
  Store::create(dir / "v2.db", {}, "v2")->set_meta("schema_version", "2");
  const std::string bytes = test::read_file(dir / "v2.db");
  EXPECT_NE(open_error(dir / "v2.db").find("schema version 2"), std::string::npos);
  EXPECT_EQ(test::read_file(dir / "v2.db"), bytes);
}

}  // namespace
}  // namespace ys::campaign
