#include "yieldscale/campaign/analysis_input.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <stdexcept>

#include <unistd.h>

#include <fmt/format.h>

#include "yieldscale/analysis/csv_input.hpp"
#include "yieldscale/analysis/write_analysis.hpp"
#include "yieldscale/campaign/store.hpp"
#include "yieldscale/campaign/store_dump.hpp"
#include "yieldscale/campaign/store_union.hpp"
#include "yieldscale/io/atomic_file.hpp"
#include "yieldscale/io/key_table.hpp"

namespace ys::campaign {
namespace {

// A campaign dump (campaign/store_dump.hpp: gzip JSON lines, or plain JSON lines), told from a
// database (which starts "SQLite format 3") by its first bytes.
bool is_dump(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) return false;
  unsigned char b[2] = {0, 0};
  const std::size_t n = std::fread(b, 1, 2, f);
  std::fclose(f);
  return n == 2 && ((b[0] == 0x1f && b[1] == 0x8b) || b[0] == '{');
}

// A fresh temporary directory, removed with everything in it when this goes out of scope.
class TempDir {
 public:
  TempDir() = default;
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  ~TempDir() {
    std::error_code ec;
    if (!path_.empty()) std::filesystem::remove_all(path_, ec);
  }
  const std::string& path() {
    if (path_.empty()) {
      std::string tmpl = std::filesystem::temp_directory_path() / "yieldscale-dumps-XXXXXX";
      if (!mkdtemp(tmpl.data()))
        throw std::runtime_error("cannot create a temporary directory for reading dumps");
      path_ = tmpl;
    }
    return path_;
  }

 private:
  std::string path_;
};

// The stores of the inputs: a database as it is; the dumps (campaign/store_dump.hpp) imported
// (`campaign import`) into temporary databases, removed when this goes out of scope. Dumps of
// one configuration (one campaign: its per-size dumps, or the dumps of its cluster jobs) go into
// one database, merged as `campaign import` merges them; dumps of configurations that differ
// (in dt_frac or seed: analysed together as load_store_union allows) into one each.
class InputStores {
 public:
  explicit InputStores(const std::vector<std::string>& inputs) {
    std::vector<std::string> dumps;
    for (const auto& in : inputs) {
      if (is_dump(in)) {
        dumps.push_back(in);
      } else {
        paths_.push_back(in);
        labels_.push_back(in);
      }
    }
    if (dumps.empty()) return;
    // Each dump's configuration, from a database of its own; then one database per configuration.
    std::vector<std::pair<nlohmann::json, std::vector<std::string>>> groups;
    for (std::size_t i = 0; i < dumps.size(); ++i) {
      const std::string db = db_path(fmt::format("dump{}", i));
      const long n = import(db, {dumps[i]}).read;
      std::cerr << fmt::format("{}: {} trials read from the dump\n", dumps[i], n);
      const nlohmann::json config = Store::open(db, true)->config();
      auto g = std::find_if(groups.begin(), groups.end(),
                            [&](const auto& x) { return x.first == config; });
      if (g == groups.end()) groups.push_back({config, {dumps[i]}});
      else g->second.push_back(dumps[i]);
      singles_.emplace_back(db, dumps[i]);
    }
    for (std::size_t k = 0; k < groups.size(); ++k) {
      const auto& members = groups[k].second;
      std::string label;
      for (const auto& m : members) label += (label.empty() ? "" : " + ") + m;
      std::string db =
          singles_[static_cast<std::size_t>(std::find(dumps.begin(), dumps.end(), members[0]) -
                                            dumps.begin())]
              .first;
      if (members.size() > 1) {
        db = db_path(fmt::format("group{}", k));
        import(db, members);
      }
      paths_.push_back(db);
      labels_.push_back(label);
      temp_labels_.emplace_back(db, label);
    }
  }
  const std::vector<std::string>& paths() const { return paths_; }    // the stores to open
  const std::vector<std::string>& labels() const { return labels_; }  // their names, same order
  // text with every temporary database's path replaced by the name of its dumps.
  std::string relabel(std::string text) const {
    for (const auto* list : {&temp_labels_, &singles_})
      for (const auto& [db, name] : *list)
        for (std::size_t at; (at = text.find(db)) != std::string::npos;)
          text.replace(at, db.size(), name);
    return text;
  }

