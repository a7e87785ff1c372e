#pragma once
// Runs batches of experiments. The design code sees only this interface; behind it a thread
// pool (here) or MPI ranks (studio/cluster). Results come back in the batch's order, so a
// design is the same whatever runs the batch.
#include <atomic>
#include <stdexcept>
#include <vector>

#include "core/exec/experiment.hpp"

namespace sms::exec {

// Thrown by evaluate() when a stop was requested: the batch's results are discarded.
class Cancelled : public std::runtime_error {
 public:
  Cancelled() : std::runtime_error("the evaluation was stopped") {}
};

class Evaluator {
 public:
  virtual ~Evaluator() = default;
  virtual std::vector<Outcome> evaluate(const std::vector<Experiment>& batch) = 0;
  // How many experiments run at once: the design methods size nothing by it, it is reported.
  virtual int parallelism() const = 0;
  // Asks running and future batches to stop as soon as their current runs end.
  void request_stop() { stop_.store(true); }
  bool stop_requested() const { return stop_.load(); }

 private:
  std::atomic<bool> stop_{false};
};

}  // namespace sms::exec
