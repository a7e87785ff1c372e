// The thread pool and the two objective-based design methods on the real simulator.
#include <doctest/doctest.h>

#include <algorithm>

#include "core/design/demonstration_cho.hpp"
#include "core/design/experiment.hpp"
#include "core/design/objective_design.hpp"
#include "core/exec/thread_pool_evaluator.hpp"
#include "core/formats/fsm_config.hpp"
#include "test_support.hpp"

using namespace sms;
using sms::test::short_aac;

TEST_CASE("the thread pool returns results in the batch's order, the same for 1, 2 and 8 threads") {
  const auto target = short_aac(10);
  std::vector<exec::Experiment> batch;
  for (std::uint64_t seed = 1; seed <= 24; ++seed)
    batch.push_back({exec::ControllerKind::Pfsm, seed % 2 ? "--nstates 1 --s0 0 --rwm0 10" : "--nstates 1 --s0 2", seed});
  std::vector<std::vector<exec::Outcome>> results;
  for (int threads : {1, 2, 8}) {
    exec::ThreadPoolEvaluator pool(target, threads);
    CHECK(pool.parallelism() == threads);
    results.push_back(pool.evaluate(batch));
    CHECK(pool.evaluate(batch).front().score == results.back().front().score);  // and again
  }
  for (std::size_t i = 0; i < batch.size(); ++i) {
    CHECK(results[0][i].score == results[1][i].score);
    CHECK(results[0][i].score == results[2][i].score);
    CHECK(results[0][i].final_positions == results[2][i].final_positions);
  }
}

TEST_CASE("the thread pool reports a bad controller and a stop") {
  const auto target = short_aac(1);
  exec::ThreadPoolEvaluator pool(target, 2);
  CHECK_THROWS_AS(pool.evaluate({{exec::ControllerKind::Pfsm, "--nstates 1 --s0 9", 1}}), std::invalid_argument);
  CHECK(pool.evaluate({{exec::ControllerKind::Pfsm, "--nstates 1 --s0 1", 1}}).size() == 1);  // still usable
  pool.request_stop();
  CHECK_THROWS_AS(pool.evaluate({{exec::ControllerKind::Pfsm, "--nstates 1 --s0 1", 1}}), exec::Cancelled);
  exec::SimulationTarget bad = target;
  bad.objective = "Nope";
  CHECK_THROWS_AS(exec::ThreadPoolEvaluator(bad, 1), std::invalid_argument);
}

TEST_CASE("Objective-Cho: a small design is valid, within budget, and the same for 1 and 2 threads") {
  const auto target = short_aac(15);
  design::DesignSettings settings;
  settings.budget = 300;
  settings.seed = 7;
  exec::ThreadPoolEvaluator one(target, 1), two(target, 2);
  const auto a = design::design_chocolate(one, settings, nullptr);
  const auto b = design::design_chocolate(two, settings, nullptr);
  CHECK(a.best.controller == b.best.controller);
  CHECK(a.best.mean_score == b.best.mean_score);
  CHECK(a.budget_used <= 300);
  CHECK_FALSE(parse_fsm_config(a.best.controller).error);
  CHECK_FALSE(a.history.empty());
  CHECK(a.history.back().elites.front().controller == a.best.controller);
}

TEST_CASE("Objective-Evo: generations of shared seeds, elites kept, deterministic") {
  const auto target = short_aac(10);
  design::DesignSettings settings;
  settings.budget = 400;  // below one full generation: 40 individuals x 10 runs
  settings.seed = 3;
  exec::ThreadPoolEvaluator pool(target, 2);
  const auto a = design::design_evostick(pool, settings, nullptr);
  const auto b = design::design_evostick(pool, settings, nullptr);
  CHECK(a.best.controller == b.best.controller);
  CHECK(a.budget_used == 400);
  CHECK(a.history.size() == 1);
  CHECK(a.kind == exec::ControllerKind::Evostick);
  settings.budget = 2000;
  const auto c = design::design_evostick(pool, settings, nullptr);
  CHECK(c.history.size() == 2);
  CHECK(c.history[1].budget_used == 2000);
  CHECK(c.history[1].elites.size() == 20);
}