 private:
  std::string db_path(const std::string& stem) {
    return (std::filesystem::path(dir_.path()) / (stem + ".db")).string();
  }
  ImportSummary import(const std::string& db, const std::vector<std::string>& dumps) {
    try {
      return import_dumps(db, dumps);
    } catch (const io::ConfigError& e) {
      std::string names;
      for (const auto& d : dumps) names += " " + d;
      throw io::ConfigError(
          fmt::format("{} (analyze reads dumps as `yieldscale campaign import NEW.db{}` would; "
                      "the database it makes analyses the same)",
                      relabel(e.what()), names));
    }
  }
  TempDir dir_;  // first: removed last, also when the constructor throws
  std::vector<std::string> paths_, labels_;
  std::vector<std::pair<std::string, std::string>> singles_, temp_labels_;  // database, name
};

bool is_csv(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  return ext == ".csv";
}

}  // namespace

void refuse_outputs_onto_input(const std::string& input, const std::string& out_dir) {
  namespace fs = std::filesystem;
  const fs::path o(out_dir);
  io::refuse_output_onto_input(out_dir, {input}, "-o");
  for (const char* f : {"analysis.json", "points.csv", "fss_scan.csv", "index.html"})
    io::refuse_output_onto_input((o / f).string(), {input}, "-o");
  io::refuse_output_onto_input((o / "analysis").string(), {input}, "-o");
  for (const char* f : {"analysis.json", "points.csv", "fss_scan.csv"})
    io::refuse_output_onto_input((o / "analysis" / f).string(), {input}, "-o");
}

std::vector<analysis::TrialRecord> read_analysis_input(const std::vector<std::string>& inputs,
                                                       const std::string& out_dir,
                                                       analysis::AnalysisOptions& opt) {
  if (inputs.empty())
    throw io::ConfigError("no campaign database given (nor a dump or a CSV file)");
  for (const auto& in : inputs) {
    if (std::filesystem::is_directory(in))
      throw io::ConfigError(in + ": is a directory, not a campaign database file");
    if (is_csv(in) && inputs.size() > 1)
      throw io::ConfigError(in + ": a CSV file is analysed on its own, not with other inputs");
  }
  std::vector<analysis::TrialRecord> records;
  const std::string& first = inputs.at(0);
  if (is_csv(first)) {
    if (!std::filesystem::exists(first)) throw io::ConfigError(first + ": no such CSV file");
    refuse_outputs_onto_input(first, out_dir);
    try {
      records = analysis::read_trials_csv(first);
    } catch (const analysis::CsvError& e) {
      throw io::ConfigError(e.what());
    }
    opt.source = first;
    return records;
  }
  for (const auto& db : inputs) {
    if (!std::filesystem::exists(db)) throw io::ConfigError(db + ": no such campaign database");
    refuse_outputs_onto_input(db, out_dir);
  }
  const InputStores stores(inputs);  // dumps through temporary databases
  StoreUnion u;
  try {
    u = load_store_union(stores.paths(), opt.allow_mixed);
  } catch (const io::ConfigError& e) {
    std::string msg = stores.relabel(e.what());
    if (msg.find("not a yieldscale campaign database") != std::string::npos)
      msg +=
          " (analyze reads campaign databases, dumps (.jsonl.gz, `campaign dump`) and CSV "
          "files of trials (.csv); `yieldscale campaign import NEW.db DUMP` rebuilds a "
          "database from dumps)";
    throw io::ConfigError(msg);
  }
  opt.mixed_keys = u.mixed_keys;
  records = std::move(u.records);
  for (std::size_t i = 0; i < u.sources.size(); ++i) u.sources[i]["path"] = stores.labels().at(i);
  opt.sources = std::move(u.sources);
  opt.source = stores.relabel(u.source);
  return records;
}

void write_analysis_files(const nlohmann::json& result, const std::string& out_dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec || !fs::is_directory(out_dir))
    throw io::ConfigError("-o: cannot create the output directory '" + out_dir + "'" +
                          (ec ? ": " + ec.message() : std::string(" (a file is in the way)")));
  std::vector<std::unique_ptr<io::AtomicFile>> files;
  for (const auto& [name, text] : analysis::analysis_files(result)) {
    files.push_back(std::make_unique<io::AtomicFile>((fs::path(out_dir) / name).string()));
    files.back()->stream() << text;
    files.back()->finish();
  }
  for (auto& f : files) f->commit();
}

}  // namespace ys::campaign
