#include "yieldscale/campaign/store_dump.hpp"

#include <zlib.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <memory>

#include <fcntl.h>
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
// A trial's params that the grid sets (or derives from it): not part of the campaign's config.
const std::vector<std::string> kGridParams{"L", "sigma", "trial", "N"};

struct GzCloser {
  void operator()(gzFile f) const {
    if (f) gzclose(f);
  }
};
using Gz = std::unique_ptr<std::remove_pointer_t<gzFile>, GzCloser>;

bool ends_with(const std::string& s, const std::string& t) {
  return s.size() >= t.size() && s.compare(s.size() - t.size(), t.size(), t) == 0;
}

// A value as an error message shows it: at most 80 characters.
std::string shown(const nlohmann::json& v) {
  const std::string s = v.dump();
  return s.size() <= 80 ? s : s.substr(0, 60) + fmt::format("... ({} characters)", s.size());
}

// The lines of a dump, gzip (one or more members) or plain text. Unlike gzgets, a gzip stream
// without its end (a cut file: the trailer with the CRC is missing), a CRC mismatch or bytes after
// the last member that are not another member are errors, so a damaged file is never half read.
class DumpReader {
 public:
  explicit DumpReader(const std::string& path) : path_(path) {
    f_ = std::fopen(path.c_str(), "rb");
    if (!f_) throw ConfigError(fmt::format("{}: cannot read the dump", path));
    fill();
    gz_ = avail_ >= 2 && in_[0] == 0x1f && in_[1] == 0x8b;
    if (gz_ && inflateInit2(&zs_, 15 + 16) != Z_OK)
      throw ConfigError(fmt::format("{}: cannot start the gzip decoder", path));
  }
  ~DumpReader() {
    if (gz_) inflateEnd(&zs_);
    if (f_) std::fclose(f_);
  }
  DumpReader(const DumpReader&) = delete;
  DumpReader& operator=(const DumpReader&) = delete;

  // One line without its newline; false at the end of the file.
  bool next_line(std::string& line) {
    for (;;) {
      const auto nl = buf_.find('\n', pos_);
      if (nl != std::string::npos) {
        line.assign(buf_, pos_, nl - pos_);
        pos_ = nl + 1;
        return true;
      }
      buf_.erase(0, pos_);
      pos_ = 0;
      if (!more()) {
        if (buf_.empty()) return false;
        line.swap(buf_);
        buf_.clear();
        return true;
      }
    }
  }

 private:
  void fill() {
    avail_ = std::fread(in_, 1, sizeof in_, f_);
    offset_ += static_cast<long long>(avail_);
    at_ = 0;
    if (avail_ == 0 && std::ferror(f_)) throw ConfigError(fmt::format("{}: read error", path_));
  }
  // Appends decoded bytes to buf_; false at the end of the data.
  bool more() {
    if (!gz_) {
      if (at_ >= avail_) fill();
      if (avail_ == 0) return false;
      buf_.append(reinterpret_cast<const char*>(in_ + at_), avail_ - at_);
      at_ = avail_;
      return true;
    }
    if (ended_) return false;
    unsigned char out[1 << 16];
    for (;;) {
      if (at_ >= avail_) {
        fill();
        if (avail_ == 0)
          throw ConfigError(fmt::format(
              "{}: the gzip stream is cut short (no end of stream / trailer after {} bytes): "
              "a truncated or partly copied file; dump the store again",
              path_, offset_));
      }
      zs_.next_in = in_ + at_;
      zs_.avail_in = static_cast<uInt>(avail_ - at_);
      zs_.next_out = out;
      zs_.avail_out = sizeof out;
      const int rc = inflate(&zs_, Z_NO_FLUSH);
      at_ = avail_ - zs_.avail_in;
      const std::size_t got = sizeof out - zs_.avail_out;
      buf_.append(reinterpret_cast<const char*>(out), got);
      if (rc == Z_STREAM_END) {
        // Another gzip member may follow (concatenated files); anything else is garbage.
        if (at_ >= avail_) fill();
        if (avail_ == 0) {
          ended_ = true;
          return true;
        }
        if (avail_ - at_ < 2 && at_ > 0) {  // keep the two magic bytes together
          std::memmove(in_, in_ + at_, avail_ - at_);
          const std::size_t kept = avail_ - at_;
          const std::size_t n = std::fread(in_ + kept, 1, sizeof in_ - kept, f_);
          offset_ += static_cast<long long>(n);
          avail_ = kept + n;
          at_ = 0;
        }
        if (avail_ - at_ < 2 || in_[at_] != 0x1f || in_[at_ + 1] != 0x8b)
          throw ConfigError(fmt::format(
              "{}: {} bytes of trailing garbage after the end of the gzip stream (at byte {}); "
              "the file is damaged or two files were joined: dump the store again",
              path_, remaining(), offset_ - static_cast<long long>(avail_ - at_)));
        inflateReset(&zs_);
        if (got > 0) return true;
        continue;
      }
      if (rc != Z_OK && rc != Z_BUF_ERROR)
        throw ConfigError(fmt::format("{}: the gzip data is damaged ({}); dump the store again",
                                      path_, zs_.msg ? zs_.msg : "inflate error"));
      if (got > 0) return true;
    }
  }
  // The bytes from the read position to the end of the file (for the garbage message).
  long long remaining() {
    const long long here = offset_ - static_cast<long long>(avail_ - at_);
    std::fseek(f_, 0, SEEK_END);
    return std::ftell(f_) - here;
  }

