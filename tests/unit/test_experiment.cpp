// The experiment protocol taken up again from designs done before, its progress, and
// experiment.json read back.
#include <doctest/doctest.h>

#include <cmath>

#include "core/design/experiment.hpp"
#include "core/design/retired_settings.hpp"
#include "core/design/held_out.hpp"
#include "core/exec/thread_pool_evaluator.hpp"
#include "core/formats/experiment_files.hpp"
#include "core/formats/number_text.hpp"
#include "test_support.hpp"

using namespace sms;
using sms::test::short_aac;

namespace {

design::ExperimentSettings tiny() {
  design::ExperimentSettings s;
  s.designs = 2;
  s.iterations = 1;
  s.budget = 80;
  s.seed = 7;
  return s;
}

// The short AAC the experiment's Demonstration-Cho methods can run on: its runs keep the
// moments features over the run need.
exec::SimulationTarget experiment_target(const design::ExperimentSettings& s) {
  auto target = short_aac(5);
  target.settings.position_samples = design::experiment_position_samples(s);
  return target;
}

class Recorder final : public design::ExperimentProgress {
 public:
  void on_design(const design::ExperimentResult& so_far, int total) override {
    done.push_back(static_cast<int>(so_far.designs.size()));
    totals.push_back(total);
  }
  void on_runs(int used, int planned) override {
    CHECK(used <= planned);
    CHECK(used >= last_used);
    last_used = used;
    last_planned = planned;
  }
  std::vector<int> done, totals;
  int last_used = 0, last_planned = 0;
};

void check_same(const design::ExperimentResult& a, const design::ExperimentResult& b) {
  REQUIRE(a.designs.size() == b.designs.size());
  for (std::size_t i = 0; i < a.designs.size(); ++i) {
    CHECK(a.designs[i].method == b.designs[i].method);
    CHECK(a.designs[i].design == b.designs[i].design);
    CHECK(a.designs[i].controller == b.designs[i].controller);
    CHECK(a.designs[i].score == b.designs[i].score);
    CHECK(a.designs[i].t_curve == b.designs[i].t_curve);
    CHECK(a.designs[i].simulations == b.designs[i].simulations);
    CHECK(a.designs[i].runs == b.designs[i].runs);
    CHECK(a.designs[i].iteration_designs == b.designs[i].iteration_designs);
  }
}

}  // namespace

TEST_CASE("an experiment taken up from some of its designs gives the uninterrupted result and runs only the rest") {
  const auto target = experiment_target(tiny());
  exec::ThreadPoolEvaluator pool(target, 2);
  Recorder whole;
  const auto full = design::run_experiment(target.arena, pool, tiny(), &whole);
  REQUIRE(full.designs.size() == 8);
  CHECK(whole.done == std::vector<int>{1, 2, 3, 4, 5, 6, 7, 8});
  CHECK(whole.last_used == whole.last_planned);
  for (const auto& d : full.designs) {
    CAPTURE(d.method);
    CHECK(d.runs > 0);
    CHECK(d.simulations.size() == d.t_curve.size());
    if (!d.simulations.empty()) CHECK(d.simulations.back() == d.runs);
  }
  CHECK(full.designs[0].method == "demo-cho");
  CHECK(full.designs[1].method == "demo-cho-thesis");

  // The first k-block and the second demo-cho design were done before, out of order.
  const std::vector<design::DesignOutcome> earlier{full.designs[4], full.designs[0], full.designs[1], full.designs[2], full.designs[3]};
  Recorder rest;
  const auto resumed = design::run_experiment(target.arena, pool, tiny(), &rest, earlier);
  check_same(full, resumed);
  CHECK(rest.done == std::vector<int>{6, 7, 8});  // only the designs run now are reported
  CHECK(rest.last_used == rest.last_planned);
  CHECK(rest.last_used < whole.last_used);

  // What is saved after a design holds every earlier one, also those the protocol reaches later
  // (here the last, evostick design 2): an experiment cut short again loses none of them.
  const std::vector<design::DesignOutcome> with_last{full.designs[0], full.designs[1], full.designs[2], full.designs[3], full.designs[7]};
  Recorder saved;
  const auto again = design::run_experiment(target.arena, pool, tiny(), &saved, with_last);
  check_same(full, again);
  CHECK(saved.done == std::vector<int>{6, 7, 8});

  // Some of the methods alone: the same designs as theirs in the full experiment, so a method
  // run on its own is paired with another experiment's designs.
  design::ExperimentSettings two = tiny();
  two.methods = {"evostick", "demo-cho"};
  const auto some = design::run_experiment(target.arena, pool, two, nullptr);
  design::ExperimentResult expected;
  for (const auto& d : full.designs)
    if (d.method == "demo-cho" || d.method == "evostick") expected.designs.push_back(d);
  check_same(expected, some);
  CHECK(some.designs[0].method == "demo-cho");  // the protocol's order, whatever the list's
  two.methods = {"demo-cho", "simulated-annealing"};
  CHECK_THROWS_WITH_AS(design::run_experiment(target.arena, pool, two, nullptr), doctest::Contains("'simulated-annealing' is not an experiment method"),
                       std::invalid_argument);
  two.methods = {};
  CHECK_THROWS_WITH_AS(design::run_experiment(target.arena, pool, two, nullptr), doctest::Contains("no method given"), std::invalid_argument);

  // A design of another seed is not the protocol's: it is run again.
  auto foreign = full.designs[0];
  foreign.seed += 1;
  foreign.controller = "--nstates 1 --s0 0 --rwm0 10";
  const auto rerun = design::run_experiment(target.arena, pool, tiny(), nullptr, {foreign});
  check_same(full, rerun);
}

