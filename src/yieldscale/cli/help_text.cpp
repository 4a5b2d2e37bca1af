#include "yieldscale/cli/help_text.hpp"

#include <algorithm>
#include <variant>

#include <fmt/format.h>

#include "yieldscale/io/key_table.hpp"

namespace ys::cli {

const std::vector<CommandHelp>& command_help() {
  static const std::vector<CommandHelp> table = {
      {"trial",
       {"trial [config.toml] [--key value ...] [--output FILE] [--quiet]",
        "trial ... [--snapshot-dir DIR [--snapshot-every K]] [--thermo FILE [--thermo-every K]]",
        "trial --from-snapshot FILE [--allow-non-ms] [--key value ...]"},
       "Runs one trial (preparation to a mechanically stable packing under the load p, then the "
       "shear stage under Sigma = tau/p until it stops or is censored) and prints its result as "
       "JSON on stdout; progress goes to stderr (a line rewritten in place on a terminal, whole "
       "lines at most every 30 s otherwise; Ctrl-C or SIGTERM exits 130 or 143). Every "
       "configuration key can be given as --key "
       "value or --key=value (`yieldscale keys` lists them); a key given twice is refused.",
       {{"--output FILE", "write the JSON result to FILE instead of stdout"},
        {"--quiet", "no progress line on stderr"},
        {"--snapshot-dir DIR",
         "write the initial and final packings there (extended XYZ and LAMMPS data)"},
        {"--snapshot-every K",
         "with --snapshot-dir: also one frame every K shear steps, all in one multi-frame "
         "<stem>_trajectory.extxyz (each frame's comment line carries step, time, strain and the "
         "plate's position and velocity, as the --thermo row of that step)"},
        {"--thermo FILE",
         "write a CSV time series of the shear stage (step, time, strain, plate position and "
         "velocity, largest grain force, kinetic energy, contacts)"},
        {"--thermo-every K", "steps between thermo rows (default 100)"},
        {"--from-snapshot FILE",
         "start the shear stage from a stored MS packing (extended XYZ); a file that is not MS "
         "(a trajectory frame, a censored final state) is refused"},
        {"--allow-non-ms", "with --from-snapshot: shear a state that is not MS anyway"},
        {"--help", "print this help"}}},
      {"campaign",
       {"campaign run campaign.toml [--jobs N] [--quiet]", "campaign status campaign.toml|file.db",
        "campaign export file.db [--format csv|json] [-o FILE]",
        "campaign dump file.db -o FILE.jsonl.gz [--size L]",
        "campaign import file.db DUMP [DUMP ...]",
        "campaign estimate campaign.toml [--jobs N] [--from DB_OR_DUMP ...]",
        "campaign plan campaign.toml [more ...] --budget CPU_HOURS [--add-size L ...] "
        "[--write DIR]"},
       "Runs a grid of trials (sizes L x stresses Sigma x trials) into one SQLite database, "
       "resumable and exact under any number of threads; `status` counts what is done, `export` "
       "writes one row per trial, `dump` the compact text form of the store that `import` "
       "rebuilds (or merges into) a database from, `estimate` the predicted CPU time of the "
       "missing trials, `plan` the next chunk of a study (its campaign files analysed together) "
       "placed "
       "where it narrows Sigma_c and nu most per CPU-hour, beside the uniform chunk of the same "
       "budget (docs/campaigns.md). Ctrl-C or SIGTERM stops a run at once, saying how "
       "many trials are stored (exit 130 or 143); the same command resumes it.",
       {{"--jobs N", "run: threads (default: all cores)"},
        {"--quiet", "run: no progress lines"},
        {"--format csv|json",
         "export: the output format (default csv; json has the same flat columns)"},
        {"-o, --output FILE",
         "export: write to FILE instead of stdout; dump: the file (.gz: gzip)"},
        {"--size L", "dump: only the trials of size L (one file per size)"},
        {"--from DB_OR_DUMP", "estimate: stored trials to calibrate the cost model with"},
        {"--budget CPU_HOURS", "plan: the CPU time the next chunk may take"},
        {"--add-size L", "plan: a size not run yet that the plan may add (repeatable)"},
        {"--step N, --first N",
         "plan: trials per point added at a time (default 10), and a new size's first (20)"},
        {"--max-growth F",
         "plan: a campaign's trials grow at most F-fold in one plan (default 2; 0: no limit)"},
        {"--write DIR", "plan: write the campaign files that run the plan"},
        {"--help", "print this help"}}},
      {"analyze",
       {"analyze campaign.db|dump.jsonl.gz [more ...] [-o DIR] [--estimator "
        "mean_mle|mean|rmean_km] "
        "[--bootstrap N]"},
       "Ensemble statistics (with censoring) and finite-size-scaling fits of a campaign database, "
       "written to DIR (default: the database name + _analysis): analysis.json, points.csv, "
       "fss_scan.csv (docs/analysis-json.md). Several databases are analysed as one study when "
       "they differ only in the seed (or in the keys --allow-mixed names) and no (L, Sigma) "
       "point is in two of them. A dump (`campaign dump`, .jsonl.gz) is read as the database it "
       "was dumped from.",
       {{"-o, --output DIR", "where to write"},
        {"--estimator E", "mean_mle (default), mean or rmean_km"},
        {"--bootstrap N", "bootstrap resamples of the fits (0..100000)"},
        {"--covariance C",
         "paired (default): the fits use the correlation of the points of one size, which are "
         "sheared from the same packings; diagonal: every point independent; paired:SCALE "
         "(0..1): the correlations times SCALE, a robustness check"},
        {"--allow-mixed K",
         "stores of one study may differ in the keys K (comma-separated, "
         "e.g. dt_frac; one protocol per analysis otherwise); recorded in "
         "analysis.json mixed_keys"},
        {"--help", "print this help"}}},
      {"report",
       {"report campaign.db|dump.jsonl.gz [more ...] [-o DIR] [--estimator E] [--bootstrap N] "
        "[--covariance C]"},
       "The analysis plus the paper's figures and a self-contained HTML page, DIR/index.html "
       "(matplotlib; default DIR: the database name + _report).",
       {{"-o, --output DIR", "where to write"},
        {"--estimator E", "as for analyze"},
        {"--bootstrap N", "as for analyze"},
        {"--covariance C", "as for analyze"},
        {"--allow-mixed K", "as for analyze"},
        {"--help", "print this help"}}},
      {"demo",
       {"demo [-o DIR] [--jobs N] [--print-config]"},
       "Runs the embedded default 2D campaign, analyses it and writes the report into DIR "
       "(default yieldscale-demo); rerunning resumes.",
       {{"-o, --output DIR", "where to write"},
        {"--jobs N", "threads"},
        {"--print-config", "print the embedded campaign file and exit"},
        {"--help", "print this help"}}},
      {"keys",
       {"keys"},
       "Prints the configuration reference: every key with its type, default, meaning and "
       "allowed values (the same table checks campaign files and --key options).",
       {}},
      {"version", {"version"}, "Prints the version (git describe of the build).", {}},
      {"help",
       {"help [command]", "help --man"},
       "Prints the list of commands, the help of one command, or (--man) this text as a man "
       "page in roff.",
       {}},
  };
  return table;
}

const CommandHelp* find_command_help(const std::string& name) {
  for (const auto& h : command_help())
    if (h.name == name) return &h;
  return nullptr;
}

namespace {
// Words of text in lines of at most width columns, each after indent (the first after first).
std::string wrap(const std::string& text, std::size_t width, const std::string& first,
                 const std::string& indent) {
  std::string out = first;
  std::size_t col = first.size();
  bool line_empty = true;
  std::size_t i = 0;
  while (i < text.size()) {
    const std::size_t e = std::min(text.find(' ', i), text.size());
    const std::string w = text.substr(i, e - i);
    i = e + 1;
    if (w.empty()) continue;
    if (!line_empty && col + 1 + w.size() > width) {
      out += '\n';
      out += indent;
      col = indent.size();
      line_empty = true;
    }
    if (!line_empty) {
      out += ' ';
      ++col;
    }
    out += w;
    col += w.size();
    line_empty = false;
  }
  return out + "\n";
}
}  // namespace

std::string usage_text(const CommandHelp& h) {
  std::string s;
  for (std::size_t i = 0; i < h.synopsis.size(); ++i)
    s += fmt::format("{}yieldscale {}\n", i == 0 ? "usage: " : "       ", h.synopsis[i]);
  s += '\n';
  s += wrap(h.description, 78, "", "");
  if (!h.options.empty()) {
    s += "\noptions:\n";
    for (const auto& [opt, what] : h.options)
      s += wrap(what, 78, fmt::format("  {:<22} ", opt), std::string(25, ' '));
  }
  return s;
}

namespace {
// roff: a leading dot or quote would start a request; backslashes and hyphens are escaped.
std::string roff(const std::string& t) {
  std::string o;
  for (char c : t) {
    if (c == '\\') o += "\\e";
    else if (c == '-') o += "\\-";
    else o += c;
  }
  if (!o.empty() && (o[0] == '.' || o[0] == '\'')) o = "\\&" + o;
  return o;
}
}  // namespace

std::string man_page() {
  std::string s =
      ".TH YIELDSCALE 1 \"\" \"yieldscale\" \"User Commands\"\n"
      ".SH NAME\nyieldscale \\- the yielding transition of granular media: trials, campaigns, "
      "analysis and report\n"
      ".SH SYNOPSIS\n.B yieldscale\n.I command\n[\\fIargs\\fR]\n"
      ".SH DESCRIPTION\nyieldscale runs the stress\\-controlled simple\\-shear protocol of Clark "
      "et al., Phys. Rev. E 97, 062901 (2018) as independent trials, stores ensembles of them in "
      "SQLite campaigns and turns them into the paper's statistics, scaling fits and figures. "
      "Units: p = D_small = m_small = 1. Exit status 0 on success, 1 on a runtime failure, 2 on "
      "bad input.\n"
      ".SH COMMANDS\n";
  for (const auto& h : command_help()) {
    s += ".SS " + h.name + "\n";
    for (const auto& line : h.synopsis) s += ".B yieldscale " + roff(line) + "\n.br\n";
    s += ".PP\n" + roff(h.description) + "\n";
    for (const auto& [opt, what] : h.options)
      s += ".TP\n.B " + roff(opt) + "\n" + roff(what) + "\n";
  }
  s += ".SH CONFIGURATION KEYS\nGiven in a TOML file or as \\fB\\-\\-key value\\fR; "
       "`yieldscale keys` prints the same table.\n";
  const Params def;
  for (const auto& k : io::param_keys()) {
    std::string d;
    std::visit([&](const auto& x) { d = fmt::format("{}", x); }, k.get(def));
    s += ".TP\n.B " + roff(k.name) + "\n" +
         roff(fmt::format("{} (default {}): {} (allowed: {})", k.type, d, k.doc, k.allowed)) + "\n";
  }
  s += ".SH SEE ALSO\nlmp(1); the documentation under docs/ in the source tree.\n";
  return s;
}

}  // namespace ys::cli