  std::string path_;
  std::FILE* f_ = nullptr;
  bool gz_ = false, ended_ = false;
  z_stream zs_{};
  unsigned char in_[1 << 16];
  std::size_t avail_ = 0, at_ = 0;
  long long offset_ = 0;
  std::string buf_;
  std::size_t pos_ = 0;
};

struct Row {
  nlohmann::json result;
  TrialKey key;
  std::string status;
  double strain = 0.0;  // NaN: none (a failed trial)
  long line = 0;
};

struct Dump {
  std::string path;
  nlohmann::json head;
  std::vector<Row> trials;
};

const nlohmann::json* member(const nlohmann::json& j, const char* key) {
  const auto it = j.find(key);
  return it == j.end() ? nullptr : &*it;
}

// The header's grid, checked: {"L": [int...], "sigma": [real...], "trials": int}; null if absent.
void check_grid(const nlohmann::json& g, const std::string& where) {
  const auto* L = member(g, "L");
  const auto* s = member(g, "sigma");
  const auto* t = member(g, "trials");
  const bool ok =
      g.is_object() && L && L->is_array() &&
      std::all_of(L->begin(), L->end(), [](const auto& v) { return v.is_number_integer(); }) && s &&
      s->is_array() &&
      std::all_of(s->begin(), s->end(), [](const auto& v) { return v.is_number(); }) && t &&
      t->is_number_integer();
  if (!ok)
    throw ConfigError(fmt::format(
        "{}: key 'grid' = {} is not allowed (allowed: {{\"L\": [integers], \"sigma\": [reals], "
        "\"trials\": integer}})",
        where, shown(g)));
}

