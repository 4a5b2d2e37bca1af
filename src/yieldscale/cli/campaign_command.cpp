// yieldscale campaign run|status|export: grids of trials in one SQLite database
// (campaign/run_campaign.hpp, docs/campaigns.md).
#include <algorithm>
#include <iostream>
#include <optional>
#include <thread>

#include <fmt/format.h>

#include "yieldscale/campaign/run_campaign.hpp"
#include "yieldscale/campaign/status_export.hpp"
#include "yieldscale/campaign/store_dump.hpp"
#include "yieldscale/cli/command_registry.hpp"
#include "yieldscale/cli/commands.hpp"
#include "yieldscale/cli/help_text.hpp"
#include "yieldscale/io/atomic_file.hpp"
#include "yieldscale/io/key_table.hpp"
#include "yieldscale/io/suggest.hpp"

namespace ys::cli {

int parse_jobs(const std::string& v) {
  constexpr long long kMaxJobs = 4096;
  const std::string allowed =
      fmt::format("allowed: integer, 1 <= jobs <= {}; this machine has {} cores", kMaxJobs,
                  std::max(1u, std::thread::hardware_concurrency()));
  std::size_t used = 0;
  long long jobs = 0;
  try {
    jobs = std::stoll(v, &used);
  } catch (const std::out_of_range&) {
    throw io::ConfigError(
        fmt::format("command line: --jobs '{}' is far too many threads "
                    "(beyond the 64-bit integer range; {})",
                    v, allowed));
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != v.size())
    throw io::ConfigError(
        fmt::format("command line: --jobs '{}' is not an integer ({})", v, allowed));
  if (jobs > kMaxJobs)
    throw io::ConfigError(
        fmt::format("command line: --jobs {} is too many threads ({})", v, allowed));
  if (jobs < 1)
    throw io::ConfigError(fmt::format("command line: --jobs {} is not allowed ({})", v, allowed));
  return static_cast<int>(jobs);
}

namespace {

// Options only: the campaign keys live in the campaign file, never on the command line.
KeyArgs parse(const std::vector<std::string>& args, const std::vector<std::string>& flags,
              const std::vector<std::string>& bools, const std::string& what) {
  std::vector<std::string> a;
  for (const auto& s : args) a.push_back(s == "-o" ? "--output" : s);
  KeyArgs ka = parse_key_args(a, flags, bools);
  if (!ka.keys.empty())
    throw io::ConfigError(
        fmt::format("command line: '--{}' is a key of the campaign file, not an "
                    "option of 'campaign {}'",
                    ka.keys.front().first, what));
  if (ka.config_file.empty())
    throw io::ConfigError(fmt::format("command line: 'campaign {}' needs a file\n{}", what,
                                      usage_text(*find_command_help("campaign"))));
  return ka;
}

int run(const std::vector<std::string>& args) {
  const KeyArgs ka = parse(args, {"jobs"}, {"quiet"}, "run");
  campaign::RunOptions opts;
  opts.exit_on_interrupt = true;  // Ctrl-C: what is stored, how to resume, exit 130
  for (const auto& [k, v] : ka.options) {
    if (k == "quiet") opts.progress = v == "false";
    if (k == "jobs") opts.jobs = parse_jobs(v);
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
  std::string format = "csv", output;  // CSV unless asked (issue 36: what users expect)
  for (const auto& [k, v] : ka.options) (k == "format" ? format : output) = v;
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

// The compact text form of a store (campaign/store_dump.hpp).
int dump(const std::vector<std::string>& args) {
  const KeyArgs ka = parse(args, {"output", "size"}, {}, "dump");
  std::string output;
  std::optional<int> size;
  for (const auto& [k, v] : ka.options) {
    if (k == "output") output = v;
    if (k == "size") {
      std::size_t used = 0;
      long long L = 0;
      try {
        L = std::stoll(v, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != v.size() || L < 2 || L > 1000000)
        throw io::ConfigError(fmt::format(
            "command line: --size '{}' is not allowed (allowed: integer, 2 <= L <= 1000000)", v));
      size = static_cast<int>(L);
    }
  }
  if (output.empty()) throw io::ConfigError("command line: 'campaign dump' needs -o FILE.jsonl.gz");
  const long n = campaign::dump_store(ka.config_file, output, size);
  std::cerr << fmt::format("campaign dump: {} trials{} written to {}\n", n,
                           size ? fmt::format(" of L = {}", *size) : "", output);
  return 0;
}

// Rebuilds (or extends) a store from dumps; `campaign run` then prepares missing packings.
int import(const std::vector<std::string>& args) {
  if (args.size() < 2)
    throw io::ConfigError(
        fmt::format("command line: 'campaign import' needs a database and at "
                    "least one dump\n{}",
                    usage_text(*find_command_help("campaign"))));
  const std::vector<std::string> inputs(args.begin() + 1, args.end());
  for (const auto& a : args)
    if (a.rfind("--", 0) == 0)
      throw io::ConfigError(fmt::format("command line: 'campaign import' has no option '{}'", a));
  const auto s = campaign::import_dumps(args[0], inputs);
  std::cerr << fmt::format(
      "campaign import: {} trials read, {} added, {} already stored (same "
      "results){}\n",
      s.read, s.added, s.same, s.created ? "; database created" : "");
  return 0;
}

const std::vector<std::string> kSubcommands{"run",    "status",   "export", "dump",
                                            "import", "estimate", "plan"};

int campaign_command(const std::vector<std::string>& args) {
  if (args.empty() || args[0] == "help") {  // --help anywhere: main.cpp (cli/help_text.cpp)
    std::cout << usage_text(*find_command_help("campaign"));
    return args.empty() ? 2 : 0;
  }
  const std::vector<std::string> rest(args.begin() + 1, args.end());
  if (args[0] == "run") return run(rest);
  if (args[0] == "status") return status(rest);
  if (args[0] == "export") return export_(rest);
  if (args[0] == "dump") return dump(rest);
  if (args[0] == "import") return import(rest);
  if (args[0] == "estimate") return estimate_command(rest);
  if (args[0] == "plan") return plan_command(rest);
  throw io::ConfigError(fmt::format("unknown campaign command '{}' (did you mean '{}'?)", args[0],
                                    io::closest(args[0], kSubcommands)));
}

const RegisterCommand reg(
    "campaign", "run|status|export|dump|import|estimate|plan ...  a grid of trials in one database",
    campaign_command, kSubcommands);

}  // namespace
}  // namespace ys::cli
