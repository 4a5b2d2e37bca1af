// The analysis and report steps shared by `analyze`, `report` and `demo`.
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "yieldscale/analysis/analyze.hpp"

namespace ys::cli {

// Analyses the databases (several as one study, campaign/store_union.hpp; a dump, .jsonl.gz, is
// read as the database it was dumped from; or one .csv file of trials) into out_dir (ConfigError for a missing/empty input, stores that cannot be combined,
// a bad CSV row or a bad fit input; nothing is written then), then prints every warning and the
// headline sentences on stderr.
std::string run_analysis(const std::vector<std::string>& inputs, const std::string& out_dir,
                         const analysis::AnalysisOptions& opt);
// The input's name without its suffixes (.db, .csv, .jsonl.gz): the default output's stem.
std::string input_stem(const std::string& path);
// Refuses (ConfigError) an output directory whose files would overwrite the database: the
// directory itself, its analysis files, index.html, analysis/ and its files.
void refuse_outputs_onto_db(const std::string& db, const std::string& out_dir);
// Draws the figures and the HTML page of an analysis directory into report_dir (plots/make_report.py
// with Debian's /usr/bin/python3). Returns the exit status of the report script.
int run_report(const std::string& analysis_dir, const std::string& report_dir);

// One sentence per (geometry, dim): the headline estimate with its uncertainties and 95 %
// interval, or why there is none (analysis.json "fss[].headline").
std::vector<std::string> headline_sentences(const nlohmann::json& analysis);

analysis::AnalysisOptions analysis_options(
    const std::vector<std::pair<std::string, std::string>>& opts);
// The positional inputs (one or more) and the options of `analyze` and `report`.
std::pair<std::vector<std::string>, std::vector<std::pair<std::string, std::string>>> parse_db_args(
    const std::vector<std::string>& args, const std::string& usage);
std::string option_or(const std::vector<std::pair<std::string, std::string>>& opts,
                      const std::string& key, const std::string& fallback);

}  // namespace ys::cli
