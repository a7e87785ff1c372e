#include "core/design/objective_design.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <string>

#include "core/control/evostick.hpp"
#include "core/design/chocolate_grammar.hpp"
#include "core/design/irace.hpp"
#include "core/random/rng.hpp"

namespace sms::design {

namespace {

// The optimisers minimise; scores are turned into costs and back at this boundary.
double sign_of(missions::Direction d) { return d == missions::Direction::Maximise ? -1.0 : 1.0; }

class IraceToDesign final : public IraceObserver {
 public:
  IraceToDesign(DesignObserver* observer, double sign, DesignResult& result) : observer_(observer), sign_(sign), result_(result) {}
  void on_experiments(int used, int budget) override {
    if (observer_) observer_->on_progress(used, budget);
  }
  void on_iteration(const IterationReport& report) override {
    DesignIteration it{report.iteration, report.budget_used, {}};
    for (const EliteReport& e : report.elites) it.elites.push_back({to_fsm_config(e.configuration), sign_ * e.mean_cost, e.instances});
    result_.history.push_back(it);
    if (observer_) observer_->on_iteration(it);
  }

 private:
  DesignObserver* observer_;
  double sign_;
  DesignResult& result_;
};

}  // namespace

DesignResult design_chocolate(exec::Evaluator& evaluator, const DesignSettings& settings, DesignObserver* observer) {
  DesignResult result;
  result.method = "chocolate";
  result.race_test = settings.race_test;
  result.budget = settings.budget;
  const double sign = sign_of(settings.direction);
  const BatchCost cost = [&](const std::vector<CostQuery>& queries) {
    std::vector<exec::Experiment> batch;
    for (const CostQuery& q : queries) batch.push_back({exec::ControllerKind::Pfsm, to_fsm_config(*q.configuration), q.instance_seed});
    const auto outcomes = evaluator.evaluate(batch);
    std::vector<double> costs;
    for (const auto& o : outcomes) costs.push_back(sign * o.score);
    return costs;
  };
  IraceSettings irace;
  irace.budget = settings.budget;
  irace.seed = settings.seed;
  irace.test = settings.race_test;
  IraceToDesign bridge(observer, sign, result);
  const IraceResult r = run_irace(chocolate_space(), cost, irace, &bridge);
  if (r.best.configuration.empty() && !r.stopped)
    throw std::invalid_argument("a budget of " + std::to_string(settings.budget) +
                                " runs is too small for irace over the Chocolate grammar's 133 parameters");
  result.budget_used = r.budget_used;
  result.stopped = r.stopped;
  // irace may end a little short of its budget: the plan shrinks to what it used.
  if (observer && !r.stopped) observer->on_progress(r.budget_used, r.budget_used);
  if (!r.best.configuration.empty()) result.best = {to_fsm_config(r.best.configuration), sign * r.best.mean_cost, r.best.instances};
  return result;
}

namespace {

struct Individual {
  control::EvostickWeights weights{};
  double fitness = 0;  // mean score
};

control::EvostickWeights random_weights(Rng& rng) {
  control::EvostickWeights w{};
  for (double& v : w) v = rng.uniform(-control::kEvostickWeightLimit, control::kEvostickWeightLimit);
  return w;
}

control::EvostickWeights mutated(const control::EvostickWeights& parent, Rng& rng) {
  control::EvostickWeights w = parent;
  for (double& v : w) v = std::clamp(v + rng.normal(0, kEvostickMutation), -control::kEvostickWeightLimit, control::kEvostickWeightLimit);
  return w;
}

}  // namespace

DesignResult design_evostick(exec::Evaluator& evaluator, const DesignSettings& settings, DesignObserver* observer) {
  DesignResult result;
  result.method = "evostick";
  result.kind = exec::ControllerKind::Evostick;
  result.budget = settings.budget;
  const int runs = kEvostickRunsPerIndividual;
  const int population = std::clamp(settings.budget / runs, 2, kEvostickPopulation);
  const int generations = std::max(1, settings.budget / (population * runs));
  const int elites = std::max(1, static_cast<int>(population * kEvostickEliteShare));
  const bool maximise = settings.direction == missions::Direction::Maximise;
  Rng rng(settings.seed);
  std::vector<Individual> people(static_cast<std::size_t>(population));
  for (Individual& p : people) p.weights = random_weights(rng);
  try {
    for (int generation = 1; generation <= generations; ++generation) {
      std::vector<std::uint64_t> seeds;
      for (int k = 0; k < runs; ++k) seeds.push_back(rng.next() >> 1);
      std::vector<exec::Experiment> batch;
      for (const Individual& p : people)
        for (std::uint64_t seed : seeds) batch.push_back({exec::ControllerKind::Evostick, control::write_evostick_weights(p.weights), seed});
      const auto outcomes = evaluator.evaluate(batch);
      for (std::size_t i = 0; i < people.size(); ++i) {
        double sum = 0;
        for (int k = 0; k < runs; ++k) sum += outcomes[i * static_cast<std::size_t>(runs) + static_cast<std::size_t>(k)].score;
        people[i].fitness = sum / runs;
      }
      std::stable_sort(people.begin(), people.end(), [&](const Individual& a, const Individual& b) {
        return maximise ? a.fitness > b.fitness : a.fitness < b.fitness;
      });
      result.budget_used += static_cast<int>(batch.size());
      result.best = {control::write_evostick_weights(people[0].weights), people[0].fitness, runs};
      DesignIteration it{generation, result.budget_used, {}};
      for (int e = 0; e < elites; ++e)
        it.elites.push_back({control::write_evostick_weights(people[static_cast<std::size_t>(e)].weights), people[static_cast<std::size_t>(e)].fitness, runs});
      result.history.push_back(it);
      if (observer) {
        observer->on_progress(result.budget_used, settings.budget);
        observer->on_iteration(it);
      }
      if (generation == generations) break;
      for (std::size_t i = static_cast<std::size_t>(elites); i < people.size(); ++i)
        people[i].weights = mutated(people[rng.below(static_cast<std::uint64_t>(elites))].weights, rng);
    }
    // Whole generations may not fill the budget: the plan shrinks to what was used.
    if (observer) observer->on_progress(result.budget_used, result.budget_used);
  } catch (const exec::Cancelled&) {
    result.stopped = true;
  }
  return result;
}

}  // namespace sms::design
