// yieldscale analyze campaign.db|dump.jsonl.gz [more ...]|data.csv [-o DIR] [--estimator E]
//   [--bootstrap N] [--seed N] [--covariance paired|diagonal|paired:SCALE]
// : ensemble statistics and scaling fits of a campaign database (or of several, as one
// study: campaign/store_union.hpp; a dump, campaign/store_dump.hpp, counts as the database it
// was dumped from), or of trials in a CSV file (analysis/csv_input.hpp), into DIR
// (analysis.json, points.csv, fss_scan.csv).
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <stdexcept>

#include <fmt/format.h>

#include "yieldscale/analysis/analyze.hpp"
#include "yieldscale/campaign/analysis_input.hpp"
#include "yieldscale/campaign/analysis_options.hpp"
#include "yieldscale/cli/analysis_steps.hpp"
#include "yieldscale/cli/command_registry.hpp"
#include "yieldscale/io/key_table.hpp"

namespace ys::cli {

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

std::string input_stem(const std::string& path) {
  std::filesystem::path p(path);
  if (p.extension() == ".gz") p.replace_extension("");
  return p.replace_extension("").string();
}

void refuse_outputs_onto_db(const std::string& db, const std::string& out_dir) {
  campaign::refuse_outputs_onto_input(db, out_dir);
}

std::string run_analysis(const std::vector<std::string>& inputs, const std::string& out_dir,
                         const analysis::AnalysisOptions& base) {
  analysis::AnalysisOptions opt = base;
  // Databases, dumps or one CSV file, read as Python's analyze() reads them.
  const std::vector<analysis::TrialRecord> records =
      campaign::read_analysis_input(inputs, out_dir, opt);
  nlohmann::json result;
  try {
    result = analysis::analyze(records, opt);
  } catch (const std::runtime_error& e) {
    throw io::ConfigError(std::string("analyze: ") + e.what());
  }
  campaign::write_analysis_files(result, out_dir);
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
