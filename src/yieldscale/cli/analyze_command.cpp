// yieldscale analyze campaign.db|dump.jsonl.gz [more ...]|data.csv [-o DIR] [--estimator E]
//   [--bootstrap N] [--seed N] [--covariance paired|diagonal|paired:SCALE]
// : ensemble statistics and scaling fits of a campaign database (or of several, as one
// study: campaign/store_union.hpp; a dump, campaign/store_dump.hpp, counts as the database it
// was dumped from), or of trials in a CSV file (analysis/csv_input.hpp), into DIR
// (analysis.json, points.csv, fss_scan.csv).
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

#include "yieldscale/analysis/analyze.hpp"
#include "yieldscale/analysis/csv_input.hpp"
#include "yieldscale/analysis/write_analysis.hpp"
#include "yieldscale/campaign/analysis_options.hpp"
#include "yieldscale/campaign/store.hpp"
#include "yieldscale/campaign/store_dump.hpp"
#include "yieldscale/campaign/store_union.hpp"
#include "yieldscale/cli/analysis_steps.hpp"
#include "yieldscale/cli/command_registry.hpp"
#include "yieldscale/io/atomic_file.hpp"
#include "yieldscale/io/key_table.hpp"

namespace ys::cli {

namespace {

// The analysis files (analysis/write_analysis.hpp), each through io::AtomicFile: every file is
// written, closed and fsync'ed beside its target first, and only when all of them are complete
// are they renamed into place. A failure (a full disk) leaves out_dir's previous files as they
// were and no temporary behind, and exits non-zero.
void write_analysis_atomic(const nlohmann::json& result, const std::string& out_dir) {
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

}  // namespace

std::vector<std::string> headline_sentences(const nlohmann::json& analysis) {
  std::vector<std::string> out;
  for (const auto& f : analysis.at("fss")) {
    const std::string label = "fss (" + f.at("geometry").get<std::string>() + ", " +
                              std::to_string(f.at("dim").get<int>()) + ")";
    const auto& h = f.at("headline");
    if (h.is_null()) continue;
    if (!h.contains("sigma_c") || !h.at("sigma_c").is_object()) {
      out.push_back(label + ": " + h.value("reason", std::string("no headline estimate")));
      continue;
    }
    std::string line = label + " headline:";
    const char* names[3] = {"Sigma_c", "nu", "beta/nu"};
    const char* keys[3] = {"sigma_c", "nu", "beta_over_nu"};
    auto pair = [](const nlohmann::json& iv) {
      char b[80];
      std::snprintf(b, sizeof b, "[%.4g, %.4g]", iv[0].get<double>(), iv[1].get<double>());
      return std::string(b);
    };
    for (int k = 0; k < 3; ++k) {
      const auto& u = h.at(keys[k]);
      const std::string status = u.value("status", std::string("not determined"));
      const auto& i68 = u.at("interval_68");
      const auto& i95 = u.at("interval_95");
      const bool lo_open = u.contains("open_68") && u.at("open_68")[0].get<bool>();
      char buf[320];
      if (status == "measured") {
        const double half = 0.5 * (i68[1].get<double>() - i68[0].get<double>());
        std::snprintf(buf, sizeof buf, " %s = %.4g +- %.2g (68 %% %s, 95 %% %s)", names[k],
                      u.at("value").get<double>(), half, pair(i68).c_str(),
                      i95.is_array() ? pair(i95).c_str() : "not determined");
      } else if (status == "interval") {
        std::snprintf(buf, sizeof buf, " %s in %s (68 %%; not measured: too wide)", names[k],
                      pair(i68).c_str());
      } else if (status == "bounded") {
        std::snprintf(buf, sizeof buf, " %s %s %.4g (68 %%, one-sided)", names[k],
                      lo_open ? "<=" : ">=", (lo_open ? i68[1] : i68[0]).get<double>());
      } else {
        // The profile interval beside it; a side the profile leaves open is the searched
        // range's edge, marked "open".
        const auto pi = u.value("profile_interval_68", nlohmann::json());
        const auto po = u.value("profile_open_68", nlohmann::json());
        std::string prof;
        if (pi.is_array()) {
          const bool o0 = po.is_array() && po[0].get<bool>(),
                     o1 = po.is_array() && po[1].get<bool>();
          char b[120];
          std::snprintf(b, sizeof b, " (profile likelihood 68 %% [%.4g%s, %.4g%s])",
                        pi[0].get<double>(), o0 ? " open" : "", pi[1].get<double>(),
                        o1 ? " open" : "");
          prof = b;
        }
        std::snprintf(buf, sizeof buf, " %s not determined%s", names[k], prof.c_str());
      }
      line += buf;
      line += k < 2 ? ";" : "";
    }
    if (h.at("reason").is_string()) line += "; " + h.at("reason").get<std::string>();
    int n_model = 0, n_all = 0;
    for (const auto& w : f.at("warnings")) {
      n_model += w.value("model", false) ? 1 : 0;
      ++n_all;
    }
    if (n_model > 0) {
      line += "; " + std::to_string(n_model) + " of the " + std::to_string(n_all) +
              (n_all == 1 ? " warning says" : " warnings say") +
              " the model may not describe the data";
    }
    out.push_back(line);
  }
  return out;
}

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
      const nlohmann::json config = campaign::Store::open(db, true)->config();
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
  campaign::ImportSummary import(const std::string& db, const std::vector<std::string>& dumps) {
    try {
      return campaign::import_dumps(db, dumps);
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

}  // namespace

std::string input_stem(const std::string& path) {
  std::filesystem::path p(path);
  if (p.extension() == ".gz") p.replace_extension("");
  return p.replace_extension("").string();
}

bool is_csv(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  return ext == ".csv";
}

void refuse_outputs_onto_db(const std::string& db, const std::string& out_dir) {
  namespace fs = std::filesystem;
  const fs::path o(out_dir);
  io::refuse_output_onto_input(out_dir, {db}, "-o");
  for (const char* f : {"analysis.json", "points.csv", "fss_scan.csv", "index.html"})
    io::refuse_output_onto_input((o / f).string(), {db}, "-o");
  io::refuse_output_onto_input((o / "analysis").string(), {db}, "-o");
  for (const char* f : {"analysis.json", "points.csv", "fss_scan.csv"})
    io::refuse_output_onto_input((o / "analysis" / f).string(), {db}, "-o");
}

std::string run_analysis(const std::vector<std::string>& inputs, const std::string& out_dir,
                         const analysis::AnalysisOptions& base) {
  for (const auto& in : inputs) {
    if (std::filesystem::is_directory(in))
      throw io::ConfigError(in + ": is a directory, not a campaign database file");
    if (is_csv(in) && inputs.size() > 1)
      throw io::ConfigError(in + ": a CSV file is analysed on its own, not with other inputs");
  }
  analysis::AnalysisOptions opt = base;
  std::vector<analysis::TrialRecord> records;
  const std::string& first = inputs.at(0);
  if (is_csv(first)) {
    if (!std::filesystem::exists(first)) throw io::ConfigError(first + ": no such CSV file");
    refuse_outputs_onto_db(first, out_dir);
    try {
      records = analysis::read_trials_csv(first);
    } catch (const analysis::CsvError& e) {
      throw io::ConfigError(e.what());
    }
    opt.source = first;
  } else {
    for (const auto& db : inputs) {
      if (!std::filesystem::exists(db)) throw io::ConfigError(db + ": no such campaign database");
      refuse_outputs_onto_db(db, out_dir);
    }
    const InputStores stores(inputs);  // dumps through temporary databases
    campaign::StoreUnion u;
    try {
      u = campaign::load_store_union(stores.paths(), opt.allow_mixed);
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
  }
  nlohmann::json result;
  try {
    result = analysis::analyze(records, opt);
  } catch (const std::runtime_error& e) {
    throw io::ConfigError(std::string("analyze: ") + e.what());
  }
  write_analysis_atomic(result, out_dir);
  for (const auto& w : result.at("warnings"))
    std::cerr << "warning: " << w.get<std::string>() << '\n';
  for (const auto& line : headline_sentences(result)) std::cerr << line << '\n';
  return out_dir;
}

analysis::AnalysisOptions analysis_options(
    const std::vector<std::pair<std::string, std::string>>& opts) {
  return campaign::parse_analysis_options(opts, "--");
}

std::pair<std::vector<std::string>, std::vector<std::pair<std::string, std::string>>> parse_db_args(
    const std::vector<std::string>& args, const std::string& usage) {
  std::vector<std::string> inputs;
  std::vector<std::pair<std::string, std::string>> opts;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "-o" || a == "--output" || a == "--estimator" || a == "--bootstrap" || a == "--seed" ||
        a == "--covariance" || a == "--allow-mixed") {
      if (i + 1 >= args.size()) throw io::ConfigError("option '" + a + "' needs a value");
      const std::string key = a == "-o" || a == "--output" ? "output" : a.substr(2);
      for (const auto& [k, v] : opts)
        if (k == key)
          throw io::ConfigError("option '" + a + "' given twice ('" + v + "' and '" + args[i + 1] +
                                "'); give it once");
      opts.emplace_back(key, args[++i]);
    } else if (a.rfind("-", 0) == 0) {
      throw io::ConfigError("unknown option '" + a + "' (usage: " + usage + ")");
    } else {
      inputs.push_back(a);
    }
  }
  if (inputs.empty())
    throw io::ConfigError("no campaign database given (nor a CSV file; usage: " + usage + ")");
  return {inputs, opts};
}

std::string option_or(const std::vector<std::pair<std::string, std::string>>& opts,
                      const std::string& key, const std::string& fallback) {
  for (const auto& [k, v] : opts)
    if (k == key) return v;
  return fallback;
}

namespace {

int analyze_command(const std::vector<std::string>& args) {
  const std::string usage =
      "yieldscale analyze campaign.db|dump.jsonl.gz [more ...]|data.csv [-o DIR] "
      "[--estimator mean_mle|mean|rmean_km] [--bootstrap N] [--seed N] "
      "[--covariance paired|diagonal|paired:SCALE] [--allow-mixed KEY[,KEY]]";
  const auto [inputs, opts] = parse_db_args(args, usage);
  const std::string out = option_or(opts, "output", input_stem(inputs[0]) + "_analysis");
  run_analysis(inputs, out, analysis_options(opts));
  std::cerr << "analysis written to " << out << "/analysis.json (points.csv, fss_scan.csv)\n";
  return 0;
}

const RegisterCommand reg("analyze",
                          "campaign.db|data.csv [-o DIR]  ensemble statistics and scaling fits",
                          analyze_command);

}  // namespace
}  // namespace ys::cli
