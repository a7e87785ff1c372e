#include "core/design/demonstration_cho.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/design/chocolate_grammar.hpp"
#include "core/design/irace.hpp"
#include "core/design/min_norm_point.hpp"
#include "core/random/rng.hpp"

namespace sms::design {

namespace {

std::vector<Vec2> positions_of(const Demonstration& d) {
  std::vector<Vec2> p;
  for (const RobotPose& r : d.robots) p.push_back(r.position);
  return p;
}

class Loop {
 public:
  Loop(const Arena& arena, exec::Evaluator& evaluator, const DemoChoSettings& settings, DemoChoObserver* observer)
      : arena_(arena), evaluator_(evaluator), s_(settings), observer_(observer), rng_(settings.seed),
        map_(arena, settings.features, arena.demonstrations.empty() ? std::vector<Vec2>{} : positions_of(arena.demonstrations[0])) {
    if (arena.demonstrations.empty()) throw std::invalid_argument("the arena has no demonstration: place robots and save one first");
    for (std::size_t k = 0; k < arena.demonstrations.size(); ++k) {
      const auto& d = arena.demonstrations[k];
      if (static_cast<int>(d.robots.size()) != arena.mission.robots)
        throw std::invalid_argument("demonstration " + std::to_string(k + 1) + " ('" + d.name + "') places " +
                                    std::to_string(d.robots.size()) + " robots but the mission uses " +
                                    std::to_string(arena.mission.robots) + ": every demonstration must place them all");
    }
    std::vector<Eigen::VectorXd> demos;
    for (const auto& d : arena.demonstrations) demos.push_back(map_.features(positions_of(d)));
    expert_ = mean_features(demos);
    planned_ = s_.iterations * (s_.budget_per_iteration + s_.feature_runs) + s_.feature_runs;
  }

  DemoChoResult run(const DemoChoResult* earlier) {
    DemoChoResult result;
    try {
      const std::string first = to_fsm_config(uniform_configuration(chocolate_space(), rng_));
      int i = 0;
      MaxMargin margin = earlier ? restore(*earlier, first, result) : add_design(0, first, result);
      if (earlier) i = earlier->events.back().iteration;
      while (i < s_.iterations && margin.t != 0) {  // t = 0: the expert is matched, w undefined
        const std::string next = improve(margin.w, i);
        margin = add_design(++i, next, result);
      }
      // irace may end short of its budget, and t = 0 ends the loop early: the plan shrinks to what was used.
      if (observer_) observer_->on_progress(used_, used_);
    } catch (const exec::Cancelled&) {
      result.stopped = true;
    }
    result.runs_used = used_;
    return result;
  }

  void check(const DemoChoResult& earlier) {
    DemoChoResult scratch;
    restore(earlier, to_fsm_config(uniform_configuration(chocolate_space(), rng_)), scratch);
  }

 private:
  // PFSM_i joins the designs: its features, the new margin, the best design so far, the event.
  MaxMargin add_design(int i, const std::string& design, DemoChoResult& result) {
    generated_.push_back(expected_features(design));
    MaxMargin margin = max_margin(expert_, generated_);
    DemoChoEvent event{i, margin.t, margin.w.norm(), design, {}, 0, {}, 0, {}};
    if (result.best_design.empty() || margin.t < result.best_t) {
      result.best_design = design;
      result.best_t = margin.t;
      if (s_.objective_direction) result.best_true_score = true_score(design);
    }
    event.best_design = result.best_design;
    event.best_t = result.best_t;
    event.best_true_score = result.best_true_score;
    event.runs_used = used_;
    event.features.assign(generated_.back().begin(), generated_.back().end());
    result.events.push_back(event);
    if (observer_) observer_->on_event(event);
    return margin;
  }

  // Takes back the designs of an earlier run as if this run had made them: their features, the
  // random draws that made them, the best so far. Each margin is worked out again, so events that
  // another arena, seed or feature kind made are refused. Returns the last margin.
  MaxMargin restore(const DemoChoResult& earlier, const std::string& first, DemoChoResult& result) {
    if (earlier.events.empty()) refuse("it has no iteration to go on from");
    if (earlier.events.front().design != first)
      refuse("its first design is not the one seed " + std::to_string(s_.seed) + " draws (it was made with another seed)");
    if (earlier.events.back().iteration > s_.iterations)
      refuse("it has " + std::to_string(earlier.events.back().iteration) + " iterations, more than the " +
             std::to_string(s_.iterations) + " asked for");
    MaxMargin margin;
    for (std::size_t k = 0; k < earlier.events.size(); ++k) margin = take_back(k, earlier.events[k], result);
    used_ = earlier.runs_used;
    planned_ = used_ + (s_.iterations - earlier.events.back().iteration) * (s_.budget_per_iteration + s_.feature_runs);
    if (observer_) observer_->on_progress(used_, planned_);
    return margin;
  }