TEST_CASE("Demonstration-Cho: one event per iteration, the best t never rises, the true score is reported") {
  auto target = short_aac(10);
  exec::ThreadPoolEvaluator pool(target, 2);
  design::DemoChoSettings settings;
  settings.iterations = 2;
  settings.budget_per_iteration = 120;
  settings.feature_runs = 4;
  settings.evaluation_runs = 4;
  settings.seed = 5;
  settings.objective_direction = missions::Direction::Maximise;
  const auto a = design::demonstration_cho(target.arena, pool, settings, nullptr);
  REQUIRE(a.events.size() == 3);
  for (std::size_t i = 0; i < a.events.size(); ++i) {
    CHECK(a.events[i].iteration == static_cast<int>(i));
    CHECK(a.events[i].t >= 0);
    CHECK(a.events[i].w_norm == doctest::Approx(a.events[i].t > 0 ? 1.0 : 0.0));
    CHECK_FALSE(parse_fsm_config(a.events[i].design).error);
    if (i > 0) CHECK(a.events[i].best_t <= a.events[i - 1].best_t);
    CHECK(a.events[i].best_true_score.has_value());
  }
  CHECK(a.best_design == a.events.back().best_design);
  CHECK(a.runs_used >= 3 * 4 + 4);  // features of 3 designs and at least one held-out evaluation
  CHECK(a.runs_used <= 3 * 4 + 2 * 120 + 3 * 4);
  const auto b = design::demonstration_cho(target.arena, pool, settings, nullptr);
  CHECK(b.best_design == a.best_design);
  CHECK(b.best_t == a.best_t);
}

namespace {

void check_same_events(const std::vector<design::DemoChoEvent>& a, const std::vector<design::DemoChoEvent>& b) {
  REQUIRE(a.size() == b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    CAPTURE(i);
    CHECK(a[i].iteration == b[i].iteration);
    CHECK(a[i].design == b[i].design);
    CHECK(a[i].t == b[i].t);
    CHECK(a[i].best_design == b[i].best_design);
    CHECK(a[i].best_t == b[i].best_t);
    CHECK(a[i].best_true_score == b[i].best_true_score);
    CHECK(a[i].features == b[i].features);
  }
}

design::DemoChoSettings small_demo_cho(int iterations) {
  design::DemoChoSettings settings;
  settings.iterations = iterations;
  settings.budget_per_iteration = 120;
  settings.feature_runs = 4;
  settings.evaluation_runs = 4;
  settings.seed = 7;
  settings.objective_direction = missions::Direction::Maximise;
  return settings;
}

}  // namespace

TEST_CASE("Demonstration-Cho resumed after any iteration, or extended by more iterations, comes to the uninterrupted design") {
  auto target = short_aac(10);
  exec::ThreadPoolEvaluator pool(target, 2);
  const design::DemoChoSettings settings = small_demo_cho(2);
  const auto whole = design::demonstration_cho(target.arena, pool, settings, nullptr);
  REQUIRE(whole.events.size() == 3);
  CHECK(whole.events[1].features.size() == whole.events[0].features.size());
  CHECK_FALSE(whole.events[0].features.empty());
  // Cut after iteration 0, with 37 runs of the next irace lost: the rest is run again.
  design::DemoChoResult cut;
  cut.events.assign(whole.events.begin(), whole.events.begin() + 1);
  cut.runs_used = whole.events[0].runs_used + 37;
  cut.stopped = true;
  const auto resumed = design::demonstration_cho(target.arena, pool, settings, nullptr, &cut);
  check_same_events(resumed.events, whole.events);
  CHECK(resumed.best_design == whole.best_design);
  CHECK(resumed.best_t == whole.best_t);
  CHECK(resumed.best_true_score == whole.best_true_score);
  CHECK(resumed.runs_used == whole.runs_used + 37);
  CHECK_FALSE(resumed.stopped);
  // A finished design of one iteration, extended to two.
  const auto shorter = design::demonstration_cho(target.arena, pool, small_demo_cho(1), nullptr);
  check_same_events(shorter.events, {whole.events.begin(), whole.events.begin() + 2});
  const auto extended = design::demonstration_cho(target.arena, pool, settings, nullptr, &shorter);
  check_same_events(extended.events, whole.events);
  CHECK(extended.runs_used == whole.runs_used);
  // Resuming a finished design runs nothing.
  const auto again = design::demonstration_cho(target.arena, pool, settings, nullptr, &whole);
  check_same_events(again.events, whole.events);
  CHECK(again.runs_used == whole.runs_used);
}

