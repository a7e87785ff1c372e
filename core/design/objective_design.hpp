#pragma once
// The two objective-based design methods (design-core.md section 2): Objective-Cho (irace over
// the Chocolate grammar) and Objective-Evo (EvoStick evolution), on any Evaluator.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/design/irace.hpp"
#include "core/exec/evaluator.hpp"
#include "core/missions/catalog.hpp"

namespace sms::design {

struct DesignSettings {
  int budget = 10000;  // simulation runs
  std::uint64_t seed = 0;
  missions::Direction direction = missions::Direction::Maximise;
  RaceTest race_test = RaceTest::Friedman;  // chocolate: irace's test type
};

struct ScoredController {
  std::string controller;  // --fsm-config or weights
  double mean_score = 0;
  int runs = 0;
};

struct DesignIteration {
  int iteration = 0;  // irace iteration or EvoStick generation, from 1
  int budget_used = 0;
  std::vector<ScoredController> elites;  // best first
};

struct DesignResult {
  std::string method;  // "chocolate" or "evostick"
  std::optional<RaceTest> race_test;  // chocolate: the test irace raced with
  exec::ControllerKind kind = exec::ControllerKind::Pfsm;
  ScoredController best;
  int budget = 0;
  int budget_used = 0;
  bool stopped = false;  // stopped early (Ctrl-C): best is the best known so far
  std::vector<DesignIteration> history;
};

class DesignObserver {
 public:
  virtual ~DesignObserver() = default;
  virtual void on_progress(int used, int budget) { (void)used, (void)budget; }
  virtual void on_iteration(const DesignIteration& iteration) { (void)iteration; }
};

DesignResult design_chocolate(exec::Evaluator& evaluator, const DesignSettings& settings, DesignObserver* observer);

// EvoStick: population 100, each individual on the generation's 10 shared seeds, the best 20%
// kept, the rest mutated copies of them (Gaussian noise of sd kEvostickMutation, clipped to
// [-5, 5]). A budget below 1,000 shrinks the population to fit one generation.
inline constexpr int kEvostickPopulation = 100;
inline constexpr int kEvostickRunsPerIndividual = 10;
inline constexpr double kEvostickEliteShare = 0.2;
inline constexpr double kEvostickMutation = 1.0;
DesignResult design_evostick(exec::Evaluator& evaluator, const DesignSettings& settings, DesignObserver* observer);

}  // namespace sms::design
