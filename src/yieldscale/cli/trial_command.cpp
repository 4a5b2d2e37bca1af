// yieldscale trial [config.toml] [--key value ...]: one trial, JSON result on stdout,
// progress on stderr (its --help: cli/help_text.cpp).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>

#include <fmt/format.h>

#include "yieldscale/campaign/interrupt.hpp"
#include "yieldscale/campaign/progress.hpp"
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
      {"quiet", "allow-non-ms"});
  bool quiet = false, allow_non_ms = false;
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
    if (k == "allow-non-ms") allow_non_ms = v != "false";
    if (k == "output") output = v;
    if (k == "snapshot-dir") {
      opt.snapshot_dir = v;
      opt.snapshot_writer = &snapshot::snapshot_files();
    }
    if (k == "from-snapshot") from_snapshot = v;
    if (k == "snapshot-every") opt.snapshot_every = steps(k, v, 0);
    if (k == "thermo") opt.thermo_path = v;
    if (k == "thermo-every") opt.thermo_every = steps(k, v, 1);
  }
  if (opt.snapshot_every > 0 && opt.snapshot_dir.empty())
    throw io::ConfigError("command line: '--snapshot-every' needs '--snapshot-dir DIR'");
  if (allow_non_ms && from_snapshot.empty())
    throw io::ConfigError("command line: '--allow-non-ms' needs '--from-snapshot FILE'");
  // A snapshot fixes dim, L and the geometry unless the configuration sets them (then they must
  // agree).
  Params p;
  std::optional<protocol::Packing> snapshot;
  std::string snapshot_geometry;
  if (!from_snapshot.empty()) {
    nlohmann::json snap_params;
    snapshot = snapshot::read_snapshot(from_snapshot, &snap_params);
    p.dim = snapshot->dim;
    p.L = snapshot->L;
    if (snap_params.is_object() && snap_params.contains("geometry") &&
        snap_params["geometry"].is_string()) {
      snapshot_geometry = snap_params["geometry"].get<std::string>();
      io::set_param_text(p, "geometry", snapshot_geometry, from_snapshot);
    }
    // The shear stage starts from a mechanically stable packing; a trajectory frame or the final
    // state of a censored stage is not one, and sheared as a packing it would stop at once as
    // "censored". Refused unless asked for: then it is sheared from that state, velocities zero.
    if (snapshot->prep.outcome != protocol::Outcome::ms) {
      if (!allow_non_ms)
        throw io::ConfigError(fmt::format(
            "{}: not a mechanically stable packing ({}); --from-snapshot starts the shear "
            "stage from an MS packing: use the <stem>_initial.extxyz of a trial, or the "
            "<stem>_final.extxyz of one that ended MS; --allow-non-ms shears this state anyway "
            "(velocities set to zero)",
            from_snapshot, snapshot->prep.reason));
      snapshot->prep.reason =
          fmt::format("from a snapshot that is not MS ({}), --allow-non-ms", snapshot->prep.reason);
      snapshot->prep.outcome = protocol::Outcome::ms;
    }
  }
  if (!ka.config_file.empty()) p = io::load_params_file(ka.config_file, p);
  for (const auto& [k, v] : ka.keys) io::set_param_text(p, k, v, "command line");
  io::validate(p, ka.config_file.empty() ? "command line" : ka.config_file);
  if (!snapshot_geometry.empty() && p.geometry != snapshot_geometry)
    throw io::ConfigError(fmt::format(
        "{}: a packing of geometry '{}' cannot be sheared as geometry '{}' (its grains sit where "
        "that geometry's boundaries would be); drop the 'geometry' key or set it to '{}'",
        from_snapshot, snapshot_geometry, p.geometry, snapshot_geometry));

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
  // The progress line (campaign/progress.hpp: rewritten in place on a terminal, whole lines at
  // most every 30 s in a log).
  campaign::StatusLine status(!quiet);
  if (!quiet)
    opt.progress = [&status, gmax = p.gamma_max](const std::string& stage, double t, double strain,
                                                 double fg, double fp) {
      status.update(
          fmt::format("[{}] t = {:.4g}  gamma = {:.4g}  residual grain {:.2e} plate {:.2e}", stage,
                      t, strain, fg, fp),
          stage == "shear" && gmax > 0.0 ? std::min(1.0, std::abs(strain) / gmax) : -1.0);
    };
  // Ctrl-C or SIGTERM: nothing of the trial is stored until it ends; say so, exit 130 / 143.
  campaign::InterruptExit on_interrupt([&](const char* sig) {
    status.finish();
    std::string partial;
    if (!opt.thermo_path.empty()) partial += " " + opt.thermo_path;
    if (!opt.snapshot_dir.empty()) partial += " " + opt.snapshot_dir + "/";
    return fmt::format(
        "trial: interrupted by {}: no result written (a trial's result is written when it "
        "ends{}); rerun the same command to run it again",
        sig, partial.empty() ? "" : "; these hold the steps up to now:" + partial);
  });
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
  status.finish(true);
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