TEST_CASE("Demonstration-Cho refuses to resume events of another seed, arena or length, or without features") {
  auto target = short_aac(10);
  exec::ThreadPoolEvaluator pool(target, 2);
  const design::DemoChoSettings settings = small_demo_cho(1);
  const auto earlier = design::demonstration_cho(target.arena, pool, settings, nullptr);
  const auto refused = [&](const design::DemoChoSettings& s, const design::DemoChoResult& r, const char* why) {
    CAPTURE(why);
    CHECK_THROWS_WITH_AS(design::demonstration_cho(target.arena, pool, s, nullptr, &r), doctest::Contains(why), design::CannotResume);
  };
  design::DemoChoSettings other_seed = settings;
  other_seed.seed = 8;
  refused(other_seed, earlier, "not the one seed 8 draws");
  design::DemoChoResult moved = earlier;
  moved.events[0].features[0] += 0.25;
  refused(settings, moved, "iteration 0's t");
  design::DemoChoResult old = earlier;
  for (auto& e : old.events) e.features.clear();
  refused(settings, old, "did not record them");
  design::DemoChoSettings fewer = settings;
  fewer.iterations = 0;
  refused(fewer, earlier, "more than the 0 asked for");
  refused(settings, design::DemoChoResult{}, "no iteration");
  design::DemoChoResult renumbered = earlier;
  renumbered.events[0].iteration = 1;
  refused(settings, renumbered, "its event 0 is iteration 1");
}

TEST_CASE("Demonstration-Cho refuses an arena without demonstrations or with a demonstration of another size") {
  auto target = short_aac(5);
  exec::ThreadPoolEvaluator pool(target, 1);
  Arena none = target.arena;
  none.demonstrations.clear();
  CHECK_THROWS_WITH_AS(design::demonstration_cho(none, pool, {}, nullptr), doctest::Contains("no demonstration"), std::invalid_argument);
  Arena fewer = target.arena;
  fewer.demonstrations[2].robots.pop_back();
  CHECK_THROWS_WITH_AS(design::demonstration_cho(fewer, pool, {}, nullptr), doctest::Contains("places 19 robots but the mission uses 20"),
                       std::invalid_argument);
}

TEST_CASE("the experiment: K designs per method, each scored, with the Demonstration-Cho t-curves") {
  auto target = short_aac(5);
  exec::ThreadPoolEvaluator pool(target, 2);
  design::ExperimentSettings settings;
  settings.designs = 2;
  settings.iterations = 1;
  settings.budget = 60;
  settings.seed = 4;
  const auto a = design::run_experiment(target.arena, pool, settings, nullptr);
  REQUIRE(a.designs.size() == 6);
  int demo = 0;
  for (const auto& d : a.designs) {
    CHECK_FALSE(d.controller.empty());
    CHECK(d.score >= 0);
    if (d.method == "demo-cho") {
      ++demo;
      CHECK(d.t_curve.size() == 2);
    } else {
      CHECK(d.t_curve.empty());
    }
  }
  CHECK(demo == 2);
  const auto b = design::run_experiment(target.arena, pool, settings, nullptr);
  for (std::size_t i = 0; i < a.designs.size(); ++i) CHECK(a.designs[i].controller == b.designs[i].controller);
  Arena no_objective = target.arena;
  no_objective.mission.objective.clear();
  CHECK_THROWS_AS(design::run_experiment(no_objective, pool, settings, nullptr), std::invalid_argument);
}
