// yieldscale demo [-o DIR] [--jobs N] [--print-config]: the main job of the README. Runs the
// embedded default 2D campaign (1050 trials, about 10 minutes on 2 cores), analyses it and writes
// the report, printing where it is. Rerunning resumes: finished trials are not redone.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "yieldscale/campaign/run_campaign.hpp"
#include "yieldscale/cli/analysis_steps.hpp"
#include "yieldscale/cli/command_registry.hpp"
#include "yieldscale/cli/commands.hpp"
#include "yieldscale/io/atomic_file.hpp"
#include "yieldscale/io/key_table.hpp"

namespace ys::cli {
namespace {

// The default campaign: 2D simple shear around Sigma_c ~ 0.11 at the small sizes a laptop affords.
// gamma_max is lowered from the paper's 10 to keep the flowing (censored) trials above Sigma_c
// affordable; the censoring-aware estimator accounts for them. The Sigma values are spaced 0.01
// within X = |Sigma - 0.11|/0.11 <= 0.3 (issue #13): the earlier 0.06 .. 0.18 in steps of 0.02 put
// only 4 Sigma values (20 points) in the widest window, and no window of the scan was accepted.
// With the scan's fixed-point search this grid gives a headline with intervals (Sigma_c and nu;
// beta/nu is flagged as undetermined), docs/validation.md "The default campaign"; when a run
// gives none, the demo states why.
constexpr const char* kDefaultCampaign =
    R"(# yieldscale default campaign (embedded; `yieldscale demo --print-config`)
name = "default-2d"
dim = 2
L = [6, 8, 10, 12, 14]
sigma = [0.08, 0.09, 0.10, 0.11, 0.12, 0.13, 0.14]
trials = 30
seed = 1
gamma_max = 3.0
)";

int demo_command(const std::vector<std::string>& args) {
  std::string out = "yieldscale-demo";
  int jobs = 0;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--print-config") {
      std::cout << kDefaultCampaign;
      return 0;
    }
    if ((args[i] == "-o" || args[i] == "--output" || args[i] == "--jobs") && i + 1 < args.size()) {
      const bool is_jobs = args[i] == "--jobs";
      for (std::size_t j = 0; j < i; ++j)
        if ((args[j] == "--jobs") == is_jobs &&
            (args[j] == "-o" || args[j] == "--output" || args[j] == "--jobs"))
          throw io::ConfigError("demo: option '" + args[i] + "' given twice; give it once");
      if (args[i] == "--jobs") {
        jobs = parse_jobs(args[++i]);
      } else {
        out = args[++i];
      }
      continue;
    }
    throw io::ConfigError("demo: unknown or incomplete option '" + args[i] +
                          "' (usage: yieldscale demo [-o DIR] [--jobs N] [--print-config])");
  }
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  if (ec || !std::filesystem::is_directory(out))
    throw io::ConfigError("demo: cannot create the output directory '" + out + "'" +
                          (ec ? ": " + ec.message() : std::string(" (a file is in the way)")));
  const std::string toml = out + "/campaign.toml";
  {
    io::AtomicFile f(toml);
    f.stream() << kDefaultCampaign;
    f.commit();
  }
  std::cerr << "[1/3] campaign " << toml << " -> " << out << "/campaign.db\n";
  campaign::RunOptions ro;
  ro.exit_on_interrupt = true;  // Ctrl-C: what is stored, how to resume, exit 130
  ro.jobs = jobs;
  campaign::run_campaign(toml, ro);
  std::cerr << "[2/3] analysis -> " << out << "/report/analysis\n";
  run_analysis({out + "/campaign.db"}, out + "/report/analysis", analysis::AnalysisOptions{});
  std::cerr << "[3/3] report -> " << out << "/report/index.html\n";
  const int rc = run_report(out + "/report/analysis", out + "/report");
  // The result, stated: the headline estimate with its interval, or why there is none.
  std::ifstream aj(out + "/report/analysis/analysis.json");
  const nlohmann::json analysis = nlohmann::json::parse(aj);
  for (const auto& line : headline_sentences(analysis)) std::cerr << "result: " << line << '\n';
  if (rc == 0) std::cerr << "done: open " << out << "/report/index.html\n";
  return rc;
}

const RegisterCommand reg("demo",
                          "[-o DIR] [--jobs N]  the default 2D campaign, analysis and report",
                          demo_command);

}  // namespace
}  // namespace ys::cli
