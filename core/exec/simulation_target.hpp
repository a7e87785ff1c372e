#pragma once
// What every experiment of a design runs in: the arena (compiled once per worker), the
// objective by name (empty: none, scores are 0) and the run settings.
#include <memory>
#include <string>

#include "core/arena/arena.hpp"
#include "core/exec/experiment.hpp"
#include "core/exec/run_cache.hpp"
#include "core/missions/objective.hpp"
#include "core/sim/compiled_arena.hpp"
#include "core/sim/run.hpp"

namespace sms::exec {

struct SimulationTarget {
  Arena arena;
  std::string objective;
  sim::RunSettings settings;
};

// What every run of a design on `arena` shares (`arena_digest`: text_digest of its JSON).
RunScope run_scope(const Arena& arena, std::string arena_digest, int position_samples);

// A worker's own copy of what it needs: the compiled arena and an objective instance.
class TargetWorker {
 public:
  explicit TargetWorker(const SimulationTarget& target);
  // Throws std::invalid_argument for a controller text that does not parse.
  Outcome run(const Experiment& experiment);

 private:
  sim::RunSettings settings_;
  sim::CompiledArena arena_;
  std::unique_ptr<missions::Objective> objective_;
};

}  // namespace sms::exec
