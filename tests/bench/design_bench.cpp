// Design benchmark: Objective-Cho on AAC and SCA (20 robots, 120 s as the reference
// calibration) with a budget of runs: wall time, runs per second, how busy the cores were
// inside simulations, and the designed controller's mean score on 100 held-out seeds against
// random search with the same budget and against the best hand-written controller of the
// calibration table. Ratios to a baseline workload make figures comparable across runs.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "tests/bench/calibration_settings.hpp"
#include "tests/bench/baseline_workload.hpp"
#include "tests/bench/hand_written.hpp"
#include "core/design/chocolate_grammar.hpp"
#include "core/design/objective_design.hpp"
#include "core/exec/thread_pool_evaluator.hpp"
#include "core/random/rng.hpp"

namespace {

using namespace sms;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }


double held_out_mean(exec::Evaluator& pool, exec::ControllerKind kind, const std::string& controller) {
  std::vector<exec::Experiment> batch;
  for (std::uint64_t seed = 0; seed < 100; ++seed) batch.push_back({kind, controller, 900000 + seed});
  double sum = 0;
  for (const auto& o : pool.evaluate(batch)) sum += o.score;
  return sum / 100;
}

// Uniform configurations of the grammar, each on `runs` seeds; the best mean wins.
std::string random_search(exec::Evaluator& pool, int budget, std::uint64_t seed) {
  const int runs = 10;
  Rng rng(seed);
  const auto& space = design::chocolate_space();
  std::vector<std::string> candidates;
  std::vector<exec::Experiment> batch;
  for (int k = 0; k < budget / runs; ++k) {
    design::Configuration c(space.size(), design::kInactive);
    for (std::size_t i = 0; i < space.size(); ++i) {
      const auto& p = space.parameters[i];
      if (!p.active_in(c)) continue;
      const double upper = p.upper_for(c);
      c[i] = p.type == design::ParameterType::Real ? std::round(rng.uniform(p.lower, upper) * 100) / 100
                                                   : std::floor(rng.uniform(p.lower, upper + 1 - 1e-9));
    }
    candidates.push_back(design::to_fsm_config(c));
    for (int r = 0; r < runs; ++r) batch.push_back({exec::ControllerKind::Pfsm, candidates.back(), rng.next() >> 1});
  }
  const auto outcomes = pool.evaluate(batch);
  std::size_t best = 0;
  double best_mean = -1e300;
  for (std::size_t k = 0; k < candidates.size(); ++k) {
    double sum = 0;
    for (int r = 0; r < runs; ++r) sum += outcomes[k * runs + static_cast<std::size_t>(r)].score;
    if (sum / runs > best_mean) {
      best_mean = sum / runs;
      best = k;
    }
  }
  return candidates[best];
}


}  // namespace

int main(int argc, char** argv) {
  int budget = 10000, designs = 1;
  design::RaceTest test = design::RaceTest::Friedman;
  std::vector<std::string> missions{"aac", "sca"};
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--quick") budget = 2000;
    else if (a == "--budget" && i + 1 < argc) budget = std::atoi(argv[++i]);
    else if (a == "--designs" && i + 1 < argc) designs = std::atoi(argv[++i]);
    else if (a == "--mission" && i + 1 < argc) missions = {argv[++i]};
    else if (a == "--test-type" && i + 1 < argc && design::race_test_named(argv[i + 1])) test = *design::race_test_named(argv[++i]);
    else {
      std::fprintf(stderr,
                   "usage: design_bench [--quick] [--budget B] [--designs K] [--mission aac|sca] "
                   "[--test-type F-test|t-test|t-test-bonferroni|t-test-holm]\n");
      return 2;
    }
  }
  const double base = bench::baseline_ms();
  std::printf("baseline workload: %.1f ms\nbudget %d runs per design, 20 robots, 120 s, irace's %s race\n\n", base, budget,
              std::string(design::race_test_name(test)).c_str());
  for (const std::string& key : missions) {
    const exec::SimulationTarget target = bench::calibration_target(key);
    std::printf("== %s\n", target.objective.c_str());
    std::vector<double> designed, searched;
    for (int d = 0; d < designs; ++d) {
      exec::ThreadPoolEvaluator pool(target, 0);
      design::DesignSettings settings{budget, static_cast<std::uint64_t>(d + 1), missions::Direction::Maximise, test};
      const auto start = Clock::now();
      const auto result = design::design_chocolate(pool, settings, nullptr);
      const double wall = seconds_since(start);
      const double busy = pool.busy_seconds() / (wall * pool.parallelism());
      designed.push_back(held_out_mean(pool, exec::ControllerKind::Pfsm, result.best.controller));
      std::printf("design %d: %.1f s (%.0f baselines), %.0f runs/s, cores busy in simulation %.1f%%, held-out mean %.1f\n", d + 1,
                  wall, wall * 1000 / base, result.budget_used / wall, 100 * busy, designed.back());
      std::printf("  %s\n", result.best.controller.c_str());
      searched.push_back(held_out_mean(pool, exec::ControllerKind::Pfsm, random_search(pool, budget, 77 + static_cast<std::uint64_t>(d))));
      std::printf("  random search, same budget: held-out mean %.1f\n", searched.back());
    }
    exec::ThreadPoolEvaluator pool(target, 0);
    double best_hand = -1e300;
    const char* best_label = "";
    for (const bench::HandWritten& h : bench::kHandWritten) {
      const double m = held_out_mean(pool, exec::ControllerKind::Pfsm, h.fsm);
      if (m > best_hand) {
        best_hand = m;
        best_label = h.label;
      }
    }
    std::sort(designed.begin(), designed.end());
    std::sort(searched.begin(), searched.end());
    std::printf("median held-out mean: irace %.1f, random search %.1f, best hand-written (%s) %.1f\n\n", designed[designed.size() / 2],
                searched[searched.size() / 2], best_label, best_hand);
  }
  return EXIT_SUCCESS;
}