// Checks one trial line against its dump's header (config, grid) and against what the store
// needs (trial_row, Store::put): names file, line, key and value.
Row check_row(nlohmann::json j, const nlohmann::json& head, const std::string& path, long n) {
  const std::string where = fmt::format("{}:{}", path, n);
  if (!j.is_object())
    throw ConfigError(fmt::format("{}: not a trial result (a JSON object expected)", where));
  for (const char* k : {"params", "status", "reason", "censored", "prepare", "shear"})
    if (!j.contains(k))
      throw ConfigError(fmt::format(
          "{}: not a trial result: key '{}' is missing (needs params, status, reason, censored, "
          "gamma_ms or delta_ms, prepare, shear)",
          where, k));
  auto bad = [&](const std::string& key, const nlohmann::json& v, const std::string& allowed) {
    return ConfigError(fmt::format("{}: key '{}' = {} is not allowed (allowed: {})", where, key,
                                   shown(v), allowed));
  };
  const nlohmann::json& p = j["params"];
  if (!p.is_object()) throw bad("params", p, "an object of the trial's keys");
  for (const char* k : {"L", "trial", "dim"})
    if (!p.contains(k) || !p[k].is_number_integer())
      throw bad(std::string("params.") + k, p.value(k, nlohmann::json()), "an integer");
  if (!p.contains("sigma") || !p["sigma"].is_number() || !std::isfinite(p["sigma"].get<double>()))
    throw bad("params.sigma", p.value("sigma", nlohmann::json()), "a finite real");
  Row row;
  row.line = n;
  row.key = {p["L"].get<int>(), p["sigma"].get<double>(), p["trial"].get<int>()};
  if (row.key.trial < 0) throw bad("params.trial", p["trial"], "an integer >= 0");
  const nlohmann::json& st = j["status"];
  if (!st.is_string() || (st != "ms" && st != "censored" && st != "failed"))
    throw bad("status", st, "\"ms\", \"censored\" or \"failed\"");
  row.status = st.get<std::string>();
  if (!j["reason"].is_string()) throw bad("reason", j["reason"], "a string");
  if (!j["censored"].is_boolean() || j["censored"].get<bool>() != (row.status == "censored"))
    throw bad("censored", j["censored"],
              row.status == "censored" ? "true, as status is \"censored\""
                                       : "false, as status is \"" + row.status + "\"");
  const char* strain_key = j.contains("delta_ms") ? "delta_ms" : "gamma_ms";
  const nlohmann::json strain = j.value(strain_key, nlohmann::json());
  const bool finite = strain.is_number() && std::isfinite(strain.get<double>());
  if (row.status != "failed" && !finite)
    throw bad(strain_key, strain, fmt::format("a finite real, as status is \"{}\"", row.status));
  if (!strain.is_null() && !strain.is_number())
    throw bad(strain_key, strain, "a real, or null for a failed trial");
  row.strain = finite ? strain.get<double>() : std::nan("");
  for (const char* stage : {"prepare", "shear"}) {
    const nlohmann::json& s = j[stage];
    if (!s.is_object() || !s.contains("steps") || !s["steps"].is_number_integer())
      throw bad(std::string(stage) + ".steps",
                s.is_object() ? s.value("steps", nlohmann::json()) : s, "an integer");
  }
  // The physics: the row's keys (but the grid's) are those of the header's config.
  nlohmann::json keys = p;
  for (const auto& k : kGridParams) keys.erase(k);
  const std::string diff =
      config_difference(head["config"], keys, "the dump's header", fmt::format("line {}", n));
  if (!diff.empty())
    throw ConfigError(
        fmt::format("{}: trial (L {}, Sigma {}, trial {}) is not of the dump's physics: {}", where,
                    row.key.L, row.key.sigma, row.key.trial, diff));
  // Inside the grid the header declares (when it declares one).
  if (const auto* g = member(head, "grid")) {
    const auto& Ls = (*g)["L"];
    const auto& sigmas = (*g)["sigma"];
    if (std::find(Ls.begin(), Ls.end(), nlohmann::json(row.key.L)) == Ls.end())
      throw bad("params.L", p["L"], fmt::format("the header's grid, L in {}", shown(Ls)));
    if (std::none_of(sigmas.begin(), sigmas.end(),
                     [&](const auto& s) { return s.template get<double>() == row.key.sigma; }))
      throw bad("params.sigma", p["sigma"],
                fmt::format("the header's grid, sigma in {}", shown(sigmas)));
    if (row.key.trial >= (*g)["trials"].get<long>())
      throw bad("params.trial", p["trial"],
                fmt::format("the header's grid, 0 <= trial < {}", (*g)["trials"].get<long>()));
  }
  row.result = std::move(j);
  return row;
}

