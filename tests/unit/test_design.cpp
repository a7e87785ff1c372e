// The thread pool and the two objective-based design methods on the real simulator.
#include <doctest/doctest.h>

#include <algorithm>
#include <map>

#include "core/design/demo_cho_features.hpp"
#include "core/design/demonstration_cho.hpp"
#include "core/design/experiment.hpp"
#include "core/design/objective_design.hpp"
#include "core/exec/controller_text.hpp"
#include "core/exec/pseudo_reality_evaluator.hpp"
#include "core/exec/thread_pool_evaluator.hpp"
#include "core/missions/objective.hpp"
#include "core/sim/run.hpp"
#include "core/control/fsm_config.hpp"
#include "core/formats/run_cache_file.hpp"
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

TEST_CASE("robust design: each run in the pseudo-reality its seed draws, the same design for 1 and 2 threads") {
  auto target = short_aac(15);
  target.reality_model = sim::default_reality_model();
  const exec::Experiment plain{exec::ControllerKind::Pfsm, "--nstates 1 --s0 0 --rwm0 20", 9};
  exec::Experiment robust = plain;
  robust.in_pseudo_reality = true;
  exec::TargetWorker worker(target);
  // The run in a pseudo-reality is sim::run given the reality its seed draws.
  const sim::RunReality reality = exec::design_pseudo_reality(*target.reality_model, 9, target.settings.robots);
  sim::RunSettings in_reality = target.settings;
  in_reality.reality = &reality;
  const sim::CompiledArena arena(target.arena);
  auto objective = missions::make_objective("AAC", arena.arena());
  const sim::RunResult expected =
      sim::run(arena, *exec::parse_controller(plain.kind, plain.controller).factory, objective.objective.get(), 9, in_reality);
  CHECK(worker.run(robust).score == expected.score->score);
  CHECK(worker.run(robust).final_positions != worker.run(plain).final_positions);
  exec::TargetWorker no_model(short_aac(15));
  CHECK_THROWS_AS(no_model.run(robust), std::invalid_argument);

  design::DesignSettings settings;
  settings.budget = 300;
  settings.seed = 7;
  exec::ThreadPoolEvaluator one(target, 1), two(target, 2);
  exec::PseudoRealityEvaluator robust_one(one), robust_two(two);
  const auto a = design::design_chocolate(robust_one, settings, nullptr);
  const auto b = design::design_chocolate(robust_two, settings, nullptr);
  CHECK(a.best.controller == b.best.controller);
  CHECK(a.best.mean_score == b.best.mean_score);
  // The same design seed in the design model races other runs and comes elsewhere.
  const auto c = design::design_chocolate(one, settings, nullptr);
  CHECK(c.best.mean_score != a.best.mean_score);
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

design::DemoChoSettings small_demo_cho(int iterations, design::DemoChoProtocol protocol = design::DemoChoProtocol::Thesis) {
  design::DemoChoSettings settings;
  settings.protocol = protocol;
  settings.iterations = iterations;
  settings.budget_per_iteration = 120;
  settings.feature_runs = 4;
  settings.evaluation_runs = 4;
  settings.seed = 7;
  settings.objective_direction = missions::Direction::Maximise;
  return settings;
}

}  // namespace

