// yieldscale report campaign.db|dump.jsonl.gz [more ...]|data.csv -o DIR: analysis plus the figures of docs/protocol.md and a
// self-contained HTML page (DIR/index.html), drawn by plots/make_report.py with matplotlib.
#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "yieldscale/cli/analysis_steps.hpp"
#include "yieldscale/cli/command_registry.hpp"
#include "yieldscale/io/key_table.hpp"
#include "yieldscale/version.hpp"

namespace ys::cli {

namespace {
std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}
}  // namespace

int run_report(const std::string& analysis_dir, const std::string& report_dir) {
  const char* env = std::getenv("YS_PLOTS_DIR");
  const std::string plots = env ? env : YS_PLOTS_DIR;
  const std::string script = plots + "/make_report.py";
  if (!std::filesystem::exists(script))
    throw io::ConfigError("report: cannot find " + script +
                          " (set YS_PLOTS_DIR to the plots/ folder)");
  const std::string python =
      std::filesystem::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
  const std::string cmd =
      python + " " + quote(script) + " " + quote(analysis_dir) + " -o " + quote(report_dir);
  const int rc = std::system(cmd.c_str());
  return rc == 0 ? 0 : 1;
}

namespace {

int report_command(const std::vector<std::string>& args) {
  const std::string usage =
      "yieldscale report campaign.db|dump.jsonl.gz [more ...]|data.csv -o DIR [--estimator E] "
      "[--bootstrap N] [--covariance paired|diagonal] [--allow-mixed KEY[,KEY]]";
  const auto [inputs, opts] = parse_db_args(args, usage);
  const std::string out = option_or(opts, "output", input_stem(inputs[0]) + "_report");
  const std::string ana = out + "/analysis";
  for (const auto& db : inputs) refuse_outputs_onto_db(db, out);
  run_analysis(inputs, ana, analysis_options(opts));
  std::cerr << "analysis written to " << ana << "/analysis.json\n";
  const int rc = run_report(ana, out);
  if (rc == 0)
    std::cerr << "report written to " << out << "/index.html (figures in " << out << "/figures)\n";
  else std::cerr << "error: the report could not be completed (see the messages above)\n";
  return rc;
}

const RegisterCommand reg("report", "campaign.db -o DIR  analysis, figures and an HTML report",
                          report_command);

}  // namespace
}  // namespace ys::cli
