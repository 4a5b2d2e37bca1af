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
//   trial     integer trial index                      (optional)
// Blank lines and lines starting with '#' are skipped; no quoting. Any other column, a missing
// column, a row with the wrong number of fields or a value out of range is an error.
#pragma once
#include <stdexcept>
#include <string>
#include <vector>

#include "yieldscale/analysis/trial_record.hpp"

namespace ys::analysis {

// Thrown with "FILE:LINE: column 'NAME' = 'VALUE' is not ... (allowed: ...)".
struct CsvError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

std::vector<TrialRecord> read_trials_csv(const std::string& path);

}  // namespace ys::analysis
