// yieldscale trial [config.toml] [--key value ...]: one trial, JSON result on stdout,
// progress on stderr (its --help: cli/help_text.cpp).
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>

#include <fmt/format.h>

#include "yieldscale/cli/command_registry.hpp"
#include "yieldscale/cli/commands.hpp"
#include "yieldscale/io/atomic_file.hpp"
#include "yieldscale/io/key_table.hpp"
#include "yieldscale/protocol/trial.hpp"
#include "yieldscale/snapshot/extxyz.hpp"
#include "yieldscale/snapshot/trial_files.hpp"

namespace ys::cli {
namespace {

int trial_command(const std::vector<std::string>& args) {
  const KeyArgs ka = parse_key_args(
      args, {"output", "snapshot-dir", "snapshot-every", "from-snapshot", "thermo", "thermo-every"},
      {"quiet"});
  bool quiet = false;
  std::string output, from_snapshot;
  protocol::TrialOptions opt;
  auto steps = [](const std::string& k, const std::string& v, long min) {
    long n = -1;
    std::size_t used = 0;
    try {
      n = std::stol(v, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != v.size() || n < min)
      throw io::ConfigError(
          fmt::format("command line: option '--{}' = '{}' is not allowed "
                      "(allowed: integer >= {}, steps between {})",
                      k, v, min, k == "thermo-every" ? "rows" : "snapshots"));
    return n;
  };
  for (const auto& [k, v] : ka.options) {
    if (k == "quiet") quiet = v != "false";
    if (k == "output") output = v;
    if (k == "snapshot-dir") {
      opt.snapshot_dir = v;
      opt.snapshot_writer = &io::snapshot_files();
    }
    if (k == "from-snapshot") from_snapshot = v;
    if (k == "snapshot-every") opt.snapshot_every = steps(k, v, 0);
    if (k == "thermo") opt.thermo_path = v;
    if (k == "thermo-every") opt.thermo_every = steps(k, v, 1);
  }
  if (opt.snapshot_every > 0 && opt.snapshot_dir.empty())
    throw io::ConfigError("command line: '--snapshot-every' needs '--snapshot-dir DIR'");
  // A snapshot fixes dim and L unless the configuration sets them (then they must agree).
  Params p;
  std::optional<protocol::Packing> snapshot;
  if (!from_snapshot.empty()) {
    snapshot = io::read_snapshot(from_snapshot);
    p.dim = snapshot->dim;
    p.L = snapshot->L;
  }
  if (!ka.config_file.empty()) p = io::load_params_file(ka.config_file, p);
  for (const auto& [k, v] : ka.keys) io::set_param_text(p, k, v, "command line");
  io::validate(p, ka.config_file.empty() ? "command line" : ka.config_file);

  // Checked before the trial runs: a bad output path fails now, not after hours of work.
  if (!output.empty()) {
    io::refuse_output_onto_input(output, {ka.config_file, from_snapshot}, "--output");
    io::check_output_file(output, "--output");
  }
  if (!opt.snapshot_dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(opt.snapshot_dir, ec);
    if (ec) throw io::ConfigError("--snapshot-dir: cannot create '" + opt.snapshot_dir + "'");
  }
  if (!quiet)
    opt.progress = [](const std::string& stage, double t, double strain, double fg, double fp) {
      std::fprintf(stderr, "\r[%s] t = %.4g  gamma = %.4g  residual grain %.2e plate %.2e   ",
                   stage.c_str(), t, strain, fg, fp);
      std::fflush(stderr);
    };
  protocol::TrialResult r;
  if (snapshot) {
    const protocol::Packing& k = *snapshot;
    if (k.dim != p.dim || k.L != p.L)
      throw io::ConfigError(
          fmt::format("{}: the snapshot is dim {} L {} but the parameters say dim "
                      "{} L {} (give --dim {} --L {})",
                      from_snapshot, k.dim, k.L, p.dim, p.L, k.dim, k.L));
    r = protocol::shear(p, k, opt);
  } else {
    r = protocol::run_trial(p, opt);
  }
  if (!quiet) std::fprintf(stderr, "\r%-90s\r", "");
  const std::string text = protocol::to_json(r).dump(2);
  if (!output.empty()) {
    io::AtomicFile out(output);
    out.stream() << text << "\n";
    out.commit();
  } else {
    std::cout << text << std::endl;
  }
  return r.outcome == protocol::Outcome::failed ? 1 : 0;
}

const RegisterCommand reg("trial",
                          "[config.toml] [--key value ...]  one trial, JSON result on stdout",
                          trial_command);

}  // namespace
}  // namespace ys::cli
