#pragma once
// What every experiment of a design runs in: the arena (compiled once per worker), the
// objective by name (empty: none, scores are 0) and the run settings.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "core/arena/arena.hpp"
#include "core/exec/experiment.hpp"
#include "core/exec/run_cache.hpp"
#include "core/missions/objective.hpp"
#include "core/sim/compiled_arena.hpp"
#include "core/sim/reality_model.hpp"
#include "core/sim/run.hpp"

namespace sms::exec {

struct SimulationTarget {
  Arena arena;
  std::string objective;
  sim::RunSettings settings;
  // What the experiments marked in_pseudo_reality draw their pseudo-reality from.
  std::optional<sim::RealityModel> reality_model{};
};

// The pseudo-reality an experiment marked in_pseudo_reality runs in: a draw of its own seed,
// apart from the ones studio assess draws for the same seed.
sim::RunReality design_pseudo_reality(const sim::RealityModel& model, std::uint64_t seed, int robots);

// What every run of a design on `arena` shares (`arena_digest`: text_digest of its JSON;
// `reality`: RunScope::reality, empty for runs in the design model).
RunScope run_scope(const Arena& arena, std::string arena_digest, int position_samples, std::string reality = {});

// A worker's own copy of what it needs: the compiled arena and an objective instance.
class TargetWorker {
 public:
  explicit TargetWorker(const SimulationTarget& target);
  // Throws std::invalid_argument for a controller text that does not parse.
  Outcome run(const Experiment& experiment);

 private:
  sim::RunSettings settings_;
  std::optional<sim::RealityModel> reality_model_;
  sim::CompiledArena arena_;
  std::unique_ptr<missions::Objective> objective_;
};

}  // namespace sms::exec
