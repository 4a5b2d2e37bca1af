// The MPI runner (built only with MPI: YS_HAVE_MPI). Rank 0 owns the database and hands out
// packing tasks on request (dynamic balance); worker ranks run one trial at a time and send back
// packings (exact bytes) and results (to_json text, whose doubles round-trip exactly). The rows
// are therefore identical to a single-process run. With one rank it is the thread runner.
#pragma once
#include "yieldscale/campaign/campaign_spec.hpp"
#include "yieldscale/campaign/run_campaign.hpp"

namespace ys::campaign {

// True when an MPI launcher started this process (OpenMPI, MPICH/Hydra, Slurm PMI/PMIx). A plain
// `yieldscale campaign run` never initialises MPI.
bool mpi_launched();

RunSummary run_mpi(const CampaignSpec& spec, const RunOptions& opts);

}  // namespace ys::campaign
