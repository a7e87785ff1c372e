#pragma once
// The evaluator of rank 0 under mpirun: the design code calls evaluate() as it would on the
// thread pool; the batch is cut into chunks handed to the worker ranks as they free up, and
// the outcomes are put back at their indices, so the design is the same as on the pool.
#include <chrono>
#include <cstdint>

#include "core/exec/evaluator.hpp"
#include "core/exec/simulation_target.hpp"
#include "studio/cluster/mpi_world.hpp"

namespace sms::cluster {

class MpiEvaluator final : public exec::Evaluator {
 public:
  // Sends the target to every worker, which builds its pool; throws std::invalid_argument
  // when a worker refuses it (an unknown objective, say), like the thread pool does.
  // threads_per_worker <= 0: each worker uses the cores it may run on. A worker that leaves
  // a chunk unanswered for answer_timeout (a frozen node, a cut network) fails the evaluation
  // with a std::runtime_error naming it, and the world then ends with MPI_Abort.
  MpiEvaluator(MpiWorld& world, const exec::SimulationTarget& target, int threads_per_worker,
               std::chrono::milliseconds answer_timeout);
  ~MpiEvaluator() override;  // the workers drop their pools
  MpiEvaluator(const MpiEvaluator&) = delete;
  MpiEvaluator& operator=(const MpiEvaluator&) = delete;

  std::vector<exec::Outcome> evaluate(const std::vector<exec::Experiment>& batch) override;
  int parallelism() const override { return total_threads_; }

  // Chunks sent and bytes moved, for the benchmark and docs/cluster.md.
  struct Traffic {
    std::uint64_t chunks = 0, bytes_sent = 0, bytes_received = 0;
  };
  Traffic traffic() const { return traffic_; }

 private:
  std::vector<exec::Outcome> gather(const std::vector<exec::Experiment>& batch);

  MpiWorld& world_;
  std::chrono::milliseconds answer_timeout_;
  std::vector<int> worker_threads_;  // by worker rank - 1
  int total_threads_ = 0;
  Traffic traffic_;
};

}  // namespace sms::cluster