TEST_CASE("Demonstration-Cho, thesis protocol, resumed after any iteration, or extended by more iterations, comes to the uninterrupted design") {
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

TEST_CASE("Demonstration-Cho, thesis protocol, refuses to resume events of another seed, arena or length, or without features") {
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
  design::ExperimentSettings settings;
  settings.designs = 2;
  settings.iterations = 1;
  settings.budget = 80;
  settings.seed = 4;
  target.settings.position_samples = design::experiment_position_samples(settings);
  exec::ThreadPoolEvaluator pool(target, 2);
  const auto a = design::run_experiment(target.arena, pool, settings, nullptr);
  REQUIRE(a.designs.size() == 8);
  int demo = 0;
  for (const auto& d : a.designs) {
    CHECK_FALSE(d.controller.empty());
    CHECK(d.score >= 0);
    if (design::is_demo_cho_method(d.method)) {
      ++demo;
      CHECK(d.t_curve.size() == 2);
    } else {
      CHECK(d.t_curve.empty());
    }
  }
  CHECK(demo == 4);
  const auto b = design::run_experiment(target.arena, pool, settings, nullptr);
  for (std::size_t i = 0; i < a.designs.size(); ++i) CHECK(a.designs[i].controller == b.designs[i].controller);
  Arena no_objective = target.arena;
  no_objective.mission.objective.clear();
  CHECK_THROWS_AS(design::run_experiment(no_objective, pool, settings, nullptr), std::invalid_argument);
}

namespace {

using design::DemoChoProtocol;

// The cache as it was saved after `events` of a design: written to its file format and read
// back cut where the last of them recorded.
exec::RunCache cache_after(const exec::RunCache& cache, const design::DemoChoEvent& last) {
  RunCacheCursor cursor;
  const std::string file = encode_run_cache_header(cache.scope()) + encode_run_cache_runs(cache, cursor);
  RunCacheRead read = decode_run_cache(file, static_cast<std::size_t>(last.cache_runs), cache.scope());
  REQUIRE(read.cache);
  return std::move(*read.cache);
}

// A saved design's next event, with only its t: what the end rule reads.
void add_iteration(design::DemoChoResult& r, double t) {
  design::DemoChoEvent e;
  e.iteration = static_cast<int>(r.events.size());
  e.t = t;
  r.events.push_back(e);
}

design::DemoChoSettings incremental(int iterations) {
  design::DemoChoSettings s = small_demo_cho(iterations, DemoChoProtocol::Incremental);
  s.patience = 0;  // run every iteration: the tests compare designs iteration by iteration
  return s;
}

// The same with B simulations per iteration: at a small one (300) t stalls within a few
// iterations, which the tests of what happens after a stall need.
design::DemoChoSettings incremental(int iterations, int budget) {
  design::DemoChoSettings s = incremental(iterations);
  s.budget_per_iteration = budget;
  return s;
}

}  // namespace

TEST_CASE("incremental Demonstration-Cho: the run cache serves later iterations, within each irace's budget in simulations") {
  auto target = short_aac(10);
  exec::ThreadPoolEvaluator pool(target, 2);
  const design::DemoChoSettings settings = incremental(3);
  exec::RunCache cache;
  const auto r = design::demonstration_cho(target.arena, pool, settings, nullptr, nullptr, &cache);
  REQUIRE(r.events.size() == 4);
  CHECK(r.end == design::DemoChoEnd::Iterations);
  int hits = 0, simulations = 0;
  for (const auto& e : r.events) {
    CAPTURE(e.iteration);
    hits += e.cache_hits;
    simulations += e.simulations;
    if (e.iteration > 0) CHECK(e.cache_runs > r.events[static_cast<std::size_t>(e.iteration) - 1].cache_runs);
    // An iteration's simulations, irace's, the feature runs and the scoring, stay within the budget.
    if (e.iteration > 0) CHECK(e.simulations <= settings.budget_per_iteration);
  }
  CHECK(hits > 0);
  CHECK(simulations == r.runs_used);
  CHECK(r.runs_used == static_cast<int>(cache.size()));
  CHECK(r.events.back().cache_runs == static_cast<int>(cache.size()));
  // Every design's expected features come from the same seeds: a design made again is free.
  CHECK(r.events[0].simulations == settings.feature_runs + settings.evaluation_runs);
}

TEST_CASE("an incremental budget that leaves irace nothing after the feature runs and scoring is refused, saying so") {
  auto target = short_aac(5);
  exec::ThreadPoolEvaluator pool(target, 1);
  design::DemoChoSettings settings = incremental(1);
  settings.budget_per_iteration = 40;  // 8 left for irace: not one configuration
  CHECK_THROWS_WITH_AS(design::demonstration_cho(target.arena, pool, settings, nullptr), doctest::Contains("keeps 8 of them for the design's"),
                       std::invalid_argument);
}

TEST_CASE("incremental Demonstration-Cho gives the same design with the cache off, on 1 or 2 threads") {
  auto target = short_aac(10);
  exec::ThreadPoolEvaluator one(target, 1), two(target, 2);
  design::DemoChoSettings settings = incremental(2);
  const auto served = design::demonstration_cho(target.arena, two, settings, nullptr);
  settings.serve_cached_runs = false;
  const auto simulated = design::demonstration_cho(target.arena, one, settings, nullptr);
  check_same_events(simulated.events, served.events);
  for (std::size_t i = 0; i < served.events.size(); ++i) {
    CHECK(simulated.events[i].simulations == served.events[i].simulations);
    CHECK(simulated.events[i].cache_hits == served.events[i].cache_hits);
  }
  CHECK(simulated.runs_used == served.runs_used);
  CHECK(simulated.best_design == served.best_design);
}

TEST_CASE("incremental Demonstration-Cho resumed from its saved cache comes to the uninterrupted design, with or without a restart") {
  auto target = short_aac(10);
  exec::ThreadPoolEvaluator pool(target, 2);
  for (const int patience : {3, 1}) {
    CAPTURE(patience);
    design::DemoChoSettings settings = incremental(3, 300);
    settings.patience = patience;  // 1: at this budget the design restarts within three iterations
    exec::RunCache whole_cache;
    const auto whole = design::demonstration_cho(target.arena, pool, settings, nullptr, nullptr, &whole_cache);
    REQUIRE(whole.events.size() == 4);
    for (std::size_t cut_after : {0u, 2u}) {
      CAPTURE(cut_after);
      design::DemoChoResult cut;
      for (std::size_t k = 0; k <= cut_after; ++k) design::add_event(cut, whole.events[k]);
      cut.runs_used += 23;  // runs of the irace that was cut short, lost with it
      cut.stopped = true;
      exec::RunCache cache = cache_after(whole_cache, whole.events[cut_after]);
      design::check_resumable(target.arena, pool, settings, cut, &cache);
      const auto resumed = design::demonstration_cho(target.arena, pool, settings, nullptr, &cut, &cache);
      check_same_events(resumed.events, whole.events);
      CHECK(resumed.runs_used == whole.runs_used + 23);
      CHECK(cache.size() == whole_cache.size());
      CHECK(resumed.events.back().simulations == whole.events.back().simulations);
      CHECK(resumed.events.back().cache_hits == whole.events.back().cache_hits);
    }
  }
  const design::DemoChoSettings settings = incremental(3);
  exec::RunCache whole_cache;
  const auto whole = design::demonstration_cho(target.arena, pool, settings, nullptr, nullptr, &whole_cache);
  // Without its runs, or with more than it recorded, it would not come to the same design.
  design::DemoChoResult cut;
  design::add_event(cut, whole.events[0]);
  design::add_event(cut, whole.events[1]);
  exec::RunCache empty;
  CHECK_THROWS_WITH_AS(design::demonstration_cho(target.arena, pool, settings, nullptr, &cut, &empty), doctest::Contains("run cache holds 0 runs"),
                       design::CannotResume);
  exec::RunCache more = cache_after(whole_cache, whole.events[2]);
  CHECK_THROWS_AS(design::demonstration_cho(target.arena, pool, settings, nullptr, &cut, &more), design::CannotResume);
  // Another design's runs, as many as this one's: its replay finds out.
  design::DemoChoSettings other = settings;
  other.budget_per_iteration = 150;
  exec::RunCache other_cache;
  design::demonstration_cho(target.arena, pool, other, nullptr, nullptr, &other_cache);
  REQUIRE(other_cache.size() >= static_cast<std::size_t>(whole.events[1].cache_runs));
  design::DemoChoEvent shorter = whole.events[1];
  exec::RunCache foreign = cache_after(other_cache, shorter);
  CHECK_THROWS_WITH_AS(design::check_resumable(target.arena, pool, settings, cut, &foreign), doctest::Contains("cannot resume the design"),
                       design::CannotResume);
  // A new design cannot start from runs it did not make.
  CHECK_THROWS_WITH_AS(design::demonstration_cho(target.arena, pool, settings, nullptr, nullptr, &more), doctest::Contains("empty run cache"),
                       std::invalid_argument);
}

TEST_CASE("Demonstration-Cho with features over the run: its own design, the same with the cache off, resumed from its saved cache") {
  auto target = short_aac(10);
  exec::ThreadPoolEvaluator end_only(target, 2);
  target.settings.position_samples = design::position_samples(design::FeatureTiming::Run);
  exec::ThreadPoolEvaluator pool(target, 2);
  design::DemoChoSettings settings = incremental(2);
  settings.features_over = design::FeatureTiming::Run;
  const exec::RunScope scope{"digest", 10, target.arena.mission.robots, target.settings.position_samples};
  exec::RunCache whole_cache(scope);
  const auto whole = design::demonstration_cho(target.arena, pool, settings, nullptr, nullptr, &whole_cache);
  REQUIRE(whole.events.size() == 3);
  design::DemoChoSettings at_end = settings;
  at_end.features_over = design::FeatureTiming::End;
  const auto thesis_features = design::demonstration_cho(target.arena, pool, at_end, nullptr);
  CHECK(whole.events[0].design == thesis_features.events[0].design);  // the same first draw...
  CHECK(whole.events[0].features != thesis_features.events[0].features);  // ...measured over its run
  settings.serve_cached_runs = false;
  check_same_events(design::demonstration_cho(target.arena, pool, settings, nullptr).events, whole.events);
  settings.serve_cached_runs = true;
  design::DemoChoResult cut;
  design::add_event(cut, whole.events[0]);
  design::add_event(cut, whole.events[1]);
  exec::RunCache cache = cache_after(whole_cache, whole.events[1]);
  check_same_events(design::demonstration_cho(target.arena, pool, settings, nullptr, &cut, &cache).events, whole.events);
  // Runs that kept only their end cannot give features over the run, and a cache of them is refused.
  CHECK_THROWS_WITH_AS(design::demonstration_cho(target.arena, end_only, settings, nullptr), doctest::Contains("position_samples"), std::logic_error);
  exec::RunCache end_cache({"digest", 10, target.arena.mission.robots, 1});
  CHECK_THROWS_WITH_AS(design::demonstration_cho(target.arena, pool, settings, nullptr, nullptr, &end_cache), doctest::Contains("moments"),
                       std::invalid_argument);
}

TEST_CASE("Demonstration-Cho with features over the run's second half: the runs of features over the run, measured on their later moments") {
  auto target = short_aac(10);
  target.settings.position_samples = design::position_samples(design::FeatureTiming::Late);
  exec::ThreadPoolEvaluator pool(target, 2);
  design::DemoChoSettings settings = incremental(2);
  settings.features_over = design::FeatureTiming::Late;
  exec::RunCache cache({"digest", 10, target.arena.mission.robots, target.settings.position_samples});
  const auto late = design::demonstration_cho(target.arena, pool, settings, nullptr, nullptr, &cache);
  REQUIRE(late.events.size() >= 2);
  design::DemoChoSettings over_run = settings;
  over_run.features_over = design::FeatureTiming::Run;
  const auto run = design::demonstration_cho(target.arena, pool, over_run, nullptr);
  CHECK(late.events[0].design == run.events[0].design);      // the same first draw, the same runs...
  CHECK(late.events[0].features != run.events[0].features);  // ...of which fewer moments count
  settings.serve_cached_runs = false;
  check_same_events(design::demonstration_cho(target.arena, pool, settings, nullptr).events, late.events);
}

TEST_CASE("incremental Demonstration-Cho ends when t falls no further, or reaches epsilon, and a resume with a stop passed is refused") {
  auto target = short_aac(10);
  exec::ThreadPoolEvaluator pool(target, 2);
  design::DemoChoSettings settings = incremental(6);
  settings.epsilon = 100;  // every t is below it: the design ends at PFSM_0
  const auto converged = design::demonstration_cho(target.arena, pool, settings, nullptr);
  CHECK(converged.events.size() == 1);
  CHECK(converged.end == design::DemoChoEnd::Converged);
  CHECK(converged.epsilon == 100);
  settings.epsilon.reset();
  CHECK(design::demo_cho_epsilon(target.arena, settings) > 0);  // the five demonstrations' standard error
  settings.patience = 1;
  settings.restarts = 0;  // the stop ends the design; restarts are tested below
  exec::RunCache cache;
  const auto patient = design::demonstration_cho(target.arena, pool, settings, nullptr, nullptr, &cache);
  // It ends at the first iteration whose t is not lower than the best before it, or at the cap.
  const auto& events = patient.events;
  REQUIRE(events.size() >= 2);
  for (std::size_t i = 1; i + 1 < events.size(); ++i) CHECK(events[i].t < events[i - 1].t);
  if (patient.end == design::DemoChoEnd::NoProgress) {
    CHECK_FALSE(events.back().t < events[events.size() - 2].t - 1e-9);
  } else {
    CHECK(patient.end == design::DemoChoEnd::Iterations);
    CHECK(events.size() == 7);
  }
  CHECK(patient.epsilon == design::demo_cho_epsilon(target.arena, settings));
  // Resuming a design under settings that would have ended it sooner is refused; with the same
  // ones a finished design runs nothing.
  if (events.size() >= 3) {
    design::DemoChoSettings sooner = settings;
    sooner.epsilon = (events[0].t + events[1].t) / 2;
    exec::RunCache saved = cache_after(cache, events.back());
    CHECK_THROWS_WITH_AS(design::check_resumable(target.arena, pool, sooner, patient, &saved), doctest::Contains("would have ended after iteration 1"),
                         design::CannotResume);
  }
  exec::RunCache saved = cache_after(cache, events.back());
  const auto again = design::demonstration_cho(target.arena, pool, settings, nullptr, &patient, &saved);
  check_same_events(again.events, events);
  CHECK(again.runs_used == patient.runs_used);
  CHECK(again.end == patient.end);
  CHECK(design::demo_cho_end_after(patient, settings, patient.epsilon) == patient.end);
  // A design that t stopped falling for goes on with a larger patience, as if it had never stopped.
  if (patient.end == design::DemoChoEnd::NoProgress) {
    design::DemoChoSettings longer = settings;
    longer.patience = 0;
    CHECK_FALSE(design::demo_cho_end_after(patient, longer, patient.epsilon).has_value());
    exec::RunCache kept = cache_after(cache, events.back());
    const auto extended = design::demonstration_cho(target.arena, pool, longer, nullptr, &patient, &kept);
    REQUIRE(extended.events.size() > events.size());
    CHECK(extended.events[events.size() - 1].design == events.back().design);
    CHECK(extended.end != design::DemoChoEnd::NoProgress);
  }
}

TEST_CASE("a saved design's end is judged under the settings it would go on with, its restarts too") {
  design::DemoChoResult r;
  const auto add = [&r](double t) { add_iteration(r, t); };
  for (const double t : {3.0, 1.0, 1.0, 1.0}) add(t);
  design::DemoChoSettings s;
  s.iterations = 10;
  s.patience = 2;
  s.restarts = 0;
  CHECK(design::demo_cho_end_after(r, s, 0.5) == design::DemoChoEnd::NoProgress);  // iterations 2 and 3 lowered nothing
  s.patience = 3;
  CHECK_FALSE(design::demo_cho_end_after(r, s, 0.5).has_value());
  s.patience = 0;  // never
  CHECK_FALSE(design::demo_cho_end_after(r, s, 0.5).has_value());
  CHECK(design::demo_cho_end_after(r, s, 1.0) == design::DemoChoEnd::Converged);
  s.iterations = 3;
  CHECK(design::demo_cho_end_after(r, s, 0.5) == design::DemoChoEnd::Iterations);
  s.iterations = 10;
  // Restarts: where patience would end the design a new line starts, until they are spent.
  s.patience = 2;
  s.restarts = 1;
  CHECK_FALSE(design::demo_cho_end_after(r, s, 0.5).has_value());  // iteration 3 starts a new line
  add(1.0);
  CHECK_FALSE(design::demo_cho_end_after(r, s, 0.5).has_value());  // its patience counts from iteration 3
  add(1.0);
  CHECK(design::demo_cho_end_after(r, s, 0.5) == design::DemoChoEnd::NoProgress);  // and the one restart is spent
  s.restarts = 2;
  CHECK_FALSE(design::demo_cho_end_after(r, s, 0.5).has_value());
  add(0.9);  // a lower t: the patience of the line counts from here
  add(0.9);
  s.restarts = 1;
  CHECK_FALSE(design::demo_cho_end_after(r, s, 0.5).has_value());
  add(0.9);
  CHECK(design::demo_cho_end_after(r, s, 0.5) == design::DemoChoEnd::NoProgress);
  s.restarts = 5;  // the iteration cap ends a design with restarts left
  s.iterations = static_cast<int>(r.events.size()) - 1;
  CHECK(design::demo_cho_end_after(r, s, 0.5) == design::DemoChoEnd::Iterations);
  s.restarts = 0;
  r.events.resize(4);
  // The thesis's loop knows neither stop.
  s.protocol = design::DemoChoProtocol::Thesis;
  s.iterations = 10;
  s.patience = 1;
  CHECK_FALSE(design::demo_cho_end_after(r, s, 2.0).has_value());
  add(0);
  CHECK(design::demo_cho_end_after(r, s, 0).has_value());
  CHECK(*design::demo_cho_end_after(r, s, 0) == design::DemoChoEnd::Matched);
}

TEST_CASE("a restart makes the design without restarts, then goes on with a fresh race, and a resume with more restarts extends it") {
  auto target = short_aac(10);
  exec::ThreadPoolEvaluator pool(target, 2);
  design::DemoChoSettings settings = incremental(8, 280);
  settings.patience = 1;
  settings.restarts = 0;
  exec::RunCache cache;
  const auto ended = design::demonstration_cho(target.arena, pool, settings, nullptr, nullptr, &cache);
  REQUIRE(ended.end == design::DemoChoEnd::NoProgress);  // at this budget a race brings no lower t within eight iterations
  const std::size_t stop = ended.events.size() - 1;
  settings.restarts = 1;
  exec::RunCache restarted_cache;
  const auto restarted = design::demonstration_cho(target.arena, pool, settings, nullptr, nullptr, &restarted_cache);
  REQUIRE(restarted.events.size() > stop + 1);
  for (std::size_t i = 0; i <= stop; ++i) CHECK(restarted.events[i].design == ended.events[i].design);
  CHECK(restarted.best_t <= ended.best_t);
  CHECK(design::demo_cho_end_after(restarted, settings, restarted.epsilon) == restarted.end);
  // The new line's designs join the hull, but one becomes the best design only with t lower by
  // more than epsilon than the stopped line's best: here the new line lowers t by less than the
  // demonstrations' standard error, and the stopped line's best stays; with epsilon 0 the same
  // races make the new line's lowest t the best.
  double lowest_after_stop = ended.best_t;
  for (std::size_t i = stop + 1; i < restarted.events.size(); ++i) lowest_after_stop = std::min(lowest_after_stop, restarted.events[i].t);
  REQUIRE(lowest_after_stop < ended.best_t);  // at this budget the new line lowers t,
  REQUIRE(lowest_after_stop > ended.best_t - restarted.epsilon);  // by less than epsilon
  CHECK(restarted.best_design == ended.best_design);
  CHECK(restarted.best_t == ended.best_t);
  design::DemoChoSettings exact = settings;
  exact.epsilon = 0;
  const auto any_lower = design::demonstration_cho(target.arena, pool, exact, nullptr);
  REQUIRE(any_lower.events.size() == restarted.events.size());
  for (std::size_t i = 0; i < any_lower.events.size(); ++i) CHECK(any_lower.events[i].design == restarted.events[i].design);
  // With epsilon 0 the best design is the one closest to the demonstrations on its own
  // (docs/design.md, "The best design"), wherever it is; here an early one.
  const Eigen::VectorXd expert = design::mean_features(design::demonstration_features(target.arena, exact.features));
  std::size_t closest = 0;
  const auto distance = [&](std::size_t i) { return (expert - Eigen::Map<const Eigen::VectorXd>(any_lower.events[i].features.data(), expert.size())).norm(); };
  for (std::size_t i = 1; i < any_lower.events.size(); ++i)
    if (distance(i) < distance(closest)) closest = i;
  CHECK(design::best_iteration(any_lower.events, any_lower.best_design) == closest);
  CHECK(any_lower.best_t == any_lower.events[closest].t);
  // The race after the stop samples uniformly alone: it is not the race that a design with more
  // patience continues there.
  design::DemoChoSettings patient = settings;
  patient.restarts = 0;
  patient.patience = 2;
  const auto continued = design::demonstration_cho(target.arena, pool, patient, nullptr);
  REQUIRE(continued.events.size() > stop + 1);
  CHECK(continued.events[stop].design == restarted.events[stop].design);
  CHECK(continued.events[stop + 1].design != restarted.events[stop + 1].design);
  // The ended design, resumed with a restart, comes to the restarted one.
  exec::RunCache saved = cache_after(cache, ended.events.back());
  const auto extended = design::demonstration_cho(target.arena, pool, settings, nullptr, &ended, &saved);
  check_same_events(extended.events, restarted.events);
  CHECK(extended.runs_used == restarted.runs_used);
  // Resuming the restarted design without restarts is refused: it would have ended at the stop.
  design::DemoChoSettings none = settings;
  none.restarts = 0;
  exec::RunCache restarted_saved = cache_after(restarted_cache, restarted.events.back());
  const std::string sooner = "would have ended after iteration " + std::to_string(stop);
  CHECK_THROWS_WITH_AS(design::check_resumable(target.arena, pool, none, restarted, &restarted_saved), doctest::Contains(sooner.c_str()),
                       design::CannotResume);
}

TEST_CASE("each protocol's default timing: the thesis's at the end, the incremental one's by when the demonstrations hold") {
  using design::DemoChoProtocol, design::FeatureTiming;
  CHECK(design::default_features_over(DemoChoProtocol::Thesis, DemonstrationHold::Throughout) == FeatureTiming::End);
  CHECK(design::default_features_over(DemoChoProtocol::Thesis, DemonstrationHold::AtTheEnd) == FeatureTiming::End);
  CHECK(design::default_features_over(DemoChoProtocol::Incremental, DemonstrationHold::Throughout) == FeatureTiming::Run);
  CHECK(design::default_features_over(DemoChoProtocol::Incremental, DemonstrationHold::AtTheEnd) == FeatureTiming::Late);
  for (const auto h : {DemonstrationHold::Throughout, DemonstrationHold::AtTheEnd})
    CHECK(demonstration_hold_named(demonstration_hold_name(h)) == h);
  CHECK_FALSE(demonstration_hold_named("sometimes"));
}

TEST_CASE("Demonstration-Cho's protocol and end names read back") {
  for (const auto p : {design::DemoChoProtocol::Incremental, design::DemoChoProtocol::Thesis})
    CHECK(design::demo_cho_protocol_named(design::demo_cho_protocol_name(p)) == p);
  for (const auto e : {design::DemoChoEnd::Iterations, design::DemoChoEnd::Matched, design::DemoChoEnd::Converged, design::DemoChoEnd::NoProgress,
                       design::DemoChoEnd::Budget, design::DemoChoEnd::Stopped})
    CHECK(design::demo_cho_end_named(design::demo_cho_end_name(e)) == e);
  CHECK_FALSE(design::demo_cho_protocol_named("warm"));
  CHECK(design::demonstration_standard_error({Eigen::VectorXd::Ones(3)}) == 0);
  Eigen::VectorXd a(2), b(2);
  a << 0, 0;
  b << 3, 4;
  CHECK(design::demonstration_standard_error({a, b}) == doctest::Approx(2.5));  // sqrt((6.25 + 6.25) / 2)
}
