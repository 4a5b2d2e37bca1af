// `campaign status` and `campaign export`: read-only views of a campaign database.
#pragma once
#include <ostream>
#include <string>

namespace ys::campaign {

// target: a campaign file (its grid gives the totals) or a database (the grid of its last run).
// One line per (L, Sigma): done/total, ms, censored, failed, summed trial wall time.
void print_status(const std::string& target, std::ostream& out);

// Every trial row. csv: the scalar columns (not the full result JSON); json: an array of
// objects, the columns plus "result" as a JSON object.
void export_trials(const std::string& db_path, const std::string& format, std::ostream& out);

}  // namespace ys::campaign
