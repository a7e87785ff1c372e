#pragma once
// Design jobs: created from a stored arena, queued, run a few at a time on worker threads,
// each with its own simulation thread pool. Every progress event is committed to the store
// before it is published, so the stored history is what subscribers were sent, in order.
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <filesystem>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "core/arena/arena.hpp"
#include "core/design/demonstration_cho.hpp"
#include "core/design/experiment.hpp"
#include "core/exec/evaluator.hpp"
#include "core/exec/run_cache.hpp"
#include "studio/server/api_error.hpp"
#include "studio/store/studio_store.hpp"

namespace sms::server {

struct DesignEnd;
struct JobSettings;
class JobObserver;

struct JobOptions {
  int concurrent = 1;        // jobs running at once
  int threads_per_job = 0;   // simulation threads of each (0: one per core); per MPI rank when launched
  std::size_t max_queued = 100;
  // When not empty, each job runs as `launch... studio_binary design - --json-lines ...`
  // (e.g. mpirun -n 8 --hostfile hosts) instead of on a thread pool in the server.
  std::vector<std::string> launch;
  std::string studio_binary;
  // Where incremental Demonstration-Cho jobs keep their run caches (job-ID.runs), so that a
  // restarted job finds the runs of the one it goes on from; empty: kept in memory only.
  std::filesystem::path run_cache_dir;
};

class JobManager {
 public:
  // Receives every message for a "job:<id>" topic; seq > 0 for stored events.
  using Publisher = std::function<void(const std::string& topic, const Json& message, std::int64_t seq)>;

  JobManager(store::StudioStore& store, JobOptions options, Publisher publisher);
  ~JobManager();  // stops: running jobs end as "interrupted", with their partial results
  JobManager(const JobManager&) = delete;
  JobManager& operator=(const JobManager&) = delete;

  // body: {"method", "arena_id", "budget", "iterations", "seed", "features", "length_s", ...}
  // (docs/api.md); method "experiment" runs K designs of each method instead of one design.
  Json create(const Json& body);
  Json restart(std::int64_t id);
  // Every job, newest first; with an arena, that arena's jobs only, each with why it ended.
  Json list(std::optional<std::int64_t> arena_id = std::nullopt);
  Json get(std::int64_t id);  // with its events
  Json cancel(std::int64_t id);
  std::string result(std::int64_t id);
  // What a Demonstration-Cho job's reward map needs: the arena it runs in (with its overrides),
  // its feature kind and its events so far. 404 unknown, 422 another method, 409 no event yet.
  struct DemoChoView {
    Arena arena;
    design::FeatureKind features{};
    std::vector<design::DemoChoEvent> events;
    std::string best_design;
  };
  DemoChoView demo_cho_view(std::int64_t id);
  // The arena a job runs in, with its settings' overrides (404 for an unknown job).
  Arena arena_of(std::int64_t id);
  // A PFSM job's best design so far as --fsm-config text: 404 unknown, 409 none yet, 422 for
  // an EvoStick job ("job 3 designs an EvoStick network, " + `evostick_lacks`).
  std::string best_pfsm(std::int64_t id, const std::string& evostick_lacks);
  // An experiment job's experiment.json, its finished designs so far while it runs: 404 unknown,
  // 422 a design job, 409 no design finished yet.
  std::string experiment_json(std::int64_t id);

  // What a late "job:<id>" subscriber is sent first; nullopt for an unknown job.
  struct History {
    std::vector<Json> messages;
    std::int64_t last_seq = 0;
  };
  std::optional<History> history(std::int64_t id);

  void shutdown();

 private:
  struct Running {
    std::function<void()> stop;  // asks the running design to stop (set while it runs)
    bool cancel_requested = false;
  };
  class StopHook;
  struct Earlier {
    design::DemoChoResult result;
    std::optional<exec::RunCache> runs;  // the incremental protocol's, cut where its last event says
    std::vector<design::DesignOutcome> designs;  // an experiment's finished designs
  };

  void work();
  void run_job(std::int64_t id);
  DesignEnd run_here(std::int64_t id, const Arena& arena, const JobSettings& settings, JobObserver& observer, Earlier* earlier);
  std::optional<Earlier> resumable_from(std::optional<std::int64_t> old, const JobSettings& settings, const Arena& arena) const;
  std::filesystem::path run_cache_path(std::int64_t id) const;
  DesignEnd run_launched(std::int64_t id, const Arena& arena, const JobSettings& settings, JobObserver& observer);
  Json enqueue(const store::JobRecord& record);
  void publish_status(std::int64_t id);
  void publish_queue();
  // job_view, and for a queued job its place in the queue and the jobs it waits for.
  Json view_of(const store::JobRecord& record, const std::vector<store::JobEvent>* events);

  store::StudioStore& store_;
  JobOptions options_;
  Publisher publisher_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<std::int64_t> queue_;
  std::map<std::int64_t, Running> running_;
  bool stopping_ = false;
  std::vector<std::thread> workers_;
};

}  // namespace sms::server
