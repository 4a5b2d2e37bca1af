// Shared helpers of the subcommands (each subcommand lives in cli/<name>_command.cpp and registers
// itself in command_registry.hpp).
#pragma once
#include <string>
#include <utility>
#include <vector>

namespace ys::cli {

// Parses "--key value" / "--key=value" pairs and an optional positional TOML file. Keys of the
// parameter table go to `keys`; names in flag_options (take a value) and bool_options (no value)
// go to `options`; anything else is an error naming the closest valid option.
struct KeyArgs {
  std::string config_file;
  std::vector<std::pair<std::string, std::string>> keys;
  std::vector<std::pair<std::string, std::string>> options;
};
KeyArgs parse_key_args(const std::vector<std::string>& args,
                       const std::vector<std::string>& flag_options,
                       const std::vector<std::string>& bool_options);

}  // namespace ys::cli

namespace ys::cli {
// The value of --jobs (campaign run, demo): an integer 1..4096, else io::ConfigError naming the
// allowed range.
int parse_jobs(const std::string& value);
// `campaign estimate` (cli/campaign_estimate.cpp): the predicted cost of a campaign's missing
// trials before anything runs.
int estimate_command(const std::vector<std::string>& args);
int plan_command(const std::vector<std::string>& args);  // campaign plan
}  // namespace ys::cli
