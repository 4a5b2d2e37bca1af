// The compact, text form of a campaign database (docs/campaigns.md "Dumps"): what a repository
// or a cluster job hands on instead of the SQLite file. One JSON object per line, gzip-compressed
// (plain text is read too):
//   line 1: {"format": "yieldscale-dump", "dump_version": 1, "name", "config", "grid",
//            "code_version", "trials": n}
//   then one line per trial, the stored to_json(TrialResult), sorted by (L, Sigma, trial).
// Packings are not in it: they are deterministic from (seed, dim, L, trial) and `campaign run`
// prepares the missing ones again, bitwise the same (the store's packings are a cache).
#pragma once
#include <optional>
#include <string>
#include <vector>

namespace ys::campaign {

struct ImportSummary {
  long read = 0;   // trial lines read
  long added = 0;  // rows new to the database
  long same = 0;   // rows the database had, with the same result
  bool created = false;
};

// Writes every trial of db_path (only those of size L = *size when given) to out_path (".gz"
// suffix: gzip; else plain JSONL), through a temporary file renamed into place only when
// complete. Returns the number of trials. One file per size keeps a growing campaign's files
// small and leaves the finished sizes' files byte-identical from chunk to chunk.
long dump_store(const std::string& db_path, const std::string& out_path,
                std::optional<int> size = std::nullopt);

// Reads dumps into db_path: creates the database from the first dump's configuration when it
// does not exist; otherwise (and for every further dump) the physics must be the database's
// (config_difference) or nothing is written. A trial the database has already must carry the
// same status and gamma_ms (same physics, same build), else io::ConfigError names it. Merging
// the dumps of separate cluster jobs of one campaign is the same call with several inputs.
ImportSummary import_dumps(const std::string& db_path, const std::vector<std::string>& inputs);

}  // namespace ys::campaign