TEST_CASE("an experiment goes on from the Demonstration-Cho design it was in the middle of, running only the rest") {
  design::ExperimentSettings s = tiny();
  const auto target = experiment_target(s);
  exec::ThreadPoolEvaluator pool(target, 2);
  s.designs = 1;
  s.iterations = 2;
  struct Iterations final : design::ExperimentProgress {
    void on_design(const design::ExperimentResult&, int) override {}
    void on_iteration(const design::ExperimentResult& so_far, const exec::RunCache* cache) override {
      REQUIRE(so_far.in_progress);
      seen.push_back(so_far.in_progress->so_far.events.size());
      // The incremental design's runs come with it, grown to what its last event counts.
      const bool incremental = so_far.in_progress->method == "demo-cho";
      CHECK((cache != nullptr) == incremental);
      if (cache) CHECK(static_cast<int>(cache->size()) == so_far.in_progress->so_far.events.back().cache_runs);
    }
    void on_runs(int used, int) override { runs = used; }
    std::vector<std::size_t> seen;
    int runs = 0;
  };
  Iterations whole;
  const auto full = design::run_experiment(target.arena, pool, s, &whole);
  // The three events of each Demonstration-Cho design, each saved.
  CHECK(whole.seen == std::vector<std::size_t>{1, 2, 3, 1, 2, 3});
  CHECK_FALSE(full.in_progress);  // none once it is done

  for (const std::string method : {"demo-cho", "demo-cho-thesis"}) {
    CAPTURE(method);
    // The same design as the experiment runs it, cut after its iteration 1.
    design::DemoChoSettings demo;
    demo.iterations = s.iterations;
    demo.budget_per_iteration = s.budget;
    demo.seed = design::experiment_design_seed(s.seed, 1);
    demo.protocol = method == "demo-cho" ? design::DemoChoProtocol::Incremental : design::DemoChoProtocol::Thesis;
    demo.features_over = design::features_over_of(s, method);
    exec::RunCache all_runs;
    const auto alone = design::demonstration_cho(target.arena, pool, demo, nullptr, nullptr, &all_runs);
    design::DesignInProgress running{1, demo.seed, {}, method};
    running.so_far.events.assign(alone.events.begin(), alone.events.begin() + 2);
    running.so_far.runs_used = alone.events[1].runs_used;
    // The runs the incremental design had made by then: the first ones of all its runs.
    exec::RunCache runs;
    for (std::size_t k = 0; k < static_cast<std::size_t>(alone.events[1].cache_runs); ++k) {
      const auto& e = all_runs.entry(k);
      runs.add(all_runs.controllers()[e.controller], e.seed, e.outcome);
    }
    Iterations rest;
    const auto resumed = design::run_experiment(target.arena, pool, s, &rest, {}, &running, &runs);
    check_same(full, resumed);
    CHECK(rest.seen == (method == "demo-cho" ? std::vector<std::size_t>{3, 1, 2, 3} : std::vector<std::size_t>{1, 2, 3, 3}));
    CHECK(rest.runs == whole.runs - running.so_far.runs_used);

    // Iterations that do not follow from the design's seed are refused, not run over.
    design::DesignInProgress foreign = running;
    foreign.so_far.events[0].features[0] += 0.5;
    exec::RunCache copy = runs;
    CHECK_THROWS_AS(design::run_experiment(target.arena, pool, s, nullptr, {}, &foreign, &copy), design::CannotResume);
    // One for another design number is not this design's, and one stopped before its first
    // event has nothing to go on from: the experiment starts it anew.
    design::DesignInProgress other = running;
    other.design = 2;
    check_same(full, design::run_experiment(target.arena, pool, s, nullptr, {}, &other));
    design::DesignInProgress unstarted{1, demo.seed, {}, method};
    exec::RunCache none;
    check_same(full, design::run_experiment(target.arena, pool, s, nullptr, {}, &unstarted, &none));
  }
}

