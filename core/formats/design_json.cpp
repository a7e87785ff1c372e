#include "core/formats/design_json.hpp"

#include <nlohmann/json.hpp>

namespace sms {

namespace {

using nlohmann::ordered_json;

ordered_json controller_json(const design::ScoredController& c, exec::ControllerKind kind) {
  return {{kind == exec::ControllerKind::Pfsm ? "fsm_config" : "weights", c.controller}, {"mean_score", c.mean_score}, {"runs", c.runs}};
}

}  // namespace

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
  out["best"] = r.best.controller.empty() ? ordered_json(nullptr) : controller_json(r.best, r.kind);
  ordered_json history = ordered_json::array();
  for (const design::DesignIteration& it : r.history) {
    ordered_json elites = ordered_json::array();
    for (const auto& e : it.elites) elites.push_back(controller_json(e, r.kind));
    history.push_back({{"iteration", it.iteration}, {"budget_used", it.budget_used}, {"elites", elites}});
  }
  out["history"] = history;
  return out.dump(1) + "\n";
}

}  // namespace sms
