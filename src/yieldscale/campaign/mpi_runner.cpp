#include "yieldscale/campaign/mpi_runner.hpp"

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <thread>

#include <mpi.h>

#include "yieldscale/campaign/packing_blob.hpp"
#include "yieldscale/campaign/progress.hpp"
#include "yieldscale/campaign/run_campaign.hpp"
#include "yieldscale/campaign/thread_runner.hpp"
#include "yieldscale/campaign/work_plan.hpp"
#include "yieldscale/io/key_table.hpp"

namespace ys::campaign {
namespace {

enum Tag : int { kReady = 1, kTask, kStop, kPacking, kResult, kCheckpoint };
using Bytes = std::vector<std::uint8_t>;

// A message: u32 length of a JSON header, the header text, then an optional blob.
Bytes pack(const nlohmann::json& header, const Bytes& blob = {}) {
  const std::string h = header.dump();
  const auto n = static_cast<std::uint32_t>(h.size());
  Bytes out(4 + h.size());
  std::memcpy(out.data(), &n, 4);
  std::memcpy(out.data() + 4, h.data(), h.size());
  out.insert(out.end(), blob.begin(), blob.end());
  return out;
}

std::pair<nlohmann::json, Bytes> unpack(const Bytes& m) {
  std::uint32_t n = 0;
  std::memcpy(&n, m.data(), 4);
  return {nlohmann::json::parse(m.begin() + 4, m.begin() + 4 + n),
          Bytes(m.begin() + 4 + n, m.end())};
}

void send(const Bytes& m, int dest, int tag) {
  MPI_Send(m.data(), static_cast<int>(m.size()), MPI_BYTE, dest, tag, MPI_COMM_WORLD);
}

// Polls with a 1 ms sleep instead of MPI_Probe: OpenMPI's blocking calls spin, and rank 0 (which
// only coordinates) would take a whole core from the workers. Trials take far longer than 1 ms.
Bytes recv(int& source, int& tag) {
  MPI_Status st;
  for (int ready = 0;;) {
    MPI_Iprobe(source, tag, MPI_COMM_WORLD, &ready, &st);
    if (ready) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  int n = 0;
  MPI_Get_count(&st, MPI_BYTE, &n);
  Bytes m(static_cast<std::size_t>(n));
  MPI_Recv(m.data(), n, MPI_BYTE, st.MPI_SOURCE, st.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  source = st.MPI_SOURCE;
  tag = st.MPI_TAG;
  return m;
}

struct MpiSession {  // MPI_Finalize on every exit path, exceptions included
  MpiSession() { MPI_Init(nullptr, nullptr); }
  ~MpiSession() { MPI_Finalize(); }
};

// Checkpoints travel as header {L, sigma (null: the preparation), trial} + the blob; a task
// carries the stored ones of its stages after the packing blob ("packing_bytes", then
// "checkpoints": [{sigma, bytes}]).
nlohmann::json sigma_json(double sigma) {
  return std::isnan(sigma) ? nlohmann::json() : nlohmann::json(sigma);
}
double sigma_of(const nlohmann::json& j) { return j.is_null() ? std::nan("") : j.get<double>(); }

void worker(const CampaignSpec& spec) {
  std::vector<std::pair<double, protocol::Checkpoint>> resumable;  // of the current task
  const TaskSinks sinks{
      [](int L, int trial, const Bytes& blob, const nlohmann::json& prep) {
        send(pack({{"L", L}, {"trial", trial}, {"prep", prep}}, blob), 0, kPacking);
      },
      // A result travels as its JSON (the wire is text), and rank 0 stores that text.
      [](const protocol::TrialResult& result) {
        send(pack(protocol::to_json(result)), 0, kResult);
      },
      [](int L, double sigma, int trial, const protocol::Checkpoint& c) {
        send(pack({{"L", L}, {"sigma", sigma_json(sigma)}, {"trial", trial}},
                  protocol::encode_checkpoint(c)),
             0, kCheckpoint);
      },
      [&resumable](int, double sigma, int) -> std::optional<protocol::Checkpoint> {
        for (const auto& [s, c] : resumable)
          if ((std::isnan(s) && std::isnan(sigma)) || s == sigma) return c;
        return std::nullopt;
      },
      spec.checkpoint_every_s};
  for (;;) {
    send({}, 0, kReady);
    int source = 0, tag = MPI_ANY_TAG;
    const Bytes m = recv(source, tag);
    if (tag == kStop) return;
    const auto [h, blob] = unpack(m);
    const std::size_t packing_bytes = h.value("packing_bytes", blob.size());
    const PackingTask task{h.at("L").get<int>(), h.at("trial").get<int>(),
                           h.at("sigmas").get<std::vector<double>>(), packing_bytes > 0};
    resumable.clear();
    std::size_t at = packing_bytes;
    for (const auto& c : h.value("checkpoints", nlohmann::json::array())) {
      const auto n = c.at("bytes").get<std::size_t>();
      resumable.emplace_back(
          sigma_of(c.at("sigma")),
          protocol::decode_checkpoint(Bytes(blob.begin() + static_cast<std::ptrdiff_t>(at),
                                            blob.begin() + static_cast<std::ptrdiff_t>(at + n))));
      at += n;
    }
    std::optional<protocol::Packing> stored;
    if (task.stored)
      stored = decode_packing(
          Bytes(blob.begin(), blob.begin() + static_cast<std::ptrdiff_t>(packing_bytes)),
          h.at("prep"));
    execute_task(spec, task, stored ? &*stored : nullptr, sinks);
  }
}

RunSummary coordinator(Store& store, const WorkPlan& plan, int n_workers, RunSummary s,
                       ProgressMeter& progress) {
  std::size_t next = 0;
  auto next_task = [&]() -> std::optional<PackingTask> {
    while (next < plan.slots())
      if (auto t = plan.task(next++)) return t;
    return std::nullopt;
  };
  for (int active = n_workers; active > 0;) {
    int source = MPI_ANY_SOURCE, tag = MPI_ANY_TAG;
    const Bytes m = recv(source, tag);
    if (tag == kPacking) {
      const auto [h, blob] = unpack(m);
      store.put_packing(h.at("L").get<int>(), h.at("trial").get<int>(), blob, h.at("prep"));
      ++s.prepared;
    } else if (tag == kResult) {
      const auto [result, none] = unpack(m);
      const TrialRow row = trial_row(result);
      store.put(row);
      progress.add(row.key.L, row.key.sigma, row.status);
    } else if (tag == kCheckpoint) {
      const auto [h, blob] = unpack(m);
      store.put_checkpoint(h.at("L").get<int>(), sigma_of(h.at("sigma")), h.at("trial").get<int>(),
                           protocol::decode_checkpoint(blob));
      ++s.checkpoints;
    } else if (auto task = next_task()) {  // kReady
      PackingTask& t = *task;
      nlohmann::json h{{"L", t.L}, {"trial", t.trial}, {"sigmas", t.sigmas}};
      Bytes blob;
      if (t.stored) {
        // A damaged packing reads as none (load_packing): the worker prepares it again.
        if (const auto k = store.load_packing(t.L, t.trial)) {
          blob = encode_packing(*k);
          h["prep"] = protocol::to_json(k->prep);
          ++s.reused;
        } else {
          t.stored = false;
        }
      }
      h["packing_bytes"] = blob.size();
      nlohmann::json cks = nlohmann::json::array();
      std::vector<double> stages;
      if (!t.stored) stages.push_back(std::nan(""));
      stages.insert(stages.end(), t.sigmas.begin(), t.sigmas.end());
      for (double sg : stages)
        if (const auto c = store.load_checkpoint(t.L, sg, t.trial)) {
          const Bytes b = protocol::encode_checkpoint(*c);
          cks.push_back({{"sigma", sigma_json(sg)}, {"bytes", b.size()}});
          blob.insert(blob.end(), b.begin(), b.end());
          ++s.resumed;
        }
      h["checkpoints"] = cks;
      send(pack(h, blob), source, kTask);
    } else {
      send({}, source, kStop);
      --active;
    }
  }
  return s;
}

}  // namespace

bool mpi_launched() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMI_RANK", "PMIX_RANK"})
    if (std::getenv(v)) return true;
  return false;
}

RunSummary run_mpi(const CampaignSpec& spec, const RunOptions& opts) {
  const MpiSession session;
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  const auto t0 = std::chrono::steady_clock::now();
  // Rank 0 checks the database; a refusal stops every rank (exit code 2 everywhere).
  std::unique_ptr<Store> store;
  std::string error;
  if (rank == 0) try {
      store = open_for_run(spec);
    } catch (const io::ConfigError& e) {
      error = e.what();
    }
  // The refusal's text goes to every rank, and every rank reports it: mpirun aborts the job at the
  // first non-zero exit and may drop the output of the others, rank 0's included.
  int length = static_cast<int>(error.size());
  MPI_Bcast(&length, 1, MPI_INT, 0, MPI_COMM_WORLD);
  if (length > 0) {
    error.resize(static_cast<std::size_t>(length));
    MPI_Bcast(error.data(), length, MPI_CHAR, 0, MPI_COMM_WORLD);
    throw io::ConfigError(rank == 0 ? error : "rank 0 refused the campaign: " + error);
  }
  RunSummary s;
  if (rank != 0) {
    try {
      worker(spec);
    } catch (const std::exception& e) {
      std::cerr << "error: rank " << rank << ": " << e.what() << "\n";
      MPI_Abort(MPI_COMM_WORLD, 1);
    }
    return s;
  }
  const WorkPlan plan(spec, store->done_trials(), store->stored_packings());
  s.total = spec.total_trials();
  s.stored_before = s.total - plan.pending();
  ProgressMeter progress(s.stored_before, s.total, opts.progress);
  set_predicted_cost(progress, spec, *store);
  try {
    if (size == 1) {
      const PoolCounts c = run_threads(spec, *store, plan, opts.jobs, progress);
      s.prepared = c.prepared;
      s.reused = c.reused;
      s.checkpoints = c.checkpoints;
      s.resumed = c.resumed;
    } else {
      s = coordinator(*store, plan, size - 1, s, progress);
    }
  } catch (const std::exception& e) {  // the workers would wait for rank 0 forever
    std::cerr << "error: rank 0: " << e.what() << "\n";
    MPI_Abort(MPI_COMM_WORLD, 1);
  }
  if (s.ran = progress.ran(); s.ran > 0) progress.finish();
  s.store_s = store->write_seconds();
  s.checkpoint_s = store->checkpoint_seconds();
  s.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cerr << summary_line(s) << "\n";
  return s;
}

}  // namespace ys::campaign
