#include "core/design/experiment.hpp"

#include <stdexcept>

#include "core/design/demonstration_cho.hpp"
#include "core/design/objective_design.hpp"
#include "core/missions/catalog.hpp"

namespace sms::design {

namespace {

double evaluate(exec::Evaluator& evaluator, exec::ControllerKind kind, const std::string& controller, int runs, std::uint64_t seed) {
  std::vector<exec::Experiment> batch;
  for (int r = 0; r < runs; ++r) batch.push_back({kind, controller, 0x6000000000000000ULL + seed * 1000 + static_cast<std::uint64_t>(r)});
  double sum = 0;
  for (const auto& o : evaluator.evaluate(batch)) sum += o.score;
  return sum / runs;
}

}  // namespace

ExperimentResult run_experiment(const Arena& arena, exec::Evaluator& evaluator, const ExperimentSettings& s,
                                ExperimentProgress* progress) {
  const missions::ObjectiveInfo* info = missions::find_objective(arena.mission.objective);
  if (!info) throw std::invalid_argument("the experiment scores designs on the mission's objective, and the arena names none");
  if (arena.demonstrations.empty()) throw std::invalid_argument("the arena has no demonstration for Demonstration-Cho");
  ExperimentResult result;
  const int total = 3 * s.designs;
  try {
    for (int k = 1; k <= s.designs; ++k) {
      const std::uint64_t seed = s.seed * 1000 + static_cast<std::uint64_t>(k);
      DemoChoSettings demo;
      demo.iterations = s.iterations;
      demo.budget_per_iteration = s.budget;
      demo.features = s.features;
      demo.seed = seed;
      const DemoChoResult d = demonstration_cho(arena, evaluator, demo, nullptr);
      if (d.stopped) throw exec::Cancelled();
      DesignOutcome outcome{"demo-cho", k, seed, d.best_design, 0, {}};
      for (const auto& e : d.events) outcome.t_curve.push_back(e.t);
      outcome.score = evaluate(evaluator, exec::ControllerKind::Pfsm, d.best_design, s.evaluation_runs, seed);
      result.designs.push_back(outcome);
      if (progress) progress->on_design(result.designs.back(), static_cast<int>(result.designs.size()), total);

      const DesignSettings objective{s.budget, seed, info->direction};
      for (const char* method : {"chocolate", "evostick"}) {
        const DesignResult r = std::string(method) == "chocolate" ? design_chocolate(evaluator, objective, nullptr)
                                                                  : design_evostick(evaluator, objective, nullptr);
        if (r.stopped) throw exec::Cancelled();
        DesignOutcome o{method, k, seed, r.best.controller, 0, {}};
        o.score = evaluate(evaluator, r.kind, r.best.controller, s.evaluation_runs, seed);
        result.designs.push_back(o);
        if (progress) progress->on_design(result.designs.back(), static_cast<int>(result.designs.size()), total);
      }
    }
  } catch (const exec::Cancelled&) {
    result.stopped = true;
  }
  return result;
}

}  // namespace sms::design
