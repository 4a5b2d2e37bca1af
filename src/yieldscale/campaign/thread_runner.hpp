// Runs the tasks of a work plan on a pool of std::threads, one trial per thread at a time.
// The store and the progress meter are shared under one mutex, so every database write is one
// serialised transaction; the simulation itself runs outside the lock.
#pragma once
#include <vector>

#include "yieldscale/campaign/campaign_spec.hpp"
#include "yieldscale/campaign/progress.hpp"
#include "yieldscale/campaign/store.hpp"
#include "yieldscale/campaign/work_plan.hpp"

namespace ys::campaign {

struct PoolCounts {
  long prepared = 0;     // packings prepared in this run
  long reused = 0;       // packings read back from the database
  long checkpoints = 0;  // checkpoints written
  long resumed = 0;      // stages continued from a stored checkpoint
};

// jobs <= 0: all cores. The first exception of any worker stops the pool and is rethrown.
// Running stages are checkpointed to the store every spec.checkpoint_every_s.
PoolCounts run_threads(const CampaignSpec& spec, Store& store, const WorkPlan& plan, int jobs,
                       ProgressMeter& progress);

}  // namespace ys::campaign
