// yieldscale trial [config.toml] [--key value ...]: one trial, JSON result on stdout,
// progress on stderr.
#include <cstdio>
#include <fstream>
#include <iostream>

#include <fmt/format.h>

#include "yieldscale/cli/command_registry.hpp"
#include "yieldscale/cli/commands.hpp"
#include "yieldscale/io/key_table.hpp"
#include "yieldscale/protocol/trial.hpp"

namespace ys::cli {
namespace {

int trial_command(const std::vector<std::string>& args) {
  const KeyArgs ka = parse_key_args(args, {"output"}, {"quiet", "help"});
  bool quiet = false;
  std::string output;
  for (const auto& [k, v] : ka.options) {
    if (k == "quiet") quiet = v != "false";
    if (k == "output") output = v;
    if (k == "help") {
      std::cout << "usage: yieldscale trial [config.toml] [--key value ...] [--output FILE] "
                   "[--quiet]\n\nkeys:\n"
                << io::describe_keys();
      return 0;
    }
  }
  Params p;
  if (!ka.config_file.empty()) p = io::load_params_file(ka.config_file);
  for (const auto& [k, v] : ka.keys) io::set_param_text(p, k, v, "command line");
  io::validate(p, ka.config_file.empty() ? "command line" : ka.config_file);

  protocol::Progress progress;
  if (!quiet)
    progress = [](const std::string& stage, double t, double strain, double fg, double fp) {
      std::fprintf(stderr, "\r[%s] t = %.4g  gamma = %.4g  residual grain %.2e plate %.2e   ",
                   stage.c_str(), t, strain, fg, fp);
      std::fflush(stderr);
    };
  const protocol::TrialResult r = protocol::run_trial(p, progress);
  if (!quiet) std::fprintf(stderr, "\r%-90s\r", "");
  const std::string text = protocol::to_json(r).dump(2);
  if (!output.empty()) {
    std::ofstream out(output);
    if (!out) throw io::ConfigError("--output: cannot write '" + output + "'");
    out << text << "\n";
  } else {
    std::cout << text << std::endl;
  }
  return r.outcome == protocol::Outcome::failed ? 1 : 0;
}

const RegisterCommand reg("trial", "[config.toml] [--key value ...]  one trial, JSON result on stdout",
                          trial_command);

}  // namespace
}  // namespace ys::cli
