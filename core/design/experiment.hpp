#pragma once
// The protocol of thesis chapter 7 (design-core.md section 6): K independent designs per method
// (Demonstration-Cho, Objective-Cho, Objective-Evo) on one mission, each design scored on the
// mission's explicit objective, with Demonstration-Cho's t-curves.
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/arena/arena.hpp"
#include "core/design/demonstration_cho.hpp"
#include "core/design/features.hpp"
#include "core/design/irace.hpp"
#include "core/exec/evaluator.hpp"

namespace sms::design {

std::vector<std::string> all_experiment_methods();

struct ExperimentSettings {
  int designs = 10;        // K per method
  int iterations = 50;     // Demonstration-Cho's N
  int budget = 10000;      // runs per design (per iteration for Demonstration-Cho)
  int evaluation_runs = 1;  // runs of each final design on the objective (the thesis: one)
  FeatureKind features = FeatureKind::PatchesObstaclesNeighbours;
  // When each Demonstration-Cho method takes a run's features: its protocol's default for the
  // mission's demonstrations (those that hold throughout here) unless one timing is asked for both.
  FeatureTiming incremental_features_over = default_features_over(DemoChoProtocol::Incremental, DemonstrationHold::Throughout);
  FeatureTiming thesis_features_over = default_features_over(DemoChoProtocol::Thesis, DemonstrationHold::Throughout);
  RaceTest race_test = RaceTest::Friedman;  // irace's test in Objective-Cho and Demonstration-Cho
  std::uint64_t seed = 0;
  // The incremental Demonstration-Cho's own settings (DemoChoSettings has their meaning).
  std::optional<double> epsilon;
  int patience = DemoChoSettings{}.patience;
  int restarts = DemoChoSettings{}.restarts;
  // The methods to run, in any order (they run in kExperimentMethods' order): all four unless
  // a comparison needs fewer, e.g. one Demonstration-Cho variant beside an earlier experiment.
  std::vector<std::string> methods = all_experiment_methods();
};

struct DesignOutcome {
  std::string method;  // one of kExperimentMethods
  int design = 0;      // 1..K
  std::uint64_t seed = 0;
  std::string controller;
  double score = 0;           // mean over the evaluation runs on the explicit objective
  std::vector<double> t_curve;  // Demonstration-Cho: t_i per iteration
  std::vector<int> simulations;  // Demonstration-Cho: the simulations run by the end of each iteration
  int runs = 0;                  // the simulations the design used (its final scoring not counted)
  // Demonstration-Cho: each iteration's design PFSM_i, so that a design's other iterations can
  // be scored afterwards (empty in files written before 2026-12-22).
  std::vector<std::string> iteration_designs;
};

// The Demonstration-Cho design an experiment is in the middle of, as far as it got: what a
// resumed experiment goes on from instead of starting that design again.
struct DesignInProgress {
  int design = 0;  // k
  std::uint64_t seed = 0;
  DemoChoResult so_far;
  std::string method = "demo-cho";  // demo-cho (incremental) or demo-cho-thesis
};

struct ExperimentResult {
  std::vector<DesignOutcome> designs;  // in the protocol's order: per k, demo-cho, chocolate, evostick
  bool stopped = false;
  // Set during a Demonstration-Cho design, and when the experiment stopped in one.
  std::optional<DesignInProgress> in_progress;
};

struct ExperimentProgress {
  virtual ~ExperimentProgress() = default;
  // After each design: `so_far` holds every design done (taken over ones included), the newest last.
  virtual void on_design(const ExperimentResult& so_far, int total) = 0;
  // After each iteration of a Demonstration-Cho design, with it in `so_far.in_progress`, and for
  // the incremental protocol the runs it has made (what a resumed experiment needs again).
  virtual void on_iteration(const ExperimentResult& so_far, const exec::RunCache* runs) { (void)so_far, (void)runs; }
  // Simulations of the designs run in this call: used so far and planned (a design still to
  // come counts at its nominal plan, so `planned` settles as designs end).
  virtual void on_runs(int used, int planned) { (void)used, (void)planned; }
};

// The timing of a Demonstration-Cho method's features (demo-cho or demo-cho-thesis).
FeatureTiming features_over_of(const ExperimentSettings& s, const std::string& method);
// The moments of each run the experiment's evaluator must keep: the most any of its
// Demonstration-Cho methods needs (a run keeping more has the same end, score and draws).
int experiment_position_samples(const ExperimentSettings& s);

// The experiment with every design scored again, on `runs` runs of seeds first_seed.. (the same
// seeds for every design, so the methods compare run by run; the experiment's own scoring
// gives each design its own few). Throws exec::Cancelled if the evaluator is stopped.
ExperimentResult rescored(const ExperimentResult& result, exec::Evaluator& evaluator, int runs, std::uint64_t first_seed);

// The designs' scores grouped by method, in the protocol's order of the methods (those with designs).
std::vector<std::pair<std::string, std::vector<double>>> scores_by_method(const ExperimentResult& result);
// The median of the simulations the method's designs used, over those that record it (the
// experiment files of version 1 do not): none when no design of the method does.
std::optional<double> median_runs(const ExperimentResult& result, const std::string& method);

// The methods in the order the protocol runs them for each k: Demonstration-Cho with the
// incremental protocol, with the thesis's, Objective-Cho and Objective-Evo.
inline constexpr const char* kExperimentMethods[] = {"demo-cho", "demo-cho-thesis", "chocolate", "evostick"};
bool is_demo_cho_method(const std::string& method);
bool is_experiment_method(const std::string& method);
// Why `methods` cannot be an experiment's (empty, unknown or repeated names); empty if it can.
std::string experiment_methods_problem(const std::vector<std::string>& methods);
// "Demonstration-Cho" for "demo-cho", "Objective-Cho" for "chocolate" and so on: the name the
// thesis and the studio's pages give a method; other names unchanged.
std::string method_title(const std::string& method);
// "demo-cho, chocolate": the methods as a reader would list them.
std::string method_list(const std::vector<std::string>& methods);

// A design's seed in an experiment of seed `seed`: every design depends only on it, so designs
// done before (`earlier`, e.g. read back from an interrupted experiment's files) can be taken
// over instead of run again, and the result is the same as an uninterrupted run's.
std::uint64_t experiment_design_seed(std::uint64_t seed, int design);

// Throws std::invalid_argument when the arena has no objective, no demonstration or the
// settings' methods are not a list of experiment methods. Designs of
// `earlier` whose method, number and seed match a design of the protocol are reused; the
// Demonstration-Cho design `in_progress` matches goes on from its iterations (CannotResume
// when they do not follow from its seed and the demonstrations), an incremental one from
// `in_progress_runs`, the runs its last iteration recorded. Incremental designs started here
// keep their runs in caches of `in_progress_runs`'s scope (which observers may save).
ExperimentResult run_experiment(const Arena& arena, exec::Evaluator& evaluator, const ExperimentSettings& settings,
                                ExperimentProgress* progress, const std::vector<DesignOutcome>& earlier = {},
                                const DesignInProgress* in_progress = nullptr, exec::RunCache* in_progress_runs = nullptr);

}  // namespace sms::design
