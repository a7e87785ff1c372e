#include "studio/desktop/design_runner.hpp"

#include "core/arena/validation.hpp"
#include "core/design/demonstration_cho.hpp"
#include "core/design/objective_design.hpp"
#include "core/exec/pseudo_reality_evaluator.hpp"
#include "core/formats/reality_model_json.hpp"
#include "core/exec/thread_pool_evaluator.hpp"
#include "core/missions/catalog.hpp"

namespace sms::desktop {

struct DesignRunner::Shared {
  mutable std::mutex mutex;
  Snapshot state;
  std::atomic<exec::Evaluator*> evaluator{nullptr};
  std::atomic<bool> cancel{false};
};

namespace {

class Observer final : public design::DesignObserver, public design::DemoChoObserver {
 public:
  explicit Observer(DesignRunner::Shared& shared) : shared_(shared) {}
  void on_progress(int used, int planned) override {
    std::lock_guard lock(shared_.mutex);
    shared_.state.used = used;
    shared_.state.planned = planned;
  }
  void on_iteration(const design::DesignIteration& it) override {
    if (it.elites.empty()) return;
    std::lock_guard lock(shared_.mutex);
    shared_.state.curve.push_back(static_cast<float>(it.elites.front().mean_score));
    shared_.state.simulations.push_back(it.budget_used);
    shared_.state.best = it.elites.front().controller;
  }
  void on_event(const design::DemoChoEvent& e) override {
    std::lock_guard lock(shared_.mutex);
    shared_.state.curve.push_back(static_cast<float>(e.t));
    shared_.state.simulations.push_back(e.runs_used);
    shared_.state.cache_hits += e.cache_hits;
    shared_.state.evaluations += e.evaluations();
    shared_.state.best = e.best_design;
    shared_.state.events.push_back(e);
  }

 private:
  DesignRunner::Shared& shared_;
};

// Why the arena cannot run the method, or "".
std::string refusal(const Arena& arena, const std::string& method) {
  for (const Problem& p : validate(arena))
    if (p.severity == Severity::Error) return "the arena is invalid: " + p.path + ": " + p.message;
  if (method == "demo-cho") {
    if (arena.demonstrations.empty()) return "Demonstration-Cho learns from demonstrations: save one with Demo first";
    for (const Demonstration& d : arena.demonstrations)
      if (!(d.robots.empty() && !d.flows.empty()) && static_cast<int>(d.robots.size()) != arena.mission.robots)
        return "demonstration '" + d.name + "' places " + std::to_string(d.robots.size()) + " robots but the mission uses " +
               std::to_string(arena.mission.robots);
  } else if (!missions::find_objective(arena.mission.objective)) {
    return "this method designs for an objective, and the arena names none";
  }
  return "";
}

void run(std::shared_ptr<DesignRunner::Shared> shared, Arena arena, DesignRequest request) {
  std::string status = "finished";
  try {
    const missions::ObjectiveInfo* info = missions::find_objective(arena.mission.objective);
    exec::SimulationTarget target{arena, info ? arena.mission.objective : "", sim::settings_for(arena)};
    // As the CLI's and the server's default: the protocol's timing for these demonstrations.
    const design::FeatureTiming features_over = design::default_features_over(request.protocol, arena.mission.demonstrations_hold);
    if (request.method == "demo-cho") target.settings.position_samples = design::position_samples(features_over);
    if (request.robust) target.reality_model = reality_model_of(arena);
    exec::ThreadPoolEvaluator base(target, 0);
    exec::PseudoRealityEvaluator robust(base);
    exec::Evaluator& pool = request.robust ? static_cast<exec::Evaluator&>(robust) : base;
    {
      // Under the lock, so that cancel() never reaches a pool that is gone.
      std::lock_guard lock(shared->mutex);
      shared->evaluator.store(&base);
      if (shared->cancel.load()) base.request_stop();
    }
    Observer observer(*shared);
    bool stopped = false;
    if (request.method == "demo-cho") {
      design::DemoChoSettings s;
      s.iterations = request.iterations;
      s.budget_per_iteration = request.budget;
      s.seed = request.seed;
      s.race_test = request.race_test;
      s.protocol = request.protocol;
      s.features_over = features_over;
      if (info) s.objective_direction = info->direction;
      stopped = design::demonstration_cho(arena, pool, s, &observer).stopped;
    } else {
      const design::DesignSettings s{request.budget, request.seed, info->direction, request.race_test};
      stopped = (request.method == "chocolate" ? design::design_chocolate(pool, s, &observer) : design::design_evostick(pool, s, &observer)).stopped;
    }
    {
      std::lock_guard lock(shared->mutex);
      shared->evaluator.store(nullptr);
    }
    if (stopped) status = "cancelled";
  } catch (const std::exception& e) {
    {
      std::lock_guard lock(shared->mutex);
      shared->evaluator.store(nullptr);
    }
    status = std::string("failed: ") + e.what();
  }
  std::lock_guard lock(shared->mutex);
  shared->state.running = false;
  shared->state.status = status;
}

}  // namespace

DesignRunner::~DesignRunner() {
  cancel();
  if (worker_.joinable()) worker_.join();
}

bool DesignRunner::start(const Arena& arena, const DesignRequest& request, std::string& error) {
  if (shared_ && snapshot().running) {
    error = "a design is running: cancel it first";
    return false;
  }
  Arena copy = arena;
  if (request.length_s > 0) copy.mission.length_s = request.length_s;
  error = refusal(copy, request.method);
  if (!error.empty()) return false;
  if (worker_.joinable()) worker_.join();
  shared_ = std::make_shared<Shared>();
  shared_->state.running = true;
  shared_->state.status = "running";
  shared_->state.features = design::DemoChoSettings{}.features;
  shared_->state.arena = std::make_shared<const Arena>(copy);
  worker_ = std::thread(run, shared_, std::move(copy), request);
  return true;
}

void DesignRunner::cancel() {
  if (!shared_) return;
  std::lock_guard lock(shared_->mutex);
  shared_->cancel.store(true);
  if (exec::Evaluator* e = shared_->evaluator.load()) e->request_stop();
}

DesignRunner::Snapshot DesignRunner::snapshot() const {
  if (!shared_) return {};
  std::lock_guard lock(shared_->mutex);
  return shared_->state;
}

}  // namespace sms::desktop
