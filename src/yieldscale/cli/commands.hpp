// Subcommands of the yieldscale executable. Each is thin: parse, call the library, print.
// Exit codes: 0 success, 1 runtime failure, 2 bad input (configuration, arguments, files).
#pragma once
#include <string>
#include <vector>

namespace ys::cli {

int trial_command(const std::vector<std::string>& args);

// Parses "--key value" / "--key=value" pairs and an optional positional TOML file into Params
// overrides; shared by the subcommands that take trial parameters.
struct KeyArgs {
  std::string config_file;
  std::vector<std::pair<std::string, std::string>> keys;
  std::vector<std::pair<std::string, std::string>> options;  // non-parameter flags
};
KeyArgs parse_key_args(const std::vector<std::string>& args,
                       const std::vector<std::string>& flag_options,
                       const std::vector<std::string>& bool_options);

}  // namespace ys::cli
