// `yieldscale campaign run`: open (or create) the campaign's database, check that the physics is
// the stored one, plan the missing trials and run them with threads, or with MPI ranks when the
// process was started by an MPI launcher (mpirun, srun) with more than one rank.
#pragma once
#include <memory>
#include <string>

#include "yieldscale/campaign/campaign_spec.hpp"
#include "yieldscale/campaign/store.hpp"

namespace ys::campaign {

struct RunOptions {
  int jobs = 0;          // threads; <= 0: all cores. MPI: one trial per worker rank.
  bool progress = true;  // the progress line on stderr
  // SIGINT / SIGTERM end the process with what is stored and how to resume, exit 130 / 143
  // (campaign/interrupt.hpp). The command line sets it; a host process (the Python module, tests)
  // keeps its own signal handling.
  bool exit_on_interrupt = false;
};

struct RunSummary {
  long total = 0;                 // trials of the grid
  long stored_before = 0;         // of them already in the database
  long ran = 0;                   // trials run now
  long prepared = 0, reused = 0;  // packings prepared now / read back from the database
  double wall_s = 0.0;
  double store_s = 0.0;       // time spent in database writes
  long checkpoints = 0;       // checkpoints written
  long resumed = 0;           // stages continued from a stored checkpoint
  double checkpoint_s = 0.0;  // time spent writing checkpoints
};

// Throws io::ConfigError (nothing written) for a bad campaign file, a database that is not a
// campaign of schema 1, or changed physics (naming the key, the stored and the new value).
RunSummary run_campaign(const std::string& campaign_file, const RunOptions& opts);

// The database of a run: created if absent; else checked read-only first, then opened for writing.
std::unique_ptr<Store> open_for_run(const CampaignSpec& spec);

// The progress line's time left weighted by the cost model fitted to the store's trials.
class ProgressMeter;
void set_predicted_cost(ProgressMeter& progress, const CampaignSpec& spec, const Store& store);

// "campaign: ran 12 trials (3 packings prepared, 1 reused) in 4.2 s, ..." (stderr, then returned).
std::string summary_line(const RunSummary& s);

}  // namespace ys::campaign
