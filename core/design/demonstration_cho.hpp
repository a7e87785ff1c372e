#pragma once
// Demonstration-Cho (thesis 6.3, design-core.md section 2): apprenticeship learning over
// AutoMoDe-Chocolate. No objective: the user's demonstrations give the expert's feature
// vector; each iteration fits the max-margin separator against the designs so far and runs
// irace on the reward w . phi(final state).
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/arena/arena.hpp"
#include "core/design/features.hpp"
#include "core/design/irace.hpp"
#include "core/exec/evaluator.hpp"
#include "core/missions/catalog.hpp"

namespace sms::design {

struct DemoChoSettings {
  int iterations = 50;             // N
  int budget_per_iteration = 10000;  // irace's budget B in each iteration
  int feature_runs = 10;           // runs averaged into a design's expected features
  int evaluation_runs = 10;        // held-out runs of the best design on the explicit objective
  FeatureKind features = FeatureKind::PatchesObstaclesNeighbours;
  RaceTest race_test = RaceTest::Friedman;  // irace's test type in every iteration
  std::uint64_t seed = 0;
  // Set when the mission has an explicit objective: the best design is scored on it.
  std::optional<missions::Direction> objective_direction;
};

struct DemoChoEvent {
  int iteration = 0;  // i: 0 for the random PFSM_0
  double t = 0;       // the margin t_i
  double w_norm = 0;  // ||w_i|| (1, or 0 once the expert lies in the hull)
  std::string design;       // PFSM_i
  std::string best_design;  // the lowest-t design so far
  double best_t = 0;
  std::optional<double> best_true_score;  // the best design's mean score on held-out seeds
  int runs_used = 0;                      // simulations so far, all kinds
  std::vector<double> features;           // PFSM_i's expected features mu_i: what a resumed design restores
};

class DemoChoObserver {
 public:
  virtual ~DemoChoObserver() = default;
  virtual void on_event(const DemoChoEvent& event) = 0;
  virtual void on_progress(int used, int planned) { (void)used, (void)planned; }
};

struct DemoChoResult {
  std::vector<DemoChoEvent> events;  // one per iteration: the t-curve
  std::string best_design;
  double best_t = 0;
  std::optional<double> best_true_score;
  int runs_used = 0;
  bool stopped = false;
};

// Takes `event` into `result` as the design's latest: its t-curve, best design so far and runs
// (what an observer that keeps a running design's result does with each event).
void add_event(DemoChoResult& result, const DemoChoEvent& event);

// Why the events given to go on from cannot be continued here.
struct CannotResume : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

// Throws std::invalid_argument when the arena has no demonstration or a demonstration places
// another number of robots than the mission uses.
// With `earlier`, the result of a design that stopped (or ended) on the same arena with the
// same settings, it goes on after earlier's last iteration, and comes to what an uninterrupted
// design would have (the irace run that was cut short is run again). `settings.iterations`
// may be larger than earlier's, to extend a finished design. Events that do not follow from
// the seed, the arena's demonstrations and their features throw CannotResume.
DemoChoResult demonstration_cho(const Arena& arena, exec::Evaluator& evaluator, const DemoChoSettings& settings,
                                DemoChoObserver* observer, const DemoChoResult* earlier = nullptr);

// Throws CannotResume (or std::invalid_argument, as demonstration_cho) when demonstration_cho
// could not go on from `earlier`; runs nothing.
void check_resumable(const Arena& arena, exec::Evaluator& evaluator, const DemoChoSettings& settings, const DemoChoResult& earlier);

}  // namespace sms::design