TEST_CASE("each Demonstration-Cho method takes its protocol's timing, and the thesis's designs are those of runs that keep only their end") {
  design::ExperimentSettings s = tiny();
  CHECK(design::features_over_of(s, "demo-cho") == design::FeatureTiming::Run);
  CHECK(design::features_over_of(s, "demo-cho-thesis") == design::FeatureTiming::End);
  CHECK(design::experiment_position_samples(s) == design::position_samples(design::FeatureTiming::Run));
  s.methods = {"demo-cho-thesis", "chocolate"};
  CHECK(design::experiment_position_samples(s) == 1);
  s.designs = 1;
  // The experiment's evaluator keeps the moments the incremental method needs; the thesis's
  // loop, at the end, gives the design it gives on runs that keep only their end.
  const auto target = short_aac(5);
  auto sampled = target;
  sampled.settings.position_samples = design::position_samples(design::FeatureTiming::Run);
  exec::ThreadPoolEvaluator end_only(target, 2), with_moments(sampled, 2);
  check_same(design::run_experiment(target.arena, end_only, s, nullptr), design::run_experiment(target.arena, with_moments, s, nullptr));
}

TEST_CASE("an experiment scored again gives every design its mean over the same runs, and changes nothing else") {
  auto s = tiny();
  s.methods = {"chocolate", "evostick"};
  auto target = experiment_target(s);
  exec::ThreadPoolEvaluator pool(target, 2);
  const auto result = design::run_experiment(target.arena, pool, s, nullptr);
  REQUIRE(result.designs.size() == 4);
  const auto again = design::rescored(result, pool, 6, 4242);
  REQUIRE(again.designs.size() == result.designs.size());
  for (std::size_t i = 0; i < again.designs.size(); ++i) {
    const auto& d = result.designs[i];
    const auto kind = d.method == "evostick" ? exec::ControllerKind::Evostick : exec::ControllerKind::Pfsm;
    CHECK(again.designs[i].score == design::score_held_out(pool, kind, d.controller, 6, 4242).mean);
    CHECK(again.designs[i].controller == d.controller);
    CHECK(again.designs[i].simulations == d.simulations);
    CHECK(again.designs[i].runs == d.runs);
  }
  // Other seeds, other scores: the rescoring is not the experiment's own.
  CHECK(design::rescored(result, pool, 6, 4243).designs[0].score != again.designs[0].score);
}