  // Event k of an earlier run, checked against what this run would have made of it.
  MaxMargin take_back(std::size_t k, const DemoChoEvent& e, DemoChoResult& result) {
    const std::string which = "iteration " + std::to_string(k);
    if (e.iteration != static_cast<int>(k)) refuse("its event " + std::to_string(k) + " is iteration " + std::to_string(e.iteration));
    if (e.features.size() != static_cast<std::size_t>(expert_.size()))
      refuse(which + " has " + std::to_string(e.features.size()) + " features where this arena's demonstrations have " +
             std::to_string(expert_.size()) + (e.features.empty() ? " (written by a studio that did not record them)" : ""));
    for (int r = 0; r < s_.feature_runs; ++r) rng_.next();  // the seeds of the design's feature runs
    generated_.push_back(Eigen::Map<const Eigen::VectorXd>(e.features.data(), expert_.size()));
    MaxMargin margin = max_margin(expert_, generated_);
    if (std::abs(margin.t - e.t) > 1e-9 * std::max(1.0, std::abs(e.t)))
      refuse(which + "'s t (" + std::to_string(e.t) + ") does not follow from its features and this arena's demonstrations (" +
             std::to_string(margin.t) + "): it was made on another arena or with other features");
    if (result.best_design.empty() || margin.t < result.best_t) {
      result.best_design = e.design;
      result.best_t = margin.t;
      result.best_true_score = e.best_true_score;
    }
    if (e.best_design != result.best_design) refuse(which + "'s best design is not the lowest-t design so far");
    result.events.push_back(e);
    return margin;
  }

  [[noreturn]] static void refuse(const std::string& why) { throw CannotResume("cannot resume the design: " + why); }

  Eigen::VectorXd expected_features(const std::string& design) {
    std::vector<exec::Experiment> batch;
    for (int r = 0; r < s_.feature_runs; ++r) batch.push_back({exec::ControllerKind::Pfsm, design, rng_.next() >> 1});
    std::vector<Eigen::VectorXd> runs;
    for (const auto& o : evaluate(batch)) runs.push_back(map_.features(o.final_positions));
    return mean_features(runs);
  }

  double true_score(const std::string& design) {
    // Scoring on the objective is not part of the design's plan (it happens only when the best
    // design changes): the plan grows by its runs, so progress never passes 100%.
    planned_ += s_.evaluation_runs;
    std::vector<exec::Experiment> batch;
    for (int r = 0; r < s_.evaluation_runs; ++r) batch.push_back({exec::ControllerKind::Pfsm, design, 0x7000000000000000ULL + static_cast<std::uint64_t>(r)});
    double sum = 0;
    for (const auto& o : evaluate(batch)) sum += o.score;
    return sum / s_.evaluation_runs;
  }

  // irace on the reward w . phi(final state): its cost is the reward negated.
  std::string improve(const Eigen::VectorXd& w, int iteration) {
    const BatchCost cost = [&](const std::vector<CostQuery>& queries) {
      std::vector<exec::Experiment> batch;
      for (const CostQuery& q : queries) batch.push_back({exec::ControllerKind::Pfsm, to_fsm_config(*q.configuration), q.instance_seed});
      std::vector<double> costs;
      for (const auto& o : evaluate(batch)) costs.push_back(-w.dot(map_.features(o.final_positions)));
      return costs;
    };
    IraceSettings irace;
    irace.budget = s_.budget_per_iteration;
    irace.seed = s_.seed * 1000003ULL + static_cast<std::uint64_t>(iteration) + 1;
    irace.test = s_.race_test;
    const IraceResult r = run_irace(chocolate_space(), cost, irace, nullptr);
    if (r.stopped) throw exec::Cancelled();
    if (r.best.configuration.empty())
      throw std::invalid_argument("a budget of " + std::to_string(s_.budget_per_iteration) +
                                  " runs per iteration is too small for irace over the Chocolate grammar");
    return to_fsm_config(r.best.configuration);
  }

  std::vector<exec::Outcome> evaluate(const std::vector<exec::Experiment>& batch) {
    auto outcomes = evaluator_.evaluate(batch);
    used_ += static_cast<int>(batch.size());
    if (observer_) observer_->on_progress(used_, planned_);
    return outcomes;
  }

  const Arena& arena_;
  exec::Evaluator& evaluator_;
  DemoChoSettings s_;
  DemoChoObserver* observer_;
  Rng rng_;
  FeatureMap map_;
  Eigen::VectorXd expert_;
  std::vector<Eigen::VectorXd> generated_;
  int used_ = 0;
  int planned_ = 0;
};

}  // namespace

DemoChoResult demonstration_cho(const Arena& arena, exec::Evaluator& evaluator, const DemoChoSettings& settings,
                                DemoChoObserver* observer, const DemoChoResult* earlier) {
  return Loop(arena, evaluator, settings, observer).run(earlier);
}

void add_event(DemoChoResult& result, const DemoChoEvent& event) {
  result.events.push_back(event);
  result.best_design = event.best_design;
  result.best_t = event.best_t;
  result.best_true_score = event.best_true_score;
  result.runs_used = event.runs_used;
}

void check_resumable(const Arena& arena, exec::Evaluator& evaluator, const DemoChoSettings& settings, const DemoChoResult& earlier) {
  Loop(arena, evaluator, settings, nullptr).check(earlier);
}

}  // namespace sms::design
