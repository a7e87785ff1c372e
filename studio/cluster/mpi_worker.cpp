#include "studio/cluster/mpi_worker.hpp"

#include <sched.h>

#include <csignal>
#include <cstdint>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <thread>

#include "studio/cluster/mpi_library.hpp"
#include "studio/cluster/mpi_protocol.hpp"
#include "studio/cluster/worker_pool.hpp"

namespace sms::cluster {

namespace {

void report_failure(bool invalid_argument, const std::string& message) {
  protocol::send(encode(WorkerFailure{invalid_argument, message}), 0, protocol::kFailed);
}

void send_finished(WorkerPool::Finished& finished) {
  if (finished.failure) {
    report_failure(finished.failure->invalid_argument, finished.failure->message);
    return;
  }
  protocol::send(encode(ChunkOutcomes{finished.first, std::move(finished.outcomes)}), 0, protocol::kOutcomes);
}

// A new pool for a target; answers kReady with its thread count, or kFailed.
std::unique_ptr<WorkerPool> pool_for(const Bytes& message) {
  try {
    const TargetMessage target = decode_target(message);
    auto pool = std::make_unique<WorkerPool>(target.target, target.threads > 0 ? target.threads : usable_cores());
    const std::int32_t count = pool->threads();
    Bytes reply(sizeof count);
    std::memcpy(reply.data(), &count, sizeof count);
    protocol::send(reply, 0, protocol::kReady);
    return pool;
  } catch (const std::invalid_argument& e) {
    report_failure(true, e.what());
  } catch (const std::exception& e) {
    report_failure(false, e.what());
  }
  return nullptr;
}

}  // namespace

int usable_cores() {
  cpu_set_t set;
  if (sched_getaffinity(0, sizeof set, &set) == 0) return std::max(1, CPU_COUNT(&set));
  return static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

// The rank's main thread: messages from rank 0 in, finished chunks out; the pool's threads
// run. While runs are in flight it waits on the pool (woken by a finished chunk) between
// probes; idle, it sleeps with a backoff, so that a waiting rank leaves the cores to others.
int run_worker(MpiWorld&) {
  // mpirun forwards SIGUSR1 to every rank; it asks rank 0's design to stop, and must not end
  // a worker in the middle of a chunk.
  std::signal(SIGUSR1, SIG_IGN);
  std::unique_ptr<WorkerPool> pool;
  protocol::Backoff idle;
  for (;;) {
    if (pool)
      while (auto finished = pool->take_finished(std::chrono::microseconds(0))) send_finished(*finished);
    int found = 0;
    MPI_Status status;
    mpi().Iprobe(0, MPI_ANY_TAG, mpi().comm_world, &found, &status);
    if (!found) {
      if (pool && pool->busy()) {
        if (auto finished = pool->take_finished(std::chrono::microseconds(500))) send_finished(*finished);
      } else {
        idle.pause();
      }
      continue;
    }
    idle.reset();
    const Bytes message = protocol::receive(status);
    switch (status.MPI_TAG) {
      case protocol::kTarget:
        pool.reset();
        pool = pool_for(message);
        break;
      case protocol::kWork:
        try {
          if (!pool) throw std::logic_error("work arrived before a target");
          pool->submit(decode_chunk(message));
        } catch (const std::exception& e) {
          report_failure(false, e.what());
        }
        break;
      case protocol::kRelease:
        pool.reset();
        break;
      case protocol::kShutdown:
        return 0;
      default:
        return 1;  // not our protocol; mpirun then ends the job
    }
  }
}

}  // namespace sms::cluster
