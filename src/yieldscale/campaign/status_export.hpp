// `campaign status` and `campaign export`: read-only views of a campaign database.
#pragma once
#include <ostream>
#include <string>

namespace ys::campaign {

// target: a campaign file (its grid gives the totals) or a database (the grid of its last run).
// One line per (L, Sigma): done/total, ms, censored, failed, summed trial wall time.
void print_status(const std::string& target, std::ostream& out);

// Every trial row, the same flat columns in both formats: the table's scalar columns (not the
// full result JSON), then the result's parameters and the microstructure scalars (initial_*,
// final_*). csv: one header row, then one row per trial; json: an array of flat objects, keys in
// that order, null where the CSV leaves a field empty. A row whose result is not JSON is an
// error naming (L, Sigma, trial).
void export_trials(const std::string& db_path, const std::string& format, std::ostream& out);

}  // namespace ys::campaign
