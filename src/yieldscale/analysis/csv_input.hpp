// Trials from a CSV file, so `yieldscale analyze data.csv` fits anyone's data (LAMMPS,
// experiments, older runs) exactly as it fits a campaign (docs/analysis-json.md "CSV input").
// One header row naming the columns, in any order:
//   dim       2 or 3                                   (required)
//   L         system size, integer >= 2                (required)
//   sigma     Sigma = tau/p (riverbed: Sigma'), >= 0   (required)
//   gamma_ms  strain at MS; a censored trial's strain when it was stopped (riverbed: delta_ms),
//             finite and >= 0                          (required)
//   censored  0/1 or false/true                        (required)
//   geometry  shear | riverbed, default shear          (optional)
//   trial     integer trial index                      (optional; a trial given twice is an
//             error naming both lines)
//   status    ms | censored | failed, as `campaign export --format csv` writes it (optional;
//             failed trials are counted, their gamma_ms may be empty)
// Other columns (the export's reason, steps, microstructure; a LAMMPS run's steps_shear) are
// ignored, listed once in a note. Blank lines and lines starting with '#' are skipped; a UTF-8
// BOM is skipped; a field in double quotes may hold commas ("" is a quote). A missing required
// column, a row with the wrong number of fields or a value out of range is an error; messages
// show at most 60 characters of a value.
#pragma once
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "yieldscale/analysis/stats/trial_record.hpp"

namespace ys::analysis {

// Thrown with "FILE:LINE: column 'NAME' = 'VALUE' is not ... (allowed: ...)".
struct CsvError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The ignored columns' note goes to `notes`; the one-argument form writes it on std::cerr.
std::vector<TrialRecord> read_trials_csv(const std::string& path, std::ostream& notes);
std::vector<TrialRecord> read_trials_csv(const std::string& path);

}  // namespace ys::analysis
