// yieldscale campaign run|status|export: grids of trials in one SQLite database
// (campaign/run_campaign.hpp, docs/campaigns.md).
#include <fstream>
#include <iostream>

#include <fmt/format.h>

#include "yieldscale/campaign/report.hpp"
#include "yieldscale/campaign/run_campaign.hpp"
#include "yieldscale/campaign/store_dump.hpp"
#include "yieldscale/cli/command_registry.hpp"
#include "yieldscale/cli/commands.hpp"
#include "yieldscale/io/key_table.hpp"
#include "yieldscale/io/suggest.hpp"

namespace ys::cli {
namespace {

constexpr const char* kUsage =
    "usage: yieldscale campaign run campaign.toml [--jobs N] [--quiet]\n"
    "       yieldscale campaign status campaign.toml|file.db\n"
    "       yieldscale campaign export file.db --format csv|json [-o FILE]\n"
    "       yieldscale campaign dump file.db -o FILE.jsonl.gz\n"
    "       yieldscale campaign import file.db DUMP.jsonl.gz [DUMP ...]\n"
    "       yieldscale campaign estimate campaign.toml [--jobs N]\n"
    "see docs/campaigns.md\n";

// Options only: the campaign keys live in the campaign file, never on the command line.
KeyArgs parse(const std::vector<std::string>& args, const std::vector<std::string>& flags,
              const std::vector<std::string>& bools, const std::string& what) {
  std::vector<std::string> a;
  for (const auto& s : args) a.push_back(s == "-o" ? "--output" : s);
  KeyArgs ka = parse_key_args(a, flags, bools);
  if (!ka.keys.empty())
    throw io::ConfigError(fmt::format("command line: '--{}' is a key of the campaign file, not an "
                                      "option of 'campaign {}'", ka.keys.front().first, what));
  if (ka.config_file.empty())
    throw io::ConfigError(fmt::format("command line: 'campaign {}' needs a file\n{}", what, kUsage));
  return ka;
}

int run(const std::vector<std::string>& args) {
  const KeyArgs ka = parse(args, {"jobs"}, {"quiet"}, "run");
  campaign::RunOptions opts;
  for (const auto& [k, v] : ka.options) {
    if (k == "quiet") opts.progress = v == "false";
    if (k == "jobs") {
      std::size_t used = 0;
      try {
        opts.jobs = std::stoi(v, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used == 0 || used != v.size() || opts.jobs < 1)
        throw io::ConfigError(fmt::format("command line: --jobs '{}' is not allowed (allowed: "
                                          "integer >= 1)", v));
    }
  }
  campaign::run_campaign(ka.config_file, opts);
  return 0;
}

int status(const std::vector<std::string>& args) {
  campaign::print_status(parse(args, {}, {}, "status").config_file, std::cout);
  return 0;
}

int export_(const std::vector<std::string>& args) {
  const KeyArgs ka = parse(args, {"format", "output"}, {}, "export");
  std::string format, output;
  for (const auto& [k, v] : ka.options) (k == "format" ? format : output) = v;
  if (format.empty()) throw io::ConfigError("command line: 'campaign export' needs --format csv|json");
  if (output.empty()) {
    campaign::export_trials(ka.config_file, format, std::cout);
    return 0;
  }
  std::ofstream out(output);
  if (!out) throw io::ConfigError(fmt::format("-o: cannot write '{}'", output));
  campaign::export_trials(ka.config_file, format, out);
  return 0;
}

// The compact text form of a store (campaign/store_dump.hpp).
int dump(const std::vector<std::string>& args) {
  const KeyArgs ka = parse(args, {"output"}, {}, "dump");
  std::string output;
  for (const auto& [k, v] : ka.options) output = v;
  if (output.empty()) throw io::ConfigError("command line: 'campaign dump' needs -o FILE.jsonl.gz");
  const long n = campaign::dump_store(ka.config_file, output);
  std::cerr << fmt::format("campaign dump: {} trials written to {}\n", n, output);
  return 0;
}

// Rebuilds (or extends) a store from dumps; `campaign run` then prepares missing packings.
int import(const std::vector<std::string>& args) {
  if (args.size() < 2)
    throw io::ConfigError(fmt::format("command line: 'campaign import' needs a database and at "
                                      "least one dump\n{}", kUsage));
  const std::vector<std::string> inputs(args.begin() + 1, args.end());
  for (const auto& a : args)
    if (a.rfind("--", 0) == 0)
      throw io::ConfigError(fmt::format("command line: 'campaign import' has no option '{}'", a));
  const auto s = campaign::import_dumps(args[0], inputs);
  std::cerr << fmt::format("campaign import: {} trials read, {} added, {} already stored (same "
                           "results){}\n",
                           s.read, s.added, s.same, s.created ? "; database created" : "");
  return 0;
}

int campaign_command(const std::vector<std::string>& args) {
  if (args.empty() || args[0] == "--help" || args[0] == "help") {
    std::cout << kUsage;
    return args.empty() ? 2 : 0;
  }
  const std::vector<std::string> rest(args.begin() + 1, args.end());
  if (args[0] == "run") return run(rest);
  if (args[0] == "status") return status(rest);
  if (args[0] == "export") return export_(rest);
  if (args[0] == "dump") return dump(rest);
  if (args[0] == "import") return import(rest);
  if (args[0] == "estimate") return estimate_command(rest);
  throw io::ConfigError(fmt::format(
      "unknown campaign command '{}' (did you mean '{}'?)", args[0],
      io::closest(args[0], {"run", "status", "export", "dump", "import", "estimate"})));
}

const RegisterCommand reg("campaign", "run|status|export|dump|import|estimate ...  a grid of trials in one database",
                          campaign_command);

}  // namespace
}  // namespace ys::cli
