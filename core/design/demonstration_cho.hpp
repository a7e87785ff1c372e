#pragma once
// Demonstration-Cho (thesis 6.3, design-core.md section 2): apprenticeship learning over
// AutoMoDe-Chocolate. No objective: the user's demonstrations give the expert's feature
// vector; each iteration fits the max-margin separator against the designs so far and runs
// irace on the reward w . phi. This header is the design's entry point; its settings, results, stopping
// rule and the features it compares have headers of their own.
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/arena/arena.hpp"
#include "core/design/demo_cho_features.hpp"
#include "core/design/demo_cho_result.hpp"
#include "core/design/demo_cho_settings.hpp"
#include "core/design/demo_cho_stop.hpp"
#include "core/design/features.hpp"
#include "core/design/min_norm_point.hpp"
#include "core/exec/evaluator.hpp"
#include "core/exec/run_cache.hpp"

namespace sms::design {

// Why the events given to go on from cannot be continued here.
struct CannotResume : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

// Throws std::invalid_argument when the arena has no demonstration or a demonstration places
// another number of robots than the mission uses.
// With `earlier`, the result of a design that stopped (or ended) on the same arena with the
// same settings, it goes on after earlier's last iteration, and comes to what an uninterrupted
// design would have (the irace run that was cut short is run again). `settings.iterations`
// may be larger than earlier's, to extend a finished design. Events that do not follow from
// the seed, the arena's demonstrations and their features throw CannotResume.
// The incremental protocol keeps its runs in `cache` (its own, when null; a new design's must
// be empty); observers may save its new runs after each event. To resume, `cache` must hold
// exactly the runs of earlier's last event's `cache_runs` (a saved cache cut there).
DemoChoResult demonstration_cho(const Arena& arena, exec::Evaluator& evaluator, const DemoChoSettings& settings,
                                DemoChoObserver* observer, const DemoChoResult* earlier = nullptr, exec::RunCache* cache = nullptr);

// Throws CannotResume (or std::invalid_argument, as demonstration_cho) when demonstration_cho
// could not go on from `earlier` (with `cache`, for the incremental protocol); runs nothing and
// leaves `cache` as it is.
void check_resumable(const Arena& arena, exec::Evaluator& evaluator, const DemoChoSettings& settings, const DemoChoResult& earlier,
                     exec::RunCache* cache = nullptr);

}  // namespace sms::design
