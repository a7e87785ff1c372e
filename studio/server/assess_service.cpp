#include "studio/server/assess_service.hpp"

#include <algorithm>

#include "core/arena/moments.hpp"
#include "core/arena/validation.hpp"
#include "core/formats/assessment_json.hpp"
#include "core/formats/reality_model_json.hpp"
#include "core/missions/objective.hpp"
#include "core/sim/assessment.hpp"
#include "core/sim/placement.hpp"
#include "studio/server/run_request.hpp"

namespace sms::server {

namespace {

constexpr const char* kCode = "invalid_assessment";
constexpr int kThreads = 2;  // the request thread and one more: the server's other work goes on

// The request's model, else the one the arena names, else the studio's.
sim::RealityModel model_of(const Json& body, const Arena& arena) {
  if (!body.contains("model")) return reality_model_of(arena);
  RealityModelRead read = read_reality_model_json(body["model"].dump());
  if (read.model) return std::move(*read.model);
  // The reader's errors start with the JSON pointer of the field at fault, inside the model.
  const std::string& first = read.errors.front();
  const std::string pointer = first.rfind('/', 0) == 0 ? first.substr(0, first.find(':')) : "";
  throw ApiError(422, kCode, "the reality model: " + first, "/model" + pointer);
}

}  // namespace

PreparedAssessment prepare_assessment(const Json& body, ArenaService& arenas, const SimulateLimits& limits, int most_runs) {
  if (!body.is_object()) throw ApiError(400, "bad_request", "the body must be a JSON object");
  for (const auto& [key, value] : body.items()) {
    static const std::vector<std::string> known = {"arena_id", "arena", "fsm_config", "weights", "realities", "runs", "seed", "length_s", "model"};
    if (std::find(known.begin(), known.end(), key) == known.end()) throw ApiError(422, kCode, "unknown field '" + key + "'", "/" + key);
  }
  PreparedAssessment p;
  p.controllers = controller_of(body, kCode);
  Arena arena = arena_of(body, arenas, kCode);
  arena.mission.length_s = number_field(body, "length_s", arena.mission.length_s, 0.1, limits.max_length_s, kCode);
  drop_moments(arena);
  sim::AssessmentSettings& settings = p.settings;
  settings.realities = static_cast<int>(number_field(body, "realities", 10, 1, 1000, kCode));
  settings.runs = static_cast<int>(number_field(body, "runs", 10, 1, most_runs, kCode));
  settings.seed = static_cast<std::uint64_t>(number_field(body, "seed", 1, 0, 9.0e15, kCode));
  settings.threads = kThreads;
  if ((settings.realities + 1) * settings.runs > most_runs)
    throw ApiError(422, kCode,
                   "(realities + 1) x runs must be at most " + std::to_string(most_runs) + " runs for one request (asked: " +
                       std::to_string((settings.realities + 1) * settings.runs) + ")",
                   "/realities");
  p.model = model_of(body, arena);
  for (const Problem& problem : validate(arena))
    if (problem.severity == Severity::Error) throw ApiError(422, "invalid_arena", "the arena is invalid: " + problem.message, problem.path);
  if (arena.mission.objective.empty()) throw ApiError(422, kCode, "the arena has no objective to score the controller on", "/arena_id");
  p.arena = std::make_unique<sim::CompiledArena>(arena);
  if (const auto objective = missions::make_objective(arena.mission.objective, p.arena->arena()); !objective.objective)
    throw ApiError(422, kCode, objective.error, "/arena_id");
  const std::string controller = body.contains("fsm_config") ? body["fsm_config"].get<std::string>() : body["weights"].get<std::string>();
  p.context = {arena.mission.name, arena.mission.objective, controller, settings.realities, settings.runs, settings.seed};
  return p;
}

Json run_assessment(PreparedAssessment& p) {
  sim::Assessment result;
  try {
    result = sim::assess(*p.arena, *p.controllers, p.model, sim::settings_for(p.arena->arena()), p.settings);
  } catch (const sim::PlacementError& e) {
    throw ApiError(422, "invalid_arena", e.what(), "/spawns");
  }
  return Json::parse(write_assessment_json(p.context, result));
}

Json assess(const Json& body, ArenaService& arenas, const SimulateLimits& limits) {
  PreparedAssessment prepared = prepare_assessment(body, arenas, limits, limits.max_runs * 10);
  return run_assessment(prepared);
}

}  // namespace sms::server
