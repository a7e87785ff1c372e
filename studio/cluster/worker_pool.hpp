#pragma once
// A worker rank's threads, fed continuously: the runs of every chunk rank 0 has sent wait in
// one queue, so a thread that finishes takes the next run even when it belongs to the next
// chunk (a chunk-at-a-time pool would idle its threads at every chunk's end). Only the
// rank's main thread calls MPI; it submits chunks and collects the finished ones.
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <map>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "core/exec/simulation_target.hpp"
#include "studio/cluster/wire.hpp"

namespace sms::cluster {

class WorkerPool {
 public:
  // Throws std::invalid_argument, as TargetWorker does, when the target cannot be run.
  WorkerPool(const exec::SimulationTarget& target, int threads);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  int threads() const { return static_cast<int>(threads_.size()); }
  void submit(Chunk chunk);

  struct Finished {
    std::uint64_t first = 0;
    std::vector<exec::Outcome> outcomes;
    std::optional<WorkerFailure> failure;  // the chunk's first error; its other runs are skipped
  };
  // A finished chunk, waiting up to `wait` for one; nullopt when none finished in time.
  std::optional<Finished> take_finished(std::chrono::microseconds wait);
  bool busy() const;  // chunks submitted and not yet taken

 private:
  struct Pending {
    Finished finished;
    std::vector<exec::Experiment> experiments;
    std::size_t remaining = 0;
  };
  void work();

  exec::SimulationTarget target_;
  std::vector<std::thread> threads_;
  mutable std::mutex mutex_;
  std::condition_variable work_ready_, chunk_done_;
  std::map<std::uint64_t, Pending> pending_;            // by submission number
  std::deque<std::pair<std::uint64_t, std::size_t>> runs_;  // (submission, index in its chunk)
  std::deque<std::uint64_t> done_;
  std::uint64_t next_submission_ = 0;
  bool stopping_ = false;
};

}  // namespace sms::cluster
