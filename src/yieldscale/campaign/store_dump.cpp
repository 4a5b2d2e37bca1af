#include "yieldscale/campaign/store_dump.hpp"

#include <zlib.h>

#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>

#include <fmt/format.h>
#include <unistd.h>
#include <nlohmann/json.hpp>

#include "yieldscale/campaign/campaign_spec.hpp"
#include "yieldscale/campaign/store.hpp"
#include "yieldscale/io/key_table.hpp"
#include "yieldscale/protocol/trial.hpp"

namespace ys::campaign {
namespace {

using io::ConfigError;
constexpr const char* kDumpFormat = "yieldscale-dump";
constexpr int kDumpVersion = 1;

struct GzCloser {
  void operator()(gzFile f) const {
    if (f) gzclose(f);
  }
};
using Gz = std::unique_ptr<std::remove_pointer_t<gzFile>, GzCloser>;

bool ends_with(const std::string& s, const std::string& t) {
  return s.size() >= t.size() && s.compare(s.size() - t.size(), t.size(), t) == 0;
}

// Reads one line (without the newline); false at the end of the file.
bool read_line(gzFile f, std::string& line) {
  line.clear();
  char buf[65536];
  while (gzgets(f, buf, sizeof buf)) {
    line += buf;
    if (!line.empty() && line.back() == '\n') {
      line.pop_back();
      return true;
    }
  }
  return !line.empty();
}

struct Dump {
  nlohmann::json head;
  std::vector<nlohmann::json> trials;
};

Dump read_dump(const std::string& path) {
  if (!std::filesystem::is_regular_file(path))
    throw ConfigError(fmt::format("{}: no such dump file", path));
  Gz f(gzopen(path.c_str(), "rb"));  // reads gzip and plain text alike
  if (!f) throw ConfigError(fmt::format("{}: cannot read the dump", path));
  Dump d;
  std::string line;
  long n = 0;
  while (read_line(f.get(), line)) {
    ++n;
    if (line.empty()) continue;
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(line);
    } catch (const nlohmann::json::exception& e) {
      throw ConfigError(fmt::format("{}:{}: not a JSON line ({})", path, n, e.what()));
    }
    if (n == 1) {
      if (!j.is_object() || j.value("format", "") != kDumpFormat)
        throw ConfigError(
            fmt::format("{}:1: not a yieldscale dump (format '{}' expected)", path, kDumpFormat));
      if (j.value("dump_version", 0) != kDumpVersion)
        throw ConfigError(fmt::format("{}:1: dump version {}, this yieldscale reads version {}",
                                      path, j.value("dump_version", 0), kDumpVersion));
      d.head = std::move(j);
      continue;
    }
    if (!j.is_object() || !j.contains("params") || !j.contains("status") ||
        !(j.contains("gamma_ms") || j.contains("delta_ms")) || !j.contains("prepare") ||
        !j.contains("shear"))
      throw ConfigError(
          fmt::format("{}:{}: not a trial result (needs params, status, gamma_ms "
                      "or delta_ms, prepare, shear)",
                      path, n));
    d.trials.push_back(std::move(j));
  }
  if (d.head.is_null()) throw ConfigError(fmt::format("{}: empty dump", path));
  if (d.head.contains("trials") &&
      d.head["trials"].get<long>() != static_cast<long>(d.trials.size()))
    throw ConfigError(fmt::format("{}: truncated dump ({} trials of {})", path, d.trials.size(),
                                  d.head["trials"].get<long>()));
  return d;
}

TrialKey key_of(const nlohmann::json& r) {
  const auto& p = r.at("params");
  return {p.at("L").get<int>(), p.at("sigma").get<double>(), p.at("trial").get<int>()};
}

}  // namespace

