#pragma once
// While one of these lives, Ctrl-C (SIGINT) and SIGUSR1 (which mpirun forwards to its ranks)
// ask the evaluator to stop: the running design or experiment then ends with what it has.
#include "core/exec/evaluator.hpp"

namespace sms::cli {

class StopOnSignals {
 public:
  explicit StopOnSignals(exec::Evaluator& evaluator);
  ~StopOnSignals();
  StopOnSignals(const StopOnSignals&) = delete;
  StopOnSignals& operator=(const StopOnSignals&) = delete;
};

}  // namespace sms::cli
