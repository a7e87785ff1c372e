#include "studio/cluster/mpi_worker.hpp"

#include <sched.h>

#include <csignal>
#include <cstdint>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <thread>

#include "core/exec/thread_pool_evaluator.hpp"
#include "studio/cluster/mpi_protocol.hpp"

namespace sms::cluster {

namespace {

void report_failure(bool invalid_argument, const std::string& message) {
  protocol::send(encode(WorkerFailure{invalid_argument, message}), 0, protocol::kFailed);
}

// Runs one message's worth of work, answering rank 0; any error becomes a kFailed answer.
template <typename Work>
void answering_failures(Work&& work) {
  try {
    work();
  } catch (const std::invalid_argument& e) {
    report_failure(true, e.what());
  } catch (const std::exception& e) {
    report_failure(false, e.what());
  }
}

}  // namespace

int usable_cores() {
  cpu_set_t set;
  if (sched_getaffinity(0, sizeof set, &set) == 0) return std::max(1, CPU_COUNT(&set));
  return static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

int run_worker(MpiWorld&) {
  // mpirun forwards SIGUSR1 to every rank; it asks rank 0's design to stop, and must not end
  // a worker in the middle of a chunk.
  std::signal(SIGUSR1, SIG_IGN);
  std::unique_ptr<exec::ThreadPoolEvaluator> pool;
  for (;;) {
    const MPI_Status status = protocol::probe(0, MPI_ANY_TAG);
    const Bytes message = protocol::receive(status);
    switch (status.MPI_TAG) {
      case protocol::kTarget:
        answering_failures([&] {
          pool.reset();
          const TargetMessage target = decode_target(message);
          const int threads = target.threads > 0 ? target.threads : usable_cores();
          pool = std::make_unique<exec::ThreadPoolEvaluator>(target.target, threads);
          const std::int32_t count = threads;
          Bytes reply(sizeof count);
          std::memcpy(reply.data(), &count, sizeof count);
          protocol::send(reply, 0, protocol::kReady);
        });
        break;
      case protocol::kWork:
        answering_failures([&] {
          if (!pool) throw std::logic_error("work arrived before a target");
          Chunk chunk = decode_chunk(message);
          ChunkOutcomes done{chunk.first, pool->evaluate(chunk.experiments)};
          protocol::send(encode(done), 0, protocol::kOutcomes);
        });
        break;
      case protocol::kRelease:
        pool.reset();
        break;
      case protocol::kShutdown:
        return 0;
      default:
        return 1;  // a rank that is not ours; mpirun then ends the job
    }
  }
}

}  // namespace sms::cluster
