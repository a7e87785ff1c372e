#include "studio/desktop/design_views.hpp"

#include <exception>
#include <functional>
#include <stdexcept>

#include "core/formats/reality_model_json.hpp"
#include "core/exec/controller_text.hpp"
#include "core/exec/pfsm_usage_runs.hpp"
#include "core/missions/objective.hpp"
#include "core/sim/assessment.hpp"

namespace sms::desktop {

DesignViews::~DesignViews() { wait(); }

void DesignViews::wait() {
  if (worker_.joinable()) worker_.join();
}

bool DesignViews::start(const std::string& what, std::function<void(Shared&)> work) {
  {
    std::lock_guard lock(shared_->mutex);
    if (shared_->state.running) return false;
    shared_->state.running = true;
    shared_->state.message = what;
  }
  wait();  // the last one has ended (running was false): only its thread is left to join
  worker_ = std::thread([shared = shared_, work = std::move(work)] {
    std::string failure;
    try {
      work(*shared);
    } catch (const std::exception& e) {
      failure = e.what();
    }
    std::lock_guard lock(shared->mutex);
    shared->state.running = false;
    shared->state.message = failure;
  });
  return true;
}

bool DesignViews::start_reward(RewardRequest request) {
  return start("computing the reward map of iteration " + std::to_string(request.iteration), [request = std::move(request)](Shared& shared) {
    auto picture = std::make_shared<const render::RewardPicture>(
        render::reward_picture(*request.arena, request.features, request.events, request.iteration, request.demo, request.arena->mission.name));
    std::lock_guard lock(shared.mutex);
    shared.state.reward = std::move(picture);
    shared.state.reward_arena = request.arena;
    shared.state.reward_iteration = request.iteration;
    shared.state.reward_demo = request.demo;
  });
}

bool DesignViews::start_usage(UsageRequest request) {
  return start("running the best design " + std::to_string(request.runs) + " times", [request = std::move(request)](Shared& shared) {
    control::PfsmUsage usage = exec::measure_pfsm_usage(*request.arena, request.pfsm, request.runs, request.first_seed);
    std::lock_guard lock(shared.mutex);
    shared.state.usage = std::move(usage);
    shared.state.usage_of = request.fsm_config;
  });
}

bool DesignViews::start_robustness(RobustnessRequest request) {
  return start("assessing the best design in " + std::to_string(request.realities) + " pseudo-realities", [request = std::move(request)](Shared& shared) {
    auto parsed = exec::parse_controller(request.weights ? exec::ControllerKind::Evostick : exec::ControllerKind::Pfsm, request.controller);
    if (!parsed.factory) throw std::runtime_error(parsed.error);
    const sim::CompiledArena compiled(*request.arena);
    if (!missions::make_objective(compiled.arena().mission.objective, compiled.arena()).objective)
      throw std::runtime_error("the arena has no objective to score the design on");
    const sim::Assessment a = sim::assess(compiled, *parsed.factory, reality_model_of(*request.arena), sim::settings_for(compiled.arena()),
                                          {request.realities, request.runs, request.seed, 1});
    std::lock_guard lock(shared.mutex);
    shared.state.robustness = sim::robustness_text(a);
    shared.state.robustness_of = request.controller;
  });
}

DesignViews::Snapshot DesignViews::snapshot() const {
  std::lock_guard lock(shared_->mutex);
  return shared_->state;
}

}  // namespace sms::desktop
