#pragma once
// POST /api/v1/assess: a controller scored in the design model and in pseudo-realities
// (docs/reality.md), synchronously, within the simulation limits: (realities + 1) x runs runs.
#include <memory>

#include "core/control/controller.hpp"
#include "core/formats/assessment_json.hpp"
#include "core/sim/assessment.hpp"
#include "core/sim/compiled_arena.hpp"
#include "studio/server/api_error.hpp"
#include "studio/server/arena_service.hpp"
#include "studio/server/simulate_service.hpp"

namespace sms::server {

// A request checked and ready to run: everything assess() needs, apart from the request.
struct PreparedAssessment {
  std::unique_ptr<sim::CompiledArena> arena;
  std::unique_ptr<control::ControllerFactory> controllers;
  sim::RealityModel model;
  sim::AssessmentSettings settings;
  AssessmentContext context;
};

// body: {"arena_id" | "arena", "fsm_config" | "weights", "realities", "runs", "seed",
// "length_s", "model" (a reality model document; default: the studio's)}. At most
// `most_runs` runs in all ((realities + 1) x runs). Throws ApiError (422) at the field.
PreparedAssessment prepare_assessment(const Json& body, ArenaService& arenas, const SimulateLimits& limits, int most_runs);
// The assessment (`studio assess --json`); throws AssessmentStopped when settings.stop is set.
Json run_assessment(PreparedAssessment& prepared);

// POST /api/v1/assess: prepared with at most ten times --simulate-max-runs, then run here.
Json assess(const Json& body, ArenaService& arenas, const SimulateLimits& limits);

}  // namespace sms::server
