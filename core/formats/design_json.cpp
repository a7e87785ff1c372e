#include "core/formats/design_json.hpp"

#include <algorithm>
#include <cctype>
#include <nlohmann/json.hpp>

#include "core/arena/presets.hpp"
#include "core/formats/reality_model_json.hpp"
#include "core/formats/text_digest.hpp"

#include "core/formats/demo_cho_event_json.hpp"
#include "core/design/name_table.hpp"
#include "core/formats/json_fields.hpp"
#include "core/design/retired_settings.hpp"
#include "core/formats/retired_settings_json.hpp"

namespace sms {

namespace {

using nlohmann::ordered_json;

ordered_json controller_json(const design::ScoredController& c, exec::ControllerKind kind) {
  return {{kind == exec::ControllerKind::Pfsm ? "fsm_config" : "weights", c.controller}, {"mean_score", c.mean_score}, {"runs", c.runs}};
}

ordered_json iteration_json(const design::DesignIteration& it, exec::ControllerKind kind) {
  ordered_json elites = ordered_json::array();
  for (const auto& e : it.elites) elites.push_back(controller_json(e, kind));
  return {{"iteration", it.iteration}, {"budget_used", it.budget_used}, {"elites", elites}};
}

void add_simplified(ordered_json& out, const DesignContext& context) {
  if (context.simplified_best && out["best"].is_object()) out["best"]["simplified_fsm_config"] = *context.simplified_best;
}

void add_designed_arena(ordered_json& out, const DesignContext& context) {
  if (!context.arena_json.empty()) out["arena_as_designed"] = ordered_json::parse(context.arena_json);
}

void add_robust(ordered_json& out, const DesignContext& context) {
  if (context.robust_model_json.empty()) return;
  out["robust"] = {{"reality_digest", text_digest(context.robust_model_json)},
                   {"reality_model", ordered_json::parse(context.robust_model_json)}};
}

void add_portfolio(ordered_json& out, const DesignContext& context) {
  if (context.portfolio.empty()) return;
  ordered_json list = ordered_json::array();
  for (const PortfolioEntry& e : context.portfolio) {
    ordered_json entry{{"iteration", e.iteration}, {"t", e.t}, {"distance", e.distance}, {"fsm_config", e.fsm_config}};
    if (e.design_model_median) entry["design_model_median"] = *e.design_model_median;
    if (e.pseudo_reality_median) entry["pseudo_reality_median"] = *e.pseudo_reality_median;
    list.push_back(std::move(entry));
  }
  out["portfolio"] = std::move(list);
}

void add_held_out(ordered_json& out, const DesignContext& context) {
  if (!context.held_out) return;
  const design::HeldOutScore& h = *context.held_out;
  out["held_out"] = {{"runs", h.runs}, {"first_seed", h.first_seed}, {"mean", h.mean}, {"sd", h.sd}};
}

ordered_json optional_number(const std::optional<double>& v) { return v ? ordered_json(*v) : ordered_json(nullptr); }

using nlohmann::json;
using json_fields::field;

bool read_numbers(const json& doc, const std::string& where, const char* key, std::vector<double>& out, std::string& error) {
  const auto it = doc.find(key);
  if (it == doc.end()) return true;
  if (it->is_array() && std::all_of(it->begin(), it->end(), [](const json& v) { return v.is_number(); })) {
    out = it->get<std::vector<double>>();
    return true;
  }
  error = where + "/" + key + ": expected an array of numbers";
  return false;
}

}  // namespace

ordered_json demo_cho_event_to_json(const design::DemoChoEvent& e) {
  ordered_json out{{"iteration", e.iteration},
                   {"t", e.t},
                   {"w_norm", e.w_norm},
                   {"design", e.design},
                   {"best_design", e.best_design},
                   {"best_t", e.best_t},
                   {"best_true_score", optional_number(e.best_true_score)},
                   {"runs_used", e.runs_used},
                   {"simulations", e.simulations},
                   {"cache_hits", e.cache_hits},
                   {"evaluations", e.evaluations()},
                   {"features", e.features}};
  if (e.cache_runs > 0) out["cache_runs"] = e.cache_runs;
  return out;
}

bool demo_cho_event_from_json(const json& e, const std::string& where, design::DemoChoEvent& out, std::string& error) {
  if (!e.is_object()) {
    error = where + ": expected an object";
    return false;
  }
  if (!field(e, where, "iteration", &json::is_number_integer, "an integer", out.iteration, error) ||
      !field(e, where, "t", &json::is_number, "a number", out.t, error) ||
      !field(e, where, "w_norm", &json::is_number, "a number", out.w_norm, error) ||
      !field(e, where, "design", &json::is_string, "a string", out.design, error) ||
      !field(e, where, "best_design", &json::is_string, "a string", out.best_design, error) ||
      !field(e, where, "best_t", &json::is_number, "a number", out.best_t, error) ||
      !field(e, where, "runs_used", &json::is_number_integer, "an integer", out.runs_used, error) ||
      !read_numbers(e, where, "features", out.features, error))
    return false;
  // Written since the incremental protocol (2026-12-16); older events read as the thesis's.
  const auto optional_count = [&](const char* key, int& value) {
    return !e.contains(key) || field(e, where, key, &json::is_number_unsigned, "a count", value, error);
  };
  if (!optional_count("simulations", out.simulations) || !optional_count("cache_hits", out.cache_hits) ||
      !optional_count("cache_runs", out.cache_runs))
    return false;

  const auto score = e.find("best_true_score");
  if (score != e.end() && !score->is_null()) {
    if (!score->is_number()) {
      error = where + "/best_true_score: expected a number or null";
      return false;
    }
    out.best_true_score = score->get<double>();
  }
  return true;
}

std::string write_design_iteration_json(const design::DesignIteration& iteration, exec::ControllerKind kind) {
  return iteration_json(iteration, kind).dump();
}

std::string write_demo_cho_event_json(const design::DemoChoEvent& event) { return demo_cho_event_to_json(event).dump(); }

std::string write_design_json(const design::DesignResult& r, const DesignContext& context) {
  ordered_json out{{"format", "swarm-mission-studio/design"},
                   {"version", kDesignFormatVersion},
                   {"method", r.method},
                   {"arena", context.arena},
                   {"objective", context.objective},
                   {"seed", context.seed},
                   {"budget", r.budget},
                   {"budget_used", r.budget_used},
                   {"stopped", r.stopped},
                   {"seconds", context.seconds}};
  if (!context.arena_digest.empty()) out["arena_digest"] = context.arena_digest;
  if (r.race_test) out["test_type"] = std::string(design::race_test_name(*r.race_test));
  add_robust(out, context);
  out["best"] = r.best.controller.empty() ? ordered_json(nullptr) : controller_json(r.best, r.kind);
  add_simplified(out, context);
  add_held_out(out, context);
  ordered_json history = ordered_json::array();
  for (const design::DesignIteration& it : r.history) history.push_back(iteration_json(it, r.kind));
  out["history"] = history;
  add_designed_arena(out, context);
  return out.dump(1) + "\n";
}


std::string write_demo_cho_json(const design::DemoChoResult& r, const design::DemoChoSettings& s, const DesignContext& context) {
  ordered_json out{{"format", "swarm-mission-studio/design"},
                   {"version", kDesignFormatVersion},
                   {"method", "demo-cho"},
                   {"arena", context.arena},
                   {"objective", context.objective},
                   {"seed", context.seed},
                   {"iterations", s.iterations},
                   {"budget_per_iteration", s.budget_per_iteration},
                   {"features", std::string(design::feature_kind_name(s.features))},
                   {"features_over", std::string(design::feature_timing_name(s.features_over))},
                   {"test_type", std::string(design::race_test_name(s.race_test))},
                   {"feature_runs", s.feature_runs},
                   {"evaluation_runs", s.evaluation_runs},
                   {"protocol", std::string(design::demo_cho_protocol_name(s.protocol))}};
  if (s.protocol == design::DemoChoProtocol::Incremental) {
    out["epsilon"] = r.epsilon;
    out["epsilon_default"] = !s.epsilon.has_value();
    out["patience"] = s.patience;
    out["restarts"] = s.restarts;
    out["best_by"] = std::string(design::kBestBy);
  }
  add_robust(out, context);
  int evaluations = 0, hits = 0;
  for (const auto& e : r.events) evaluations += e.evaluations(), hits += e.cache_hits;
  out["runs_used"] = r.runs_used;
  out["evaluations"] = evaluations;
  out["cache_hits"] = hits;
  out["stopped"] = r.stopped;
  out["end"] = std::string(design::demo_cho_end_name(r.end));
  out["seconds"] = context.seconds;
  if (!context.arena_digest.empty()) out["arena_digest"] = context.arena_digest;
  out["best"] = r.best_design.empty() ? ordered_json(nullptr)
                                      : ordered_json{{"fsm_config", r.best_design}, {"t", r.best_t}, {"true_score", optional_number(r.best_true_score)}};
  add_simplified(out, context);
  add_held_out(out, context);
  add_portfolio(out, context);
  ordered_json curve = ordered_json::array();
  for (const auto& e : r.events) curve.push_back(demo_cho_event_to_json(e));
  out["t_curve"] = curve;
  add_designed_arena(out, context);
  return out.dump(1) + "\n";
}

std::optional<Arena> preset_as_recorded(const std::string& mission, const std::string& arena_digest) {
  std::string key = mission;
  for (char& c : key) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  for (Arena& preset : preset_versions(key))
    if (text_digest(write_arena_json(preset)) == arena_digest) return std::move(preset);
  return std::nullopt;
}

bool is_design_result(std::string_view text) {
  std::string error;
  const auto doc = json_fields::parse_object(text, error);
  return doc && json_fields::string_or(*doc, "format") == "swarm-mission-studio/design";
}

std::optional<RecordedController> best_controller_of(std::string_view result_text) {
  std::string error;
  const auto doc = json_fields::parse_object(result_text, error);
  if (!doc || json_fields::string_or(*doc, "format") != "swarm-mission-studio/design") return std::nullopt;
  const auto best = doc->find("best");
  if (best == doc->end() || !best->is_object()) return std::nullopt;
  if (const std::string pfsm = json_fields::string_or(*best, "fsm_config"); !pfsm.empty()) return RecordedController{exec::ControllerKind::Pfsm, pfsm};
  if (const std::string weights = json_fields::string_or(*best, "weights"); !weights.empty())
    return RecordedController{exec::ControllerKind::Evostick, weights};
  return std::nullopt;
}

namespace {

// The arena a parsed design result records (read_designed_arena).
ArenaReadResult designed_arena_of(const json& doc) {
  ArenaReadResult none;
  const auto it = doc.find("arena_as_designed");
  if (it == doc.end()) {
    const std::string mission = json_fields::string_or(doc, "arena");
    const std::string digest = json_fields::string_or(doc, "arena_digest");
    if (auto preset = preset_as_recorded(mission, digest)) {
      none.arena = std::move(preset);
      return none;
    }
    const std::string older = "the design result records no arena (a studio before version " + std::to_string(kDesignFormatVersion) +
                              " of the format wrote it)";
    none.problems.push_back({"", older + (digest.empty() ? ", nor the fingerprint of the arena '" + mission + "' it ran on"
                                                         : ", and it ran on the arena '" + mission + "', which is no preset as it was then") +
                                     ": give the arena file"});
    return none;
  }
  ArenaReadResult read = read_arena_json(it->dump());
  for (Problem& p : read.problems) p.path = "/arena_as_designed" + p.path;
  return read;
}

// "robust" of a robust design, into context.robust_model_json as the studio writes it.
bool read_robust(const json& doc, DesignContext& context, std::string& error) {
  const auto robust = doc.find("robust");
  if (robust == doc.end()) return true;
  const auto model = robust->is_object() ? robust->find("reality_model") : robust->end();
  if (!robust->is_object() || model == robust->end()) {
    error = "/robust: expected an object with the \"reality_model\" the design drew its pseudo-realities from";
    return false;
  }
  const RealityModelRead read = read_reality_model_json(model->dump());
  if (!read.model) {
    error = "/robust/reality_model" + (read.errors.empty() ? std::string(": not a reality model") : read.errors.front());
    return false;
  }
  context.robust_model_json = write_reality_model_json(*read.model);
  return true;
}

}  // namespace

ArenaReadResult read_designed_arena(std::string_view result_text) {
  std::string error;
  const auto doc = json_fields::parse_object(result_text, error);
  if (!doc) {
    ArenaReadResult none;
    none.problems.push_back({"", error});
    return none;
  }
  return designed_arena_of(*doc);
}

std::optional<design::DemoChoEvent> read_demo_cho_event_json(std::string_view text, std::string& error) {
  const auto doc = json_fields::parse_object(text, error);
  design::DemoChoEvent event;
  if (!doc || !demo_cho_event_from_json(*doc, "", event, error)) return std::nullopt;
  return event;
}

std::optional<DemoChoFile> read_demo_cho_json(std::string_view text, std::string& error) {
  const auto parsed = json_fields::parse_object(text, error);
  if (!parsed) return std::nullopt;
  const json& doc = *parsed;
  if (json_fields::string_or(doc, "format") != "swarm-mission-studio/design" || json_fields::string_or(doc, "method") != "demo-cho") {
    error = "not a Demonstration-Cho design of the studio (\"format\" is not \"swarm-mission-studio/design\" with \"method\": \"demo-cho\")";
    return std::nullopt;
  }
  DemoChoFile file;
  DesignContext& c = file.context;
  design::DemoChoSettings& s = file.settings;
  if (!field(doc, "", "arena", &json::is_string, "a string", c.arena, error) ||
      !field(doc, "", "objective", &json::is_string, "a string", c.objective, error) ||
      !field(doc, "", "seed", &json::is_number_unsigned, "an unsigned integer", c.seed, error) ||
      !field(doc, "", "seconds", &json::is_number, "a number", c.seconds, error) ||
      !field(doc, "", "iterations", &json::is_number_integer, "an integer", s.iterations, error) ||
      !field(doc, "", "budget_per_iteration", &json::is_number_integer, "an integer", s.budget_per_iteration, error) ||
      !field(doc, "", "runs_used", &json::is_number_integer, "an integer", file.result.runs_used, error) ||
      !field(doc, "", "stopped", &json::is_boolean, "true or false", file.result.stopped, error))
    return std::nullopt;
  s.seed = c.seed;
  // Written before 2026-12-15: no fingerprint, and the feature and evaluation runs were 10.
  if ((doc.contains("arena_digest") && !field(doc, "", "arena_digest", &json::is_string, "a string", c.arena_digest, error)) ||
      (doc.contains("feature_runs") && !field(doc, "", "feature_runs", &json::is_number_integer, "an integer", s.feature_runs, error)) ||
      (doc.contains("evaluation_runs") &&
       !field(doc, "", "evaluation_runs", &json::is_number_integer, "an integer", s.evaluation_runs, error)) ||
      !read_retired_settings(doc, file.retired, error) ||
      (!records_retired_features(doc) &&
       !json_fields::named_setting(doc, "features", "final", design::feature_kind_named, "a feature kind of the studio", s.features, error)) ||
      // Written before 2026-12-17: the features were those of the final state.
      !json_fields::named_setting(doc, "features_over", "end", design::feature_timing_named,
                                  "when a run's features are taken (" + design::choice_list(design::feature_timing_names()) + ")",
                                  s.features_over, error) ||
      !json_fields::named_setting(doc, "test_type", "F-test", design::race_test_named, "irace's " + design::race_test_choices(),
                                  s.race_test, error) ||
      // Files written before the incremental protocol ran the thesis's loop.
      !json_fields::named_setting(doc, "protocol", "thesis", design::demo_cho_protocol_named, "a Demonstration-Cho protocol (" + design::choice_list(design::demo_cho_protocol_names()) + ")",
                                  s.protocol, error) ||
      !json_fields::named_setting(doc, "end", file.result.stopped ? "stopped" : "iterations", design::demo_cho_end_named,
                                  "a way a design ends", file.result.end, error))
    return std::nullopt;
  if (s.protocol == design::DemoChoProtocol::Incremental) {
    bool epsilon_default = true;
    if (!field(doc, "", "epsilon", &json::is_number, "a number", file.result.epsilon, error) ||
        !field(doc, "", "epsilon_default", &json::is_boolean, "true or false", epsilon_default, error) ||
        !field(doc, "", "patience", &json::is_number_unsigned, "a count", s.patience, error))
      return std::nullopt;
    // Written before restarts existed (2026-12-22): none.
    s.restarts = 0;
    if (doc.contains("restarts") && !field(doc, "", "restarts", &json::is_number_unsigned, "a count", s.restarts, error)) return std::nullopt;
    if (!epsilon_default) s.epsilon = file.result.epsilon;
  }
  if (!read_robust(doc, c, error)) return std::nullopt;
  if (!json_fields::array_field(doc, "t_curve", demo_cho_event_from_json, file.result.events, error)) return std::nullopt;
  if (doc.contains("arena_as_designed")) {
    ArenaReadResult arena = designed_arena_of(doc);
    if (!arena.arena) {
      error = "/arena_as_designed: " + (arena.problems.empty() ? std::string("not an arena") : arena.problems.front().message);
      return std::nullopt;
    }
    file.designed_arena = std::move(arena.arena);
  }
  if (!file.result.events.empty()) {
    const design::DemoChoEvent& last = file.result.events.back();
    file.result.best_design = last.best_design;
    file.result.best_t = last.best_t;
    file.result.best_true_score = last.best_true_score;
  }
  return file;
}

}  // namespace sms