Dump read_dump(const std::string& path) {
  if (!std::filesystem::is_regular_file(path))
    throw ConfigError(fmt::format("{}: no such dump file", path));
  DumpReader reader(path);
  Dump d;
  d.path = path;
  std::string line;
  long n = 0;
  std::map<TrialKey, long> lines;
  while (reader.next_line(line)) {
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
      if (!j.contains("config") || !j["config"].is_object() || j["config"].empty())
        throw ConfigError(fmt::format(
            "{}:1: the header has no 'config' (the campaign's physics keys, an object{}); not a "
            "dump this yieldscale wrote",
            path, j.contains("config") ? fmt::format(", not {}", shown(j["config"])) : ""));
      if (j.contains("grid")) check_grid(j["grid"], fmt::format("{}:1", path));
      if (j.contains("trials") && !j["trials"].is_number_unsigned())
        throw ConfigError(
            fmt::format("{}:1: key 'trials' = {} is not allowed (allowed: an integer >= 0)", path,
                        shown(j["trials"])));
      if (j.contains("name") && !j["name"].is_string())
        throw ConfigError(fmt::format("{}:1: key 'name' = {} is not allowed (allowed: a string)",
                                      path, shown(j["name"])));
      d.head = std::move(j);
      continue;
    }
    if (j.is_object() && j.value("format", "") == kDumpFormat)
      throw ConfigError(fmt::format(
          "{}:{}: a second dump header (two dumps joined into one file?); give each dump to "
          "`campaign import` as a file of its own",
          path, n));
    Row row = check_row(std::move(j), d.head, path, n);
    if (const auto [it, fresh] = lines.emplace(row.key, n); !fresh)
      throw ConfigError(fmt::format(
          "{}:{}: trial (L {}, Sigma {}, trial {}) is given twice in the dump (lines {} and {})",
          path, n, row.key.L, row.key.sigma, row.key.trial, it->second, n));
    d.trials.push_back(std::move(row));
  }
  if (d.head.is_null()) throw ConfigError(fmt::format("{}: empty dump", path));
  if (d.head.contains("trials") &&
      d.head["trials"].get<long>() != static_cast<long>(d.trials.size()))
    throw ConfigError(fmt::format("{}: truncated dump ({} trials of {})", path, d.trials.size(),
                                  d.head["trials"].get<long>()));
  return d;
}

void remove_store_files(const std::string& path) {
  std::error_code ec;
  for (const char* suffix : {"", "-wal", "-shm", "-journal"})
    std::filesystem::remove(path + suffix, ec);
}

// fsync of a written file (the dump), so a crash right after the rename leaves a whole file.
bool sync_file(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return false;
  const bool ok = ::fsync(fd) == 0 || errno == EINVAL;
  ::close(fd);
  return ok;
}

}  // namespace

