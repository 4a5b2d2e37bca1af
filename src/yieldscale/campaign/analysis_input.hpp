// The inputs and outputs of an analysis, shared by `yieldscale analyze` / `report`
// (cli/analyze_command.cpp) and Python's analyze() (python/module.cpp), so both accept the same
// files and write the same way:
//   inputs: one campaign database or several as one study (store_union.hpp); dumps
//           (.jsonl.gz or .jsonl, `campaign dump`, told from a database by their first bytes),
//           each read as the database it was dumped from (imported into temporary databases,
//           removed afterwards; the dumps of one configuration merged as `campaign import`
//           merges them); or one CSV file of trials (.csv, analysis/csv_input.hpp), on its own.
//   outputs: the analysis files (analysis/write_analysis.hpp) into a directory, each through
//           io::AtomicFile, all written and checked before any is renamed into place.
#pragma once
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "yieldscale/analysis/analyze.hpp"
#include "yieldscale/analysis/stats/trial_record.hpp"

namespace ys::campaign {

// The trials of the inputs, with opt.source, opt.sources and opt.mixed_keys set from them (opt's
// allow_mixed is used). Refuses (io::ConfigError) a missing input, a directory, a CSV file among
// other inputs, an output directory whose files would overwrite an input
// (refuse_outputs_onto_input), stores that cannot be combined and a bad CSV row. Error messages
// name a dump, never its temporary database.
std::vector<analysis::TrialRecord> read_analysis_input(const std::vector<std::string>& inputs,
                                                       const std::string& out_dir,
                                                       analysis::AnalysisOptions& opt);

// Refuses (io::ConfigError) an output directory whose files would overwrite the input: the
// directory itself, its analysis files, index.html, analysis/ and its files.
void refuse_outputs_onto_input(const std::string& input, const std::string& out_dir);

// The analysis files of `analysis` into out_dir (created if needed), atomically: each is written,
// closed and fsync'ed beside its target first, and only when all are complete are they renamed
// into place. A failure (a full disk) leaves out_dir's previous files as they were and no
// temporary behind, and throws io::ConfigError.
void write_analysis_files(const nlohmann::json& analysis, const std::string& out_dir);

}  // namespace ys::campaign
