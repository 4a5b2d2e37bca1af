// yieldscale analyze campaign.db [-o DIR] [--estimator E] [--bootstrap N]: ensemble statistics
// and scaling fits of a campaign database into DIR (analysis.json, points.csv, fss_scan.csv).
#include <filesystem>
#include <iostream>

#include <unistd.h>

#include <fmt/format.h>

#include "yieldscale/analysis/analyze.hpp"
#include "yieldscale/campaign/store.hpp"
#include "yieldscale/cli/analysis_steps.hpp"
#include "yieldscale/cli/command_registry.hpp"
#include "yieldscale/io/atomic_file.hpp"
#include "yieldscale/io/key_table.hpp"

namespace ys::cli {

namespace {

// The analysis files of write_analysis, each replaced whole: written into a fresh directory
// beside out_dir, then renamed into it one by one (an error before leaves out_dir as it was).
void write_analysis_atomic(const nlohmann::json& result, const std::string& out_dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec || !fs::is_directory(out_dir))
    throw io::ConfigError("-o: cannot create the output directory '" + out_dir + "'" +
                          (ec ? ": " + ec.message() : std::string(" (a file is in the way)")));
  const fs::path tmp = fs::path(out_dir) / fmt::format(".partial-{}", getpid());
  fs::remove_all(tmp, ec);
  try {
    analysis::write_analysis(result, tmp.string());
    for (const auto& f : fs::directory_iterator(tmp))
      fs::rename(f.path(), fs::path(out_dir) / f.path().filename());
  } catch (...) {
    fs::remove_all(tmp, ec);
    throw;
  }
  fs::remove_all(tmp, ec);
}

}  // namespace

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

std::string run_analysis(const std::string& db, const std::string& out_dir,
                         const analysis::AnalysisOptions& base) {
  if (std::filesystem::is_directory(db))
    throw io::ConfigError(db + ": is a directory, not a campaign database file");
  if (!std::filesystem::exists(db))
    throw io::ConfigError(db + ": no such campaign database");
  refuse_outputs_onto_db(db, out_dir);
  const auto records = campaign::load_trial_records(db);
  if (records.empty()) throw io::ConfigError(db + ": the campaign database holds no trials yet");
  analysis::AnalysisOptions opt = base;
  opt.source = db;
  nlohmann::json result;
  try {
    result = analysis::analyze(records, opt);
  } catch (const std::runtime_error& e) {
    throw io::ConfigError(std::string("analyze: ") + e.what());
  }
  write_analysis_atomic(result, out_dir);
  return out_dir;
}

analysis::AnalysisOptions analysis_options(const std::vector<std::pair<std::string, std::string>>& opts) {
  analysis::AnalysisOptions o;
  for (const auto& [k, v] : opts) {
    if (k == "estimator") {
      if (v != "mean_mle" && v != "mean" && v != "rmean_km")
        throw io::ConfigError("--estimator '" + v + "' is not allowed (allowed: mean_mle, mean, rmean_km)");
      o.estimator = v;
    } else if (k == "bootstrap") {
      try {
        o.bootstrap_resamples = std::stoi(v);
      } catch (const std::exception&) {
        o.bootstrap_resamples = -1;
      }
      if (o.bootstrap_resamples < 0 || o.bootstrap_resamples > 100000)
        throw io::ConfigError("--bootstrap '" + v + "' is not allowed (allowed: integer 0..100000)");
    }
  }
  return o;
}

std::pair<std::string, std::vector<std::pair<std::string, std::string>>> parse_db_args(
    const std::vector<std::string>& args, const std::string& usage) {
  std::string db;
  std::vector<std::pair<std::string, std::string>> opts;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "-o" || a == "--output" || a == "--estimator" || a == "--bootstrap") {
      if (i + 1 >= args.size()) throw io::ConfigError("option '" + a + "' needs a value");
      const std::string key = a == "-o" || a == "--output" ? "output" : a.substr(2);
      for (const auto& [k, v] : opts)
        if (k == key)
          throw io::ConfigError("option '" + a + "' given twice ('" + v + "' and '" + args[i + 1] +
                                "'); give it once");
      opts.emplace_back(key, args[++i]);
    } else if (a.rfind("-", 0) == 0) {
      throw io::ConfigError("unknown option '" + a + "' (usage: " + usage + ")");
    } else if (db.empty()) {
      db = a;
    } else {
      throw io::ConfigError("more than one database given ('" + db + "', '" + a + "')");
    }
  }
  if (db.empty()) throw io::ConfigError("no campaign database given (usage: " + usage + ")");
  return {db, opts};
}

std::string option_or(const std::vector<std::pair<std::string, std::string>>& opts,
                      const std::string& key, const std::string& fallback) {
  for (const auto& [k, v] : opts)
    if (k == key) return v;
  return fallback;
}

namespace {

int analyze_command(const std::vector<std::string>& args) {
  const std::string usage = "yieldscale analyze campaign.db [-o DIR] [--estimator mean_mle|mean|rmean_km] [--bootstrap N]";
  const auto [db, opts] = parse_db_args(args, usage);
  const std::string out = option_or(opts, "output", std::filesystem::path(db).replace_extension("").string() + "_analysis");
  run_analysis(db, out, analysis_options(opts));
  std::cerr << "analysis written to " << out << "/analysis.json (points.csv, fss_scan.csv)\n";
  return 0;
}

const RegisterCommand reg("analyze", "campaign.db [-o DIR]  ensemble statistics and scaling fits",
                          analyze_command);

}  // namespace
}  // namespace ys::cli
