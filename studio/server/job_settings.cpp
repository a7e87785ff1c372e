// A design job's settings (job_settings.hpp).
#include "studio/server/job_settings.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/arena/validation.hpp"
#include "core/design/experiment.hpp"
#include "core/exec/simulation_target.hpp"
#include "core/formats/arena_json.hpp"
#include "core/formats/number_text.hpp"
#include "core/formats/retired_settings_json.hpp"
#include "core/formats/reality_model_json.hpp"
#include "core/formats/text_digest.hpp"
#include "core/missions/catalog.hpp"

namespace sms::server {

namespace {

std::int64_t integer_field(const Json& body, const char* name, std::int64_t fallback, std::int64_t low, std::int64_t high) {
  const auto it = body.find(name);
  if (it == body.end()) return fallback;
  const std::string path = std::string("/") + name;
  if (!it->is_number_integer()) throw ApiError(422, "invalid_job", std::string(name) + " must be an integer", path);
  const std::int64_t v = it->get<std::int64_t>();
  if (v < low || v > high)
    throw ApiError(422, "invalid_job", std::string(name) + " must be in " + std::to_string(low) + " .. " + std::to_string(high), path);
  return v;
}

// A string setting that must be one of `names`.
std::string named_field(const Json& body, const char* name, const std::string& fallback, const std::vector<std::string>& names) {
  const auto it = body.find(name);
  if (it == body.end()) return fallback;
  if (it->is_string() && std::find(names.begin(), names.end(), it->get<std::string>()) != names.end()) return it->get<std::string>();
  std::string choices;
  for (std::size_t k = 0; k < names.size(); ++k) choices += (k ? k + 1 == names.size() ? " or \"" : ", \"" : "\"") + names[k] + "\"";
  throw ApiError(422, "invalid_job", std::string(name) + " must be " + choices, std::string("/") + name);
}

// The retired settings a stored job records into s.retired; a new job that names one is refused,
// saying what the studio runs instead.
void read_retired(const Json& body, bool stored, JobSettings& s) {
  if (!stored) {
    for (const char* key : {"warm_start", "progress", "stall_growth"})
      if (body.contains(key))
        throw ApiError(422, "invalid_job",
                       std::string(key) + " is no longer a job setting: every incremental design continues the last race, counts any lower t "
                                          "as progress and gives each iteration its budget (the studio at commit " +
                           std::string(design::kRetiredSettingsCommit) + " ran the others)",
                       std::string("/") + key);
    if (records_retired_features(body))
      throw ApiError(422, "invalid_job", "features must be " + design::feature_kind_choices() + " (final-inside was retired)", "/features");
    return;
  }
  std::string error;
  if (!read_retired_settings(body, s.retired, error)) throw ApiError(500, "internal_error", "a stored job's settings do not read: " + error);
}

// An experiment job's own settings; another method's job may not name them.
void read_experiment_fields(const Json& body, JobSettings& s) {
  if (s.method != "experiment") {
    for (const char* key : {"designs", "evaluation_runs", "methods"})
      if (body.contains(key)) throw ApiError(422, "invalid_job", std::string(key) + " is an experiment's setting (method \"experiment\")", std::string("/") + key);
    return;
  }
  if (body.contains("protocol"))
    throw ApiError(422, "invalid_job", "an experiment runs each method of its methods; demo-cho is the incremental protocol, demo-cho-thesis the thesis's",
                   "/protocol");
  if (body.contains("evaluate"))
    throw ApiError(422, "invalid_job", "an experiment scores each final design on its evaluation_runs; evaluate is a design job's", "/evaluate");
  s.designs = static_cast<int>(integer_field(body, "designs", s.designs, 1, 100));
  s.evaluation_runs = static_cast<int>(integer_field(body, "evaluation_runs", s.evaluation_runs, 1, 1000));
  if (const auto it = body.find("methods"); it != body.end()) {
    const std::string names = design::method_list(design::all_experiment_methods());
    if (!it->is_array() || !std::all_of(it->begin(), it->end(), [](const Json& m) { return m.is_string(); }))
      throw ApiError(422, "invalid_job", "methods must be an array of method names (" + names + ")", "/methods");
    s.methods = it->get<std::vector<std::string>>();
    if (const std::string why = design::experiment_methods_problem(s.methods); !why.empty()) throw ApiError(422, "invalid_job", "methods: " + why, "/methods");
  }
}

}  // namespace

JobSettings parse_settings(const std::string& method, const Json& body, bool stored) {
  JobSettings s;
  s.method = method;
  s.protocol = named_field(body, "protocol", stored ? "thesis" : "incremental", design::demo_cho_protocol_names());
  read_retired(body, stored, s);
  s.patience = static_cast<int>(integer_field(body, "patience", s.patience, 0, 10'000));
  // Stored jobs made before restarts existed (2026-12-22) had none.
  s.restarts = static_cast<int>(integer_field(body, "restarts", stored ? 0 : s.restarts, 0, 10'000));
  if (const auto it = body.find("epsilon"); it != body.end()) {
    if (!it->is_number() || it->get<double>() < 0 || !std::isfinite(it->get<double>()))
      throw ApiError(422, "invalid_job", "epsilon must be a number >= 0 (absent: the demonstrations' standard error)", "/epsilon");
    s.epsilon = it->get<double>();
  }
  s.budget = static_cast<int>(integer_field(body, "budget", s.budget, 10, 10'000'000));
  s.iterations = static_cast<int>(integer_field(body, "iterations", s.iterations, 1, 10'000));
  s.seed = static_cast<std::uint64_t>(integer_field(body, "seed", 0, 0, std::numeric_limits<std::int64_t>::max()));
  if (const auto it = body.find("features"); it != body.end() && !records_retired_features(body)) {
    if (!it->is_string() || !design::feature_kind_named(it->get<std::string>()))
      throw ApiError(422, "invalid_job", "features must be " + design::feature_kind_choices(), "/features");
    s.features = it->get<std::string>();
  }
  // Stored jobs made before features over the run existed (2026-12-17) took the final state's.
  // A new job's default is the arena's (create), this one the protocol's for demonstrations that hold throughout.
  const std::string timing =
      stored ? "end"
             : std::string(design::feature_timing_name(design::default_features_over(*design::demo_cho_protocol_named(s.protocol),
                                                                                     DemonstrationHold::Throughout)));
  s.features_over = named_field(body, "features_over", timing, design::feature_timing_names());
  if (const auto it = body.find("test_type"); it != body.end()) {
    if (!it->is_string() || !design::race_test_named(it->get<std::string>()))
      throw ApiError(422, "invalid_job", "test_type must be one of " + design::race_test_choices(), "/test_type");
    s.test_type = it->get<std::string>();
  }
  if (const auto it = body.find("length_s"); it != body.end()) {
    if (!it->is_number() || it->get<double>() < 0 || it->get<double>() > 3600)
      throw ApiError(422, "invalid_job", "length_s must be a number of seconds in 0 .. 3600 (0: the arena's)", "/length_s");
    s.length_s = it->get<double>();
  }
  read_experiment_fields(body, s);
  if (const auto it = body.find("robust"); it != body.end()) {
    if (!it->is_boolean()) throw ApiError(422, "invalid_job", "robust must be true or false", "/robust");
    if (s.method == "experiment" && it->get<bool>())
      throw ApiError(422, "invalid_job", "an experiment's designs are made in the design model; robust is a design job's", "/robust");
    s.robust = it->get<bool>();
  }
  s.evaluate = static_cast<int>(integer_field(body, "evaluate", 0, 0, 100'000));
  s.evaluate_seed = static_cast<std::uint64_t>(
      integer_field(body, "evaluate_seed", static_cast<std::int64_t>(s.evaluate_seed), 0, std::numeric_limits<std::int64_t>::max() - 100'000));
  return s;
}

Arena job_arena(const std::string& arena_json, const JobSettings& s) {
  ArenaReadResult read = read_arena_json(arena_json);
  if (!read.arena) throw ApiError(422, "invalid_arena", "the stored arena does not read", "/arena_id");
  Arena arena = *read.arena;
  if (s.length_s > 0) arena.mission.length_s = s.length_s;
  for (const Problem& p : validate(arena))
    if (p.severity == Severity::Error) throw ApiError(422, "invalid_arena", "the arena is invalid: " + p.message, p.path);
  if (s.method == "demo-cho" || s.method == "experiment") {
    if (arena.demonstrations.empty())
      throw ApiError(422, "invalid_job", "the arena has no demonstration; Demonstration-Cho learns from them", "/arena_id");
    for (std::size_t k = 0; k < arena.demonstrations.size(); ++k)
      if (const Demonstration& d = arena.demonstrations[k]; !(d.robots.empty() && !d.flows.empty()) && static_cast<int>(d.robots.size()) != arena.mission.robots)
        throw ApiError(422, "invalid_job",
                       "demonstration '" + arena.demonstrations[k].name + "' places " + std::to_string(arena.demonstrations[k].robots.size()) +
                           " robots but the mission has " + std::to_string(arena.mission.robots),
                       "/demonstrations/" + std::to_string(k));
  }
  if (s.method != "demo-cho" && !missions::find_objective(arena.mission.objective)) {
    const std::string needs = s.method == "experiment" ? "an experiment scores every design on it" : design::method_title(s.method) + " designs for one";
    throw ApiError(422, "invalid_job",
                   arena.mission.objective.empty() ? "the arena names no objective: " + needs : "unknown objective '" + arena.mission.objective + "'",
                   "/mission/objective");
  }
  if (s.evaluate > 0 && !missions::find_objective(arena.mission.objective)) {
    throw ApiError(422, "invalid_job", "evaluate scores the design on the arena's objective, and the arena has none it knows",
                   "/evaluate");
  }
  return arena;
}

design::DemoChoSettings demo_cho_settings(const Arena& arena, const JobSettings& s) {
  design::DemoChoSettings d;
  d.iterations = s.iterations;
  d.budget_per_iteration = s.budget;
  d.features = *design::feature_kind_named(s.features);  // parse_settings checked the names
  d.features_over = *design::feature_timing_named(s.features_over);
  d.seed = s.seed;
  d.race_test = *design::race_test_named(s.test_type);
  d.protocol = *design::demo_cho_protocol_named(s.protocol);
  d.patience = s.patience;
  d.restarts = s.restarts;
  d.epsilon = s.epsilon;
  if (const auto* info = missions::find_objective(arena.mission.objective)) d.objective_direction = info->direction;
  return d;
}

design::ExperimentSettings experiment_settings(const JobSettings& s) {
  design::ExperimentSettings e;
  e.designs = s.designs;
  e.iterations = s.iterations;
  e.budget = s.budget;
  e.evaluation_runs = s.evaluation_runs;
  e.features = *design::feature_kind_named(s.features);
  e.incremental_features_over = *design::feature_timing_named(s.features_over);
  e.race_test = *design::race_test_named(s.test_type);
  e.seed = s.seed;
  e.epsilon = s.epsilon;
  e.patience = s.patience;
  e.restarts = s.restarts;
  e.methods = s.methods;
  return e;
}

int position_samples(const JobSettings& s) {
  if (s.method == "experiment") return design::experiment_position_samples(experiment_settings(s));
  return s.method == "demo-cho" ? design::position_samples(*design::feature_timing_named(s.features_over)) : 1;
}

std::string robust_model_json(const JobSettings& s, const Arena& arena) { return s.robust ? write_reality_model_json(reality_model_of(arena)) : ""; }

exec::RunScope run_scope(const Arena& arena, const JobSettings& s) {
  const std::string reality = robust_model_json(s, arena);
  return exec::run_scope(arena, text_digest(write_arena_json(arena)), position_samples(s), reality.empty() ? "" : text_digest(reality));
}

}  // namespace sms::server
