#pragma once
// A designed controller scored on runs the design never saw. The race's own estimate is the
// mean over the instances that kept the winner alive, so it is optimistic (30-50% on AAC for
// designs that win often but fail sometimes, docs/benchmarks.md); this is the figure to trust.
#include <cstdint>
#include <optional>
#include <string>

#include "core/exec/evaluator.hpp"

namespace sms::design {

struct HeldOutScore {
  int runs = 0;
  std::uint64_t first_seed = 0;  // the runs use seeds first_seed .. first_seed + runs - 1
  double mean = 0;
  double sd = 0;  // sample standard deviation (0 for one run)
};

// The seeds are consecutive, as `studio simulate --seed S --runs N` takes them, so the score
// can be checked run by run. Throws exec::Cancelled if the evaluator is stopped.
HeldOutScore score_held_out(exec::Evaluator& evaluator, exec::ControllerKind kind, const std::string& controller, int runs,
                            std::uint64_t first_seed);

// What `studio design --evaluate` and a job's `evaluate` add to a design's result: the score of
// its final controller, or nothing when none was asked for (runs 0), when the design was
// stopped or has no controller, or when a stop comes during the scoring (then `stopped` is set).
std::optional<HeldOutScore> score_finished_design(exec::Evaluator& evaluator, exec::ControllerKind kind, const std::string& controller,
                                                  int runs, std::uint64_t first_seed, bool& stopped);

}  // namespace sms::design