TEST_CASE("experiment.json reads back to what was written") {
  design::ExperimentResult result;
  result.stopped = true;
  result.designs.push_back({"demo-cho", 1, 7001, "--nstates 1 --s0 0 --rwm0 10", 123.456789012345678, {1.5, 0.25, 0.1}, {20, 2040, 4070}, 4070,
                            {"--nstates 1 --s0 1", "--nstates 1 --s0 0 --rwm0 10", "--nstates 1 --s0 3"}});
  result.designs.push_back({"demo-cho-thesis", 1, 7001, "--nstates 1 --s0 2", 99, {1.5, 0.2}, {20, 2030}, 2030, {}});
  result.designs.push_back({"evostick", 1, 7001, "0.5 -1 2", -0.1, {}, {}, 60, {}});
  design::ExperimentSettings s = tiny();
  s.features = design::FeatureKind::Hungarian;
  s.incremental_features_over = design::FeatureTiming::End;
  s.thesis_features_over = design::FeatureTiming::Run;
  s.race_test = design::RaceTest::TTestHolm;
  s.patience = 5;
  s.restarts = 2;
  s.epsilon = 0.125;
  s.methods = {"evostick", "demo-cho-thesis", "demo-cho"};
  const ExperimentHeader header{"AAC", "AAC", "00ff00ff00ff00ff"};
  const std::string text = write_experiment_json(result, s, header);
  std::string error;
  const auto file = read_experiment_json(text, error);
  REQUIRE_MESSAGE(file, error);
  CHECK(file->header.arena == "AAC");
  CHECK(file->header.arena_digest == "00ff00ff00ff00ff");
  CHECK(file->settings.designs == 2);
  CHECK(file->settings.budget == 80);
  CHECK(file->settings.seed == 7);
  CHECK(file->settings.features == design::FeatureKind::Hungarian);
  CHECK(file->settings.incremental_features_over == design::FeatureTiming::End);
  CHECK(file->settings.thesis_features_over == design::FeatureTiming::Run);
  CHECK(file->settings.race_test == design::RaceTest::TTestHolm);
  CHECK(file->settings.patience == 5);
  CHECK(file->settings.restarts == 2);
  CHECK(file->retired.empty());
  CHECK(file->settings.epsilon == 0.125);
  CHECK(file->settings.methods == std::vector<std::string>{"evostick", "demo-cho-thesis", "demo-cho"});
  CHECK(file->result.stopped);
  check_same(result, file->result);
  CHECK(write_experiment_json(file->result, file->settings, file->header) == text);  // a resumed run rewrites it identically
  CHECK_FALSE(file->result.in_progress);
  std::string bad_designs = text;
  bad_designs.replace(bad_designs.find("\"iteration_designs\": ["), 22, "\"iteration_designs\": [1, ");
  CHECK_FALSE(read_experiment_json(bad_designs, error));
  CHECK(error == "/designs/0/iteration_designs: expected an array of fsm-config strings");

  // With a Demonstration-Cho design in progress.
  design::DesignInProgress running{2, 7002, {}, "demo-cho-thesis"};
  design::DemoChoEvent event;
  event.iteration = 0;
  event.t = 1.0 / 3;
  event.design = event.best_design = "--nstates 1 --s0 1";
  event.best_t = event.t;
  event.runs_used = 10;
  event.features = {0.1, 1e-200, 2.0 / 3};
  running.so_far.events.push_back(event);
  running.so_far.runs_used = 77;
  result.in_progress = running;
  const std::string with_running = write_experiment_json(result, s, header);
  const auto again = read_experiment_json(with_running, error);
  REQUIRE_MESSAGE(again, error);
  REQUIRE(again->result.in_progress);
  CHECK(again->result.in_progress->design == 2);
  CHECK(again->result.in_progress->seed == 7002);
  CHECK(again->result.in_progress->method == "demo-cho-thesis");
  CHECK(again->result.in_progress->so_far.runs_used == 77);
  REQUIRE(again->result.in_progress->so_far.events.size() == 1);
  CHECK(again->result.in_progress->so_far.events[0].t == 1.0 / 3);
  CHECK(again->result.in_progress->so_far.events[0].features == event.features);
  CHECK(write_experiment_json(again->result, again->settings, again->header) == with_running);
  std::string damaged = with_running;
  damaged.replace(damaged.find("\"t\": "), 4, "\"t\": \"x\", \"u\":");
  CHECK_FALSE(read_experiment_json(damaged, error));
  CHECK(error == "/in_progress/t_curve/0/t: expected a number");
}

