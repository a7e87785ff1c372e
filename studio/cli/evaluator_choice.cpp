#include "studio/cli/evaluator_choice.hpp"

#include <CLI/CLI.hpp>

#include <chrono>

#include "core/exec/thread_pool_evaluator.hpp"
#include "core/formats/number_text.hpp"
#ifdef SMS_HAVE_MPI
#include "studio/cluster/mpi_evaluator.hpp"
#endif

namespace sms::cli {

std::unique_ptr<exec::Evaluator> make_evaluator(const exec::SimulationTarget& target, const EvaluatorOptions& options) {
#ifdef SMS_HAVE_MPI
  if (cluster::MpiWorld* world = cluster::active_world(); world && world->workers() > 0)
    return std::make_unique<cluster::MpiEvaluator>(
        *world, target, options.threads, std::chrono::milliseconds(static_cast<std::int64_t>(options.worker_timeout_s * 1000)));
#endif
  return std::make_unique<exec::ThreadPoolEvaluator>(target, options.threads);
}

void add_evaluator_options(CLI::App& command, EvaluatorOptions& options) {
  command.add_option("--threads", options.threads, "Simulation threads (default: one per core); under mpirun, each worker rank's")
      ->check(CLI::Range(1, 256));
  command
      .add_option("--worker-timeout", options.worker_timeout_s,
                  "Under mpirun: seconds a worker rank may leave its runs unanswered before the job is ended")
      ->check(CLI::Range(1.0, 1e6))
      ->capture_default_str();
}

std::string describe(const exec::Evaluator& evaluator) {
  const std::string threads = std::to_string(evaluator.parallelism()) + " threads";
#ifdef SMS_HAVE_MPI
  if (const auto* mpi = dynamic_cast<const cluster::MpiEvaluator*>(&evaluator)) {
    const auto t = mpi->traffic();
    auto megabytes = [](std::uint64_t bytes) { return format_rounded(static_cast<double>(bytes) / 1e6, 2) + " MB"; };
    return std::to_string(cluster::active_world()->workers()) + " MPI worker ranks, " + threads + "; " + std::to_string(t.chunks) +
           " chunks, " + megabytes(t.bytes_sent) + " out, " + megabytes(t.bytes_received) + " back";
  }
#endif
  return threads;
}

bool distributed([[maybe_unused]] const exec::Evaluator& evaluator) {
#ifdef SMS_HAVE_MPI
  return dynamic_cast<const cluster::MpiEvaluator*>(&evaluator) != nullptr;
#else
  return false;
#endif
}

}  // namespace sms::cli
