#pragma once
// Where a command's simulation runs go: to the MPI worker ranks when the studio was started
// by mpirun with more than one rank, else to a thread pool in this process.
#include <memory>
#include <string>

#include "core/exec/evaluator.hpp"
#include "core/exec/simulation_target.hpp"

namespace CLI {
class App;
}

namespace sms::cli {

struct EvaluatorOptions {
  int threads = 0;                 // the pool's, or each worker rank's under MPI (<= 0: one per usable core)
  double worker_timeout_s = 600;   // MPI: how long a worker may leave a chunk unanswered
};

// Throws std::invalid_argument when the target cannot be run (an unknown objective).
std::unique_ptr<exec::Evaluator> make_evaluator(const exec::SimulationTarget& target, const EvaluatorOptions& options);

// Adds --threads and --worker-timeout to a command.
void add_evaluator_options(CLI::App& command, EvaluatorOptions& options);

// "4 threads", or "2 MPI worker ranks, 4 threads; 310 chunks, 1.2 MB out, 0.9 MB back" for an
// MPI evaluator: what the runs went to, for the end of a command's report.
std::string describe(const exec::Evaluator& evaluator);
// True for the MPI evaluator.
bool distributed(const exec::Evaluator& evaluator);

}  // namespace sms::cli