TEST_CASE("a damaged experiment.json is refused with where it is wrong") {
  const auto error_of = [](const std::string& text) {
    std::string error;
    CHECK_FALSE(read_experiment_json(text, error));
    return error;
  };
  CHECK(error_of("{").find("not valid JSON") != std::string::npos);
  CHECK(error_of("[]").find("not a JSON object") != std::string::npos);
  CHECK(error_of(R"({"format": "swarm-mission-studio/design"})").find("not an experiment") != std::string::npos);
  design::ExperimentResult one;
  one.designs.push_back({"chocolate", 1, 7001, "--nstates 1 --s0 0", 5, {}, {}, 60, {}});
  const std::string good = write_experiment_json(one, tiny(), {"AAC", "AAC", "0123456789abcdef"});
  const auto damaged = [&](const std::string& from, const std::string& to) {
    std::string text = good;
    const auto at = text.find(from);
    REQUIRE(at != std::string::npos);
    return error_of(text.replace(at, from.size(), to));
  };
  CHECK(damaged("\"budget\": 80", "\"budget\": \"80\"") == "/budget: expected an integer");
  CHECK(damaged("\"restarts\": " + std::to_string(tiny().restarts), "\"restarts\": -1") == "/restarts: expected a count");
  CHECK(damaged("\"features\": \"final\"", "\"features\": \"colours\"").find("/features: 'colours'") != std::string::npos);
  CHECK(damaged("\"test_type\": \"F-test\"", "\"test_type\": \"z-test\"").find("/test_type: 'z-test'") != std::string::npos);
  CHECK(damaged("\"method\": \"chocolate\"", "\"method\": \"annealing\"").find("/designs/0/method: 'annealing'") != std::string::npos);
  CHECK(damaged("\"score\": 5.0", "\"score\": null") == "/designs/0/score: expected a number");
  CHECK(damaged("\"arena_digest\": \"0123456789abcdef\"", "\"arena_digest\": 12") == "/arena_digest: expected a string");
  CHECK(damaged("\"methods\": [", "\"methods\": [\"annealing\",").find("/methods: 'annealing' is not an experiment method") != std::string::npos);
  CHECK(damaged("\"methods\": [", "\"methods\": [\"evostick\",") == "/methods: 'evostick' is given twice");
  CHECK(damaged("\"methods\": [", "\"methods\": 3, \"x\": [").find("/methods: expected an array of method names") != std::string::npos);
  CHECK(damaged("\"demo-cho\": \"run\"", "\"demo-cho\": \"always\"").find("/features_over/demo-cho: 'always'") != std::string::npos);
  CHECK(damaged("\"demo-cho\": \"run\",", "") == "/features_over: no timing for demo-cho");
  CHECK(damaged("\"features_over\": {", "\"features_over\": 3, \"x\": {") ==
        "/features_over: expected a name or an object of one name per Demonstration-Cho method");
  // Counts no int holds (libFuzzer's find): refused, not wrapped to a negative that the
  // studio's own file then fails to read back.
  CHECK(damaged("\"runs\": 60", "\"runs\": 3000000000") == "/designs/0/runs: expected a count (at most 2147483647)");
  CHECK(damaged("\"patience\": ", "\"patience\": 4294967296, \"x\": ") == "/patience: expected a count (at most 2147483647)");
  CHECK(damaged("\"budget\": 80", "\"budget\": -3000000000") == "/budget: expected an integer (at least -2147483648)");
  CHECK(damaged("\"chocolate\",\n", "") == "/designs/0/method: 'chocolate' is not among the experiment's methods (demo-cho, demo-cho-thesis, evostick)");
  // Written before the fingerprint and the feature kind were recorded: still readable.
  std::string old_file = good;
  for (const std::string field : {"\"arena_digest\": \"0123456789abcdef\",", "\"features\": \"final\",", "\"test_type\": \"F-test\","})
    old_file.erase(old_file.find(field), field.size());
  std::string error;
  const auto file = read_experiment_json(old_file, error);
  REQUIRE_MESSAGE(file, error);
  CHECK(file->header.arena_digest.empty());
  CHECK(file->settings.features == design::FeatureKind::PatchesObstaclesNeighbours);
  CHECK(file->settings.race_test == design::RaceTest::Friedman);
  // Written before the methods were chosen: all four ran.
  std::string all_methods = good;
  const auto from = all_methods.find(" \"methods\"");
  all_methods.erase(from, all_methods.find('\n', all_methods.find(']', from)) + 1 - from);
  const auto without = read_experiment_json(all_methods, error);
  REQUIRE_MESSAGE(without, error);
  CHECK(without->settings.methods == design::all_experiment_methods());
  // Written before 2026-12-21: one timing for both Demonstration-Cho methods.
  std::string one_timing = good;
  const auto timing = one_timing.find("\"features_over\": {");
  one_timing.replace(timing, one_timing.find('}', timing) + 1 - timing, "\"features_over\": \"run\"");
  const auto both = read_experiment_json(one_timing, error);
  REQUIRE_MESSAGE(both, error);
  CHECK(both->settings.incremental_features_over == design::FeatureTiming::Run);
  CHECK(both->settings.thesis_features_over == design::FeatureTiming::Run);
}

