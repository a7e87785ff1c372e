#include "core/exec/simulation_target.hpp"

#include <stdexcept>

#include "core/arena/flows.hpp"
#include "core/arena/moments.hpp"
#include "core/exec/controller_text.hpp"

namespace sms::exec {

namespace {
// Far from the indices studio assess draws (0 to K - 1), so that a design's pseudo-realities
// are not the ones it is assessed in, even on the same seed.
constexpr int kDesignRealityIndex = -1;
}  // namespace

sim::RunReality design_pseudo_reality(const sim::RealityModel& model, std::uint64_t seed, int robots) {
  return sim::draw_pseudo_reality(model, seed, kDesignRealityIndex, robots);
}

TargetWorker::TargetWorker(const SimulationTarget& target)
    : settings_(target.settings), reality_model_(target.reality_model), arena_(target.arena) {
  if (!target.objective.empty()) {
    auto made = missions::make_objective(target.objective, arena_.arena());
    if (!made.objective) throw std::invalid_argument(made.error);
    objective_ = std::move(made.objective);
  }
}

RunScope run_scope(const Arena& arena, std::string arena_digest, int position_samples, std::string reality) {
  const sim::RunSettings settings = sim::settings_for(arena);
  return {std::move(arena_digest), arena.mission.length_s, arena.mission.robots, position_samples,
          static_cast<int>(demonstrated_routes(arena).size()),
          static_cast<int>(demonstrated_moment_ticks(arena, settings.ticks_per_second, settings.ticks).size()),
          std::string(sim::kModelRevision), std::move(reality)};
}

Outcome TargetWorker::run(const Experiment& experiment) {
  const ControllerParse parsed = parse_controller(experiment.kind, experiment.controller);
  if (!parsed.factory)
    throw std::invalid_argument((experiment.kind == ControllerKind::Pfsm ? "fsm-config: " : "weights: ") + parsed.error);
  sim::RunSettings settings = settings_;
  std::optional<sim::RunReality> reality;
  if (experiment.in_pseudo_reality) {
    if (!reality_model_) throw std::invalid_argument("a run in a pseudo-reality needs a reality model, and the target has none");
    reality = design_pseudo_reality(*reality_model_, experiment.seed, settings_.robots);
    settings.reality = &*reality;
  }
  const sim::RunResult result = sim::run(arena_, *parsed.factory, objective_.get(), experiment.seed, settings);
  Outcome outcome;
  outcome.score = result.score ? result.score->score : 0.0;
  for (const sim::Pose& p : result.final) outcome.final_positions.push_back(p.position);
  for (const auto& sample : result.earlier_samples) outcome.earlier_positions.insert(outcome.earlier_positions.end(), sample.begin(), sample.end());
  outcome.trips = result.trips;
  for (const auto& sample : result.moment_samples) outcome.moment_positions.insert(outcome.moment_positions.end(), sample.begin(), sample.end());
  return outcome;
}

}  // namespace sms::exec
