#include "core/formats/design_json.hpp"

#include <nlohmann/json.hpp>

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

void add_held_out(ordered_json& out, const DesignContext& context) {
  if (!context.held_out) return;
  const design::HeldOutScore& h = *context.held_out;
  out["held_out"] = {{"runs", h.runs}, {"first_seed", h.first_seed}, {"mean", h.mean}, {"sd", h.sd}};
}

ordered_json optional_number(const std::optional<double>& v) { return v ? ordered_json(*v) : ordered_json(nullptr); }

ordered_json event_json(const design::DemoChoEvent& e) {
  return {{"iteration", e.iteration}, {"t", e.t}, {"w_norm", e.w_norm}, {"design", e.design}, {"best_design", e.best_design},
          {"best_t", e.best_t}, {"best_true_score", optional_number(e.best_true_score)}, {"runs_used", e.runs_used}};
}

}  // namespace

std::string write_design_iteration_json(const design::DesignIteration& iteration, exec::ControllerKind kind) {
  return iteration_json(iteration, kind).dump();
}

std::string write_demo_cho_event_json(const design::DemoChoEvent& event) { return event_json(event).dump(); }

std::string write_design_json(const design::DesignResult& r, const DesignContext& context) {
  ordered_json out{{"format", "swarm-mission-studio/design"},
                   {"version", 1},
                   {"method", r.method},
                   {"arena", context.arena},
                   {"objective", context.objective},
                   {"seed", context.seed},
                   {"budget", r.budget},
                   {"budget_used", r.budget_used},
                   {"stopped", r.stopped},
                   {"seconds", context.seconds}};
  if (r.race_test) out["test_type"] = std::string(design::race_test_name(*r.race_test));
  out["best"] = r.best.controller.empty() ? ordered_json(nullptr) : controller_json(r.best, r.kind);
  add_held_out(out, context);
  ordered_json history = ordered_json::array();
  for (const design::DesignIteration& it : r.history) history.push_back(iteration_json(it, r.kind));
  out["history"] = history;
  return out.dump(1) + "\n";
}


std::string write_demo_cho_json(const design::DemoChoResult& r, const design::DemoChoSettings& s, const DesignContext& context) {
  ordered_json out{{"format", "swarm-mission-studio/design"},
                   {"version", 1},
                   {"method", "demo-cho"},
                   {"arena", context.arena},
                   {"objective", context.objective},
                   {"seed", context.seed},
                   {"iterations", s.iterations},
                   {"budget_per_iteration", s.budget_per_iteration},
                   {"features", std::string(design::feature_kind_name(s.features))},
                   {"test_type", std::string(design::race_test_name(s.race_test))},
                   {"runs_used", r.runs_used},
                   {"stopped", r.stopped},
                   {"seconds", context.seconds}};
  out["best"] = r.best_design.empty() ? ordered_json(nullptr)
                                      : ordered_json{{"fsm_config", r.best_design}, {"t", r.best_t}, {"true_score", optional_number(r.best_true_score)}};
  add_held_out(out, context);
  ordered_json curve = ordered_json::array();
  for (const auto& e : r.events) curve.push_back(event_json(e));
  out["t_curve"] = curve;
  return out.dump(1) + "\n";
}

}  // namespace sms