TEST_CASE("an experiment.json of version 1 reads its demo-cho designs as the thesis's loop, which they ran") {
  design::ExperimentResult result;
  result.designs.push_back({"demo-cho-thesis", 1, 7001, "--nstates 1 --s0 2", 99, {1.5, 0.2}, {}, 0, {}});
  result.designs.push_back({"chocolate", 1, 7001, "--nstates 1 --s0 0", 5, {}, {}, 0, {}});
  design::DesignInProgress running{2, 7002, {}, "demo-cho-thesis"};
  result.in_progress = running;
  std::string text = write_experiment_json(result, tiny(), {"AAC", "AAC", "0123456789abcdef"});
  // What a studio of 2026-12-15 wrote: version 1, "demo-cho", none of the incremental protocol's settings.
  const auto replace_all = [&](const std::string& from, const std::string& to) {
    for (auto at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size())) text.replace(at, from.size(), to);
  };
  const auto methods = text.find(" \"methods\"");
  text.erase(methods, text.find('\n', text.find(']', methods)) + 1 - methods);
  const auto timings = text.find(" \"features_over\"");
  text.erase(timings, text.find('\n', text.find('}', timings)) + 1 - timings);
  replace_all("\"version\": 2", "\"version\": 1");
  replace_all("\"demo-cho-thesis\"", "\"demo-cho\"");
  for (const std::string& field : std::vector<std::string>{" \"epsilon\": \"demonstrations\",\n", " \"patience\": 3,\n"})
    text.erase(text.find(field), field.size());
  std::string error;
  const auto file = read_experiment_json(text, error);
  REQUIRE_MESSAGE(file, error);
  CHECK(file->result.designs[0].method == "demo-cho-thesis");
  CHECK(file->result.designs[1].method == "chocolate");
  REQUIRE(file->result.in_progress);
  CHECK(file->result.in_progress->method == "demo-cho-thesis");
  // The reduced-scale experiment of 2026-12-15, kept in docs/results, reads the same way.
  const auto kept = read_experiment_json(test::read_file(test::source_dir() / "docs/results/reduced-experiment/aac/experiment.json"), error);
  REQUIRE_MESSAGE(kept, error);
  int thesis = 0;
  for (const auto& d : kept->result.designs) thesis += d.method == "demo-cho-thesis" ? 1 : 0;
  CHECK(thesis == 5);
  // Written before the budget growth existed: every iteration had B.
  const auto protocols = read_experiment_json(
      test::read_file(test::source_dir() / "docs/results/reduced-experiment-protocols/aac/experiment.json"), error);
  REQUIRE_MESSAGE(protocols, error);
  // Its incremental designs took the lowest-t design, as the studio then did.
  CHECK(design::describe(protocols->retired) == "the best design by t alone");
  CHECK(protocols->settings.restarts == 0);
}

TEST_CASE("summary.csv has each method's box-plot numbers as R's boxplot.stats gives them, and no median of runs it does not know") {
  design::ExperimentResult result;
  const double scores[] = {1, 2, 3, 4, 100};
  for (int k = 0; k < 5; ++k) {
    result.designs.push_back({"chocolate", k + 1, 0, "", scores[k], {}, {}, 100 + k, {}});
    result.designs.push_back({"demo-cho", k + 1, 0, "", 10.0 * (k + 1), {0.5}, {7}, 7, {}});
    // As read from an experiment file of version 1, which kept no simulation counts.
    result.designs.push_back({"evostick", k + 1, 0, "", 1, {}, {}, 0, {}});
  }
  // R: boxplot.stats(c(1, 2, 3, 4, 100)): hinges 2 and 4, conf 3 -+ 1.58 * 2 / sqrt(5).
  const std::string csv = write_experiment_summary_csv(result);
  CHECK(csv ==
        "method,designs,median,notch_low,notch_high,lower_hinge,upper_hinge,min,max,mean,median_runs\n"
        "demo-cho,5,30," + format_number(30 - 1.58 * 20 / std::sqrt(5.0)) + "," + format_number(30 + 1.58 * 20 / std::sqrt(5.0)) +
            ",20,40,10,50,30,7\n"
        "chocolate,5,3," + format_number(3 - 1.58 * 2 / std::sqrt(5.0)) + "," + format_number(3 + 1.58 * 2 / std::sqrt(5.0)) +
            ",2,4,1,100,22,102\n"
        "evostick,5,1,1,1,1,1,1,1,1,\n");
}
