// yieldscale campaign run|status|export: grids of trials in one SQLite database
// (campaign/run_campaign.hpp, docs/campaigns.md).
#include <algorithm>
#include <iostream>
#include <thread>

#include <fmt/format.h>

#include "yieldscale/campaign/report.hpp"
#include "yieldscale/campaign/run_campaign.hpp"
#include "yieldscale/cli/command_registry.hpp"
#include "yieldscale/cli/commands.hpp"
#include "yieldscale/io/atomic_file.hpp"
#include "yieldscale/io/key_table.hpp"
#include "yieldscale/io/suggest.hpp"

namespace ys::cli {
namespace {

constexpr const char* kUsage =
    "usage: yieldscale campaign run campaign.toml [--jobs N] [--quiet]\n"
    "       yieldscale campaign status campaign.toml|file.db\n"
    "       yieldscale campaign export file.db --format csv|json [-o FILE]\n"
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
      constexpr long long kMaxJobs = 4096;
      const std::string allowed =
          fmt::format("allowed: integer, 1 <= jobs <= {}; this machine has {} cores", kMaxJobs,
                      std::max(1u, std::thread::hardware_concurrency()));
      std::size_t used = 0;
      long long jobs = 0;
      try {
        jobs = std::stoll(v, &used);
      } catch (const std::out_of_range&) {
        throw io::ConfigError(fmt::format("command line: --jobs '{}' is far too many threads "
                                          "(beyond the 64-bit integer range; {})", v, allowed));
      } catch (const std::exception&) {
        used = 0;
      }
      if (used == 0 || used != v.size())
        throw io::ConfigError(fmt::format("command line: --jobs '{}' is not an integer ({})", v, allowed));
      if (jobs > kMaxJobs)
        throw io::ConfigError(fmt::format("command line: --jobs {} is too many threads ({})", v, allowed));
      if (jobs < 1)
        throw io::ConfigError(fmt::format("command line: --jobs {} is not allowed ({})", v, allowed));
      opts.jobs = static_cast<int>(jobs);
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
  // The database and any existing output stay as they are until the export is complete.
  io::refuse_output_onto_input(output, {ka.config_file}, "-o");
  io::check_output_file(output, "-o");
  io::AtomicFile out(output);
  campaign::export_trials(ka.config_file, format, out.stream());
  out.commit();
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
  throw io::ConfigError(fmt::format("unknown campaign command '{}' (did you mean '{}'?)", args[0],
                                    io::closest(args[0], {"run", "status", "export"})));
}

const RegisterCommand reg("campaign", "run|status|export ...  a grid of trials in one database",
                          campaign_command);

}  // namespace
}  // namespace ys::cli
