// yieldscale analyze campaign.db [more.db ...]|data.csv [-o DIR] [--estimator E] [--bootstrap N]
//   [--seed N] [--covariance paired|diagonal|paired:SCALE]
// : ensemble statistics and scaling fits of a campaign database (or of several, as one
// study: campaign/store_union.hpp), or of trials in a CSV file (analysis/csv_input.hpp), into DIR
// (analysis.json, points.csv, fss_scan.csv).
#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "yieldscale/analysis/analyze.hpp"
#include "yieldscale/analysis/csv_input.hpp"
#include "yieldscale/analysis/write_analysis.hpp"
#include "yieldscale/campaign/store.hpp"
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
    campaign::StoreUnion u = campaign::load_store_union(inputs, opt.allow_mixed);
    opt.mixed_keys = u.mixed_keys;
    records = std::move(u.records);
    opt.sources = std::move(u.sources);
    opt.source = std::move(u.source);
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
  analysis::AnalysisOptions o;
  for (const auto& [k, v] : opts) {
    if (k == "estimator") {
      if (v != "mean_mle" && v != "mean" && v != "rmean_km")
        throw io::ConfigError("--estimator '" + v +
                              "' is not allowed (allowed: mean_mle, mean, rmean_km)");
      o.estimator = v;
    } else if (k == "bootstrap") {
      try {
        o.bootstrap_resamples = std::stoi(v);
      } catch (const std::exception&) {
        o.bootstrap_resamples = -1;
      }
      if (o.bootstrap_resamples < 0 || o.bootstrap_resamples > 100000)
        throw io::ConfigError("--bootstrap '" + v +
                              "' is not allowed (allowed: integer 0..100000)");
    } else if (k == "covariance") {
      const std::string bad = "--covariance '" + v +
                              "' is not allowed (allowed: paired, diagonal, or paired:SCALE with "
                              "0 <= SCALE <= 1)";
      if (v == "paired" || v == "diagonal") {
        o.correlated_points = v == "paired";
      } else if (v.rfind("paired:", 0) == 0) {
        const std::string num = v.substr(7);
        try {
          std::size_t used = 0;
          o.correlation_scale = std::stod(num, &used);
          if (used != num.size()) throw std::invalid_argument(num);
        } catch (const std::exception&) {
          throw io::ConfigError(bad);
        }
        if (!(o.correlation_scale >= 0.0 && o.correlation_scale <= 1.0)) throw io::ConfigError(bad);
      } else {
        throw io::ConfigError(bad);
      }
    } else if (k == "allow-mixed") {
      // Keys in which the stores of one study may differ (one protocol per analysis otherwise).
      std::size_t from = 0;
      while (from <= v.size()) {
        const std::size_t comma = std::min(v.find(',', from), v.size());
        const std::string key = v.substr(from, comma - from);
        if (!io::find_param_key(key) || key == "seed")
          throw io::ConfigError("--allow-mixed '" + key +
                                "' is not allowed (allowed: physics keys of `yieldscale keys`, "
                                "comma-separated, e.g. dt_frac; the seed may always differ)");
        o.allow_mixed.push_back(key);
        from = comma + 1;
      }
    } else if (k == "seed") {
      try {
        std::size_t used = 0;
        o.seed = std::stoull(v, &used);
        if (used != v.size() || v[0] == '-') throw std::invalid_argument(v);
      } catch (const std::exception&) {
        throw io::ConfigError("--seed '" + v + "' is not allowed (allowed: integer >= 0)");
      }
    }
  }
  return o;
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
      "yieldscale analyze campaign.db [more.db ...]|data.csv [-o DIR] "
      "[--estimator mean_mle|mean|rmean_km] [--bootstrap N] [--seed N] "
      "[--covariance paired|diagonal|paired:SCALE] [--allow-mixed KEY[,KEY]]";
  const auto [inputs, opts] = parse_db_args(args, usage);
  const std::string out =
      option_or(opts, "output",
                std::filesystem::path(inputs[0]).replace_extension("").string() + "_analysis");
  run_analysis(inputs, out, analysis_options(opts));
  std::cerr << "analysis written to " << out << "/analysis.json (points.csv, fss_scan.csv)\n";
  return 0;
}

const RegisterCommand reg("analyze",
                          "campaign.db|data.csv [-o DIR]  ensemble statistics and scaling fits",
                          analyze_command);

}  // namespace
}  // namespace ys::cli