long dump_store(const std::string& db_path, const std::string& out_path, std::optional<int> size) {
  const auto store = Store::open(db_path, true);
  if (std::filesystem::exists(out_path) &&
      std::filesystem::equivalent(std::filesystem::path(out_path), std::filesystem::path(db_path)))
    throw ConfigError(fmt::format("-o '{}' is the database itself", out_path));
  std::vector<std::string> rows;
  {
    Stmt q(store->db(), size ? "SELECT result FROM trials WHERE L = ? ORDER BY L, sigma, trial"
                             : "SELECT result FROM trials ORDER BY L, sigma, trial");
    if (size) q.bind(1, static_cast<long long>(*size));
    while (q.step()) rows.push_back(q.column_text(0));
  }
  if (size && rows.empty()) {
    std::string sizes;
    Stmt q(store->db(), "SELECT DISTINCT L FROM trials ORDER BY L");
    while (q.step()) sizes += (sizes.empty() ? "" : ", ") + std::to_string(q.column_int(0));
    throw ConfigError(fmt::format("--size {}: {} has no trials of that size (it has L = {})", *size,
                                  db_path, sizes.empty() ? "none" : sizes));
  }
  nlohmann::json head = {{"format", kDumpFormat},
                         {"dump_version", kDumpVersion},
                         {"name", store->meta("name")},
                         {"config", store->config()},
                         {"code_version", store->meta("code_version")},
                         {"trials", static_cast<long>(rows.size())}};
  if (const std::string g = store->meta("grid"); !g.empty())
    head["grid"] = nlohmann::json::parse(g);
  const std::string tmp = fmt::format("{}.writing-{}", out_path, getpid());
  const bool gz = ends_with(out_path, ".gz");
  {
    Gz f(gzopen(tmp.c_str(), gz ? "wb9" : "wbT"));  // T: plain, no compression
    if (!f) throw ConfigError(fmt::format("-o: cannot write '{}'", out_path));
    bool ok = gzputs(f.get(), (head.dump() + "\n").c_str()) >= 0;
    for (const auto& r : rows) ok = ok && gzputs(f.get(), (r + "\n").c_str()) >= 0;
    const int rc = gzclose(f.release());
    if (!ok || rc != Z_OK) {
      std::filesystem::remove(tmp);
      throw ConfigError(fmt::format("-o: writing '{}' failed (disk full?)", out_path));
    }
  }
  std::filesystem::rename(tmp, out_path);
  return static_cast<long>(rows.size());
}

ImportSummary import_dumps(const std::string& db_path, const std::vector<std::string>& inputs) {
  if (inputs.empty()) throw ConfigError("campaign import: no dump files given");
  // Read and check everything before the database is touched.
  std::vector<Dump> dumps;
  for (const auto& in : inputs) dumps.push_back(read_dump(in));
  for (std::size_t i = 1; i < dumps.size(); ++i)
    if (const auto diff = config_difference(dumps[0].head["config"], dumps[i].head["config"]);
        !diff.empty())
      throw ConfigError(fmt::format("{}: not the physics of {}: {}", inputs[i], inputs[0], diff));
  ImportSummary s;
  std::unique_ptr<Store> store;
  if (std::filesystem::exists(db_path)) {
    store = Store::open(db_path, false);
    if (const auto diff = config_difference(store->config(), dumps[0].head["config"]);
        !diff.empty())
      throw ConfigError(fmt::format("{}: refusing to merge a dump of another physics into '{}': {}",
                                    inputs[0], db_path, diff));
  } else {
    store =
        Store::create(db_path, dumps[0].head["config"], dumps[0].head.value("name", "imported"));
    if (dumps[0].head.contains("grid")) store->set_meta("grid", dumps[0].head["grid"].dump());
    s.created = true;
  }
  // Rows present already (or twice among the dumps) must agree: same deterministic trial.
  std::map<TrialKey, std::pair<std::string, double>> have;
  {
    Stmt q(store->db(), "SELECT L, sigma, trial, status, gamma_ms FROM trials");
    while (q.step())
      have[{static_cast<int>(q.column_int(0)), q.column_double(1),
            static_cast<int>(q.column_int(2))}] = {q.column_text(3), q.column_double(4)};
  }
  for (std::size_t i = 0; i < dumps.size(); ++i)
    for (const auto& r : dumps[i].trials) {
      ++s.read;
      const TrialKey k = key_of(r);
      const std::pair<std::string, double> v{r.at("status").get<std::string>(),
                                             protocol::strain_ms_of(r).is_number()
                                                 ? protocol::strain_ms_of(r).get<double>()
                                                 : std::nan("")};
      if (const auto it = have.find(k); it != have.end()) {
        const bool same = it->second.first == v.first &&
                          (it->second.second == v.second ||
                           (std::isnan(it->second.second) && std::isnan(v.second)));
        if (!same)
          throw ConfigError(fmt::format(
              "{}: trial (L {}, sigma {:g}, trial {}) is {} with gamma_ms {} in the database but "
              "{} with {} in the dump (different builds? results are bitwise reproducible only "
              "within one build); {} rows were added before this one",
              inputs[i], k.L, k.sigma, k.trial, it->second.first, it->second.second, v.first,
              v.second, s.added));
        ++s.same;
        continue;
      }
      store->put_result(r);
      have[k] = v;
      ++s.added;
    }
  return s;
}

}  // namespace ys::campaign
