#pragma once
// Batches of experiments answered through a RunCache: a run the cache holds costs no
// simulation, the others are simulated (a run asked twice in one batch, once) and kept.
#include <stdexcept>
#include <vector>

#include "core/exec/evaluator.hpp"
#include "core/exec/run_cache.hpp"

namespace sms::exec {

struct RunCounts {
  int simulations = 0;  // runs that were new to the cache: what a budget in simulations counts
  int hits = 0;         // runs the cache already held
  int evaluations() const { return simulations + hits; }
};

// A replayed design asked for a run its cache does not hold, or in another order: the cache is
// not that design's (core/exec/run_cache.hpp, replaying).
struct ReplayDiverged : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class CachingEvaluator {
 public:
  // With `serve_hits` false (studio's --no-cache, for tests) every run is simulated, and a run
  // the cache holds must come out exactly as kept or a std::logic_error says which differs;
  // the counts are still those of a cache that serves, so the design is the same, only slower.
  CachingEvaluator(Evaluator& evaluator, RunCache& cache, bool serve_hits = true)
      : evaluator_(evaluator), cache_(cache), serve_hits_(serve_hits) {}

  // Simulations `batch` would cost now: its distinct runs not made before (while the cache is
  // replayed, those above its horizon count as not made: they cost what they cost then).
  int price(const std::vector<Experiment>& batch) const;
  // Outcomes in the batch's order. Throws what the evaluator throws (Cancelled: nothing is
  // kept), and ReplayDiverged.
  std::vector<Outcome> evaluate(const std::vector<Experiment>& batch);

  const RunCounts& counts() const { return counts_; }
  const RunCache& cache() const { return cache_; }

 private:
  Evaluator& evaluator_;
  RunCache& cache_;
  bool serve_hits_;
  RunCounts counts_;
};

}  // namespace sms::exec
