#include "core/exec/simulation_target.hpp"

#include <stdexcept>

#include "core/control/evostick.hpp"
#include "core/control/pfsm.hpp"
#include "core/formats/fsm_config.hpp"

namespace sms::exec {

TargetWorker::TargetWorker(const SimulationTarget& target) : settings_(target.settings), arena_(target.arena) {
  if (!target.objective.empty()) {
    auto made = missions::make_objective(target.objective, arena_.arena());
    if (!made.objective) throw std::invalid_argument(made.error);
    objective_ = std::move(made.objective);
  }
}

Outcome TargetWorker::run(const Experiment& experiment) {
  std::unique_ptr<control::ControllerFactory> controllers;
  if (experiment.kind == ControllerKind::Pfsm) {
    auto parsed = parse_fsm_config(experiment.controller);
    if (parsed.error) throw std::invalid_argument("fsm-config: " + describe(*parsed.error));
    controllers = std::make_unique<control::PfsmFactory>(std::move(*parsed.pfsm));
  } else {
    auto parsed = control::parse_evostick_weights(experiment.controller);
    if (!parsed.weights) throw std::invalid_argument("weights: " + parsed.error);
    controllers = std::make_unique<control::EvostickFactory>(*parsed.weights);
  }
  const sim::RunResult result = sim::run(arena_, *controllers, objective_.get(), experiment.seed, settings_);
  Outcome outcome;
  outcome.score = result.score ? result.score->score : 0.0;
  for (const sim::Pose& p : result.final) outcome.final_positions.push_back(p.position);
  return outcome;
}

}  // namespace sms::exec
