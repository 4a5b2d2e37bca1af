// A campaign file (TOML): the physics keys of the trial key table at top level, plus the grid
// keys dim, L = [..], sigma = [..], trials, seed and the optional name and db.
// Parsing validates everything before any database is touched; bad input throws io::ConfigError.
#pragma once
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "yieldscale/io/params.hpp"

namespace ys::campaign {

struct CampaignSpec {
  std::string source;   // the campaign file
  std::string name;     // default: the file name without extension
  std::string db_path;  // default: the campaign file with extension .db; relative to the file
  Params base;          // every key but L, sigma, trial (the grid sets those per trial)
  std::vector<int> sizes;
  std::vector<double> sigmas;
  int trials = 0;  // per (L, sigma) point
  // Wall seconds between checkpoints of a running trial (0: none). Not physics: a checkpointed
  // trial resumes bitwise, so it may change between runs.
  double checkpoint_every_s = 300.0;

  Params trial_params(int L, double sigma, int trial) const;
  long total_trials() const { return static_cast<long>(sizes.size() * sigmas.size()) * trials; }
  // What may not change between runs of one campaign: params_to_json of the base parameters
  // without the grid keys (L, sigma, trial, N). Everything else there changes the results.
  nlohmann::json config() const;
  nlohmann::json grid() const;  // {"L": [...], "sigma": [...], "trials": n}
};

CampaignSpec load_campaign(const std::string& path);

// Names the first key whose value differs ("key 'f_tol': the database has 1e-06, the campaign
// file has 1e-05"); empty when equal. The labels name the two sides in the message.
std::string config_difference(const nlohmann::json& stored, const nlohmann::json& requested,
                              const std::string& stored_label = "the database",
                              const std::string& requested_label = "the campaign file");

}  // namespace ys::campaign