long dump_store(const std::string& db_path, const std::string& out_path, std::optional<int> size) {
  const auto store = Store::open(db_path, true);
  if (std::filesystem::exists(out_path) &&
      std::filesystem::equivalent(std::filesystem::path(out_path), std::filesystem::path(db_path)))
    throw ConfigError(fmt::format("-o '{}' is the database itself", out_path));
  std::vector<std::string> rows;
  {
    TrialQuery which;
    which.L = size;
    for (TrialRow& t : store->trials(which)) {
      // A row whose JSON does not parse (silent damage inside a page that quick_check passes)
      // or that is another trial's is never handed on: the dump would carry the damage.
      const TrialKey& k = t.key;
      std::string why;
      try {
        const nlohmann::json j = nlohmann::json::parse(t.result);
        const auto& p = j.at("params");
        if (p.at("L").get<int>() != k.L || p.at("sigma").get<double>() != k.sigma ||
            p.at("trial").get<int>() != k.trial)
          why = fmt::format("its result is of another trial (L {}, Sigma {}, trial {})",
                            p.at("L").dump(), p.at("sigma").dump(), p.at("trial").dump());
      } catch (const nlohmann::json::exception& e) {
        why = fmt::format("its result is not valid trial JSON ({})", e.what());
      }
      if (!why.empty())
        throw ConfigError(fmt::format(
            "{}: trial (L {}, Sigma {}, trial {}) is damaged: {}; nothing was written. Delete "
            "that row (sqlite3 {} \"DELETE FROM trials WHERE L = {} AND sigma = {} AND trial = "
            "{}\") and rerun `campaign run` to redo it",
            db_path, k.L, k.sigma, k.trial, why, db_path, k.L, k.sigma, k.trial));
      rows.push_back(std::move(t.result));
    }
  }
  if (size && rows.empty()) {
    std::string sizes;
    for (int L : store->sizes()) sizes += (sizes.empty() ? "" : ", ") + std::to_string(L);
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
    if (!ok || rc != Z_OK || !sync_file(tmp)) {
      std::error_code ec;
      std::filesystem::remove(tmp, ec);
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
  // A new database is built beside its path and linked into place only when every row is in:
  // a failed import leaves no database.
  std::string building;
  if (std::filesystem::exists(db_path)) {
    store = Store::open(db_path, false);
    try {
      store->claim_runner_lease();  // never under a live `campaign run` (it would redo the work)
    } catch (const ConfigError& e) {
      throw ConfigError(fmt::format("campaign import: refused, nothing imported: {}", e.what()));
    }
    if (const auto diff = config_difference(store->config(), dumps[0].head["config"]);
        !diff.empty())
      throw ConfigError(fmt::format("{}: refusing to merge a dump of another physics into '{}': {}",
                                    inputs[0], db_path, diff));
  } else {
    Store::require_creatable(db_path);
    building = fmt::format("{}.importing-{}", db_path, getpid());
    remove_store_files(building);
    store =
        Store::create(building, dumps[0].head["config"], dumps[0].head.value("name", "imported"));
    s.created = true;
  }
  try {
    // Rows present already (or twice among the dumps) must agree: same deterministic trial.
    std::map<TrialKey, std::pair<std::string, double>> have;
    std::map<TrialKey, std::string> origin;  // absent: the database
    {
      TrialQuery which;
      which.with_result = false;
      for (const TrialRow& t : store->trials(which))
        have[t.key] = {t.status, t.gamma_ms.value_or(std::nan(""))};
    }
    std::vector<TrialRow> added;
    for (const Dump& d : dumps)
      for (const Row& r : d.trials) {
        ++s.read;
        const std::pair<std::string, double> v{r.status, r.strain};
        if (const auto it = have.find(r.key); it != have.end()) {
          const bool same = it->second.first == v.first &&
                            (it->second.second == v.second ||
                             (std::isnan(it->second.second) && std::isnan(v.second)));
          if (!same)
            throw ConfigError(fmt::format(
                "{}:{}: trial (L {}, Sigma {}, trial {}) is {} with gamma_ms {} in {} but {} "
                "with {} in the dump (different builds? results are bitwise reproducible only "
                "within one build); nothing was imported",
                d.path, r.line, r.key.L, r.key.sigma, r.key.trial, it->second.first,
                it->second.second, origin.count(r.key) ? origin[r.key] : "the database", v.first,
                v.second));
          ++s.same;
          continue;
        }
        added.push_back(trial_row(r.result));  // the line's JSON, as it was dumped
        have[r.key] = v;
        origin[r.key] = fmt::format("{}:{}", d.path, r.line);
      }
    store->put(added);  // one transaction: all rows or none
    s.added = static_cast<long>(added.size());
    if (!building.empty() && dumps[0].head.contains("grid"))
      store->set_meta("grid", dumps[0].head["grid"].dump());
  } catch (...) {
    store.reset();
    if (!building.empty()) remove_store_files(building);
    throw;
  }
  if (!building.empty()) {
    store.reset();  // the last connection: the WAL is checkpointed into the file and removed
    // link(), unlike rename(), never replaces a database another run created meanwhile.
    const bool linked = ::link(building.c_str(), db_path.c_str()) == 0;
    remove_store_files(building);
    if (!linked)
      throw ConfigError(fmt::format(
          "{}: cannot create the campaign database (created by another run meanwhile? nothing "
          "was imported; run again)",
          db_path));
  }
  return s;
}

}  // namespace ys::campaign
