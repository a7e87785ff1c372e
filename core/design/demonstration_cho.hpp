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
#include "core/design/min_norm_point.hpp"
#include "core/exec/evaluator.hpp"
#include "core/exec/run_cache.hpp"
#include "core/missions/catalog.hpp"

namespace sms::design {

// How the loop spends its simulations (docs/design.md):
// - Incremental (the default): one run cache for the whole design, so a controller run on a
//   seed before is scored under a new reward without simulating; irace's instances are the
//   same list in every iteration and its budget counts simulations; each irace goes on from the
//   last one's elites and their sampling models; the design ends once t stops falling.
// - Thesis: the thesis's loop as it is written (6.3): every iteration an irace from nothing,
//   with fresh instances and feature runs, for all N iterations.
enum class DemoChoProtocol { Incremental, Thesis };
// "incremental", "thesis".
std::string_view demo_cho_protocol_name(DemoChoProtocol protocol);
std::optional<DemoChoProtocol> demo_cho_protocol_named(std::string_view name);
std::vector<std::string> demo_cho_protocol_names();
// When a protocol takes a run's features unless told otherwise: the thesis's at the end of the
// run, as the thesis does; the incremental protocol's by when the demonstrations hold, over the
// run (Throughout) or its second half (AtTheEnd), each the better on its missions
// (docs/benchmarks.md). The CLI, REST and experiments default to this; DemoChoSettings itself
// to End.
FeatureTiming default_features_over(DemoChoProtocol protocol, DemonstrationHold hold);

// Why a design ended.
enum class DemoChoEnd {
  Iterations,  // it ran the N iterations asked for
  Matched,     // t = 0: the demonstrations' features are in the hull of the designs'
  Converged,   // t <= epsilon (Abbeel and Ng's criterion)
  NoProgress,  // `patience` iterations in a row brought no lower t, and its restarts are spent
  Budget,      // its N x B simulations are spent
  Stopped,     // a stop was requested; the design can be resumed
};
// "iterations", "matched", "converged", "no-progress", "budget", "stopped".
std::string_view demo_cho_end_name(DemoChoEnd end);
std::optional<DemoChoEnd> demo_cho_end_named(std::string_view name);

struct DemoChoSettings {
  int iterations = 50;             // N
  int budget_per_iteration = 10000;  // irace's budget B in each iteration
  int feature_runs = 10;           // runs averaged into a design's expected features
  int evaluation_runs = 10;        // held-out runs of the best design on the explicit objective
  FeatureKind features = FeatureKind::PatchesObstaclesNeighbours;
  // Run: the evaluator's target must keep position_samples(Run) moments of each run.
  FeatureTiming features_over = FeatureTiming::End;
  RaceTest race_test = RaceTest::Friedman;  // irace's test type in every iteration
  std::uint64_t seed = 0;
  // Set when the mission has an explicit objective: the best design is scored on it.
  std::optional<missions::Direction> objective_direction;
  DemoChoProtocol protocol = DemoChoProtocol::Incremental;
  // Incremental only (docs/design.md, "Two protocols", says what measured each default):
  // End when t <= epsilon; unset, epsilon is the demonstrations' own standard error (the
  // uncertainty of their mean feature vector; 0 with one demonstration).
  std::optional<double> epsilon;
  int patience = 3;  // end after this many iterations in a row with no lower t (0: never)
  // Where patience would end the design, start a new line this many times instead: a race from
  // uniform samples alone (the thesis's own iteration), which the next iterations continue, with
  // the design's hull, best design and run cache kept and the patience counted again. The
  // iterations before a restart are those of a design without restarts; a design of a new line
  // becomes the best only with t lower by more than epsilon than an earlier line's best.
  int restarts = 1;
  // False (--no-cache, for tests): every run is simulated, and the counts are what the cache
  // would have given, so the design comes out the same.
  bool serve_cached_runs = true;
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
  // This iteration's experiments: simulated, and answered from the run cache (incremental).
  int simulations = 0;
  int cache_hits = 0;
  int evaluations() const { return simulations + cache_hits; }
  int cache_runs = 0;  // incremental: the runs the design's cache holds after the iteration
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
  DemoChoEnd end = DemoChoEnd::Iterations;
  double epsilon = 0;  // the epsilon the design stopped at (incremental; 0 for the thesis's loop)
};

// The simulations a design may run: N iterations of B, and the runs of its random first design
// (its feature runs, and with an objective its scoring). The incremental protocol never passes it; the thesis's loop adds the feature runs of
// every design (and the scoring of its best designs) on top.
long demo_cho_design_budget(const DemoChoSettings& settings);

// The demonstration's robot positions; the feature vectors of the arena's demonstrations; the
// feature map a design of this kind uses (the Hungarian kind assigns to the first demonstration).
std::vector<Vec2> positions_of(const Demonstration& demonstration);
std::vector<Eigen::VectorXd> demonstration_features(const FeatureMap& map, const Arena& arena);
FeatureMap feature_map(const Arena& arena, FeatureKind kind);
// The margin (t_i, w_i) after iteration `iteration` of a design, worked out again from the
// features its events recorded: w_i is the reward iteration i + 1's irace ran on. Throws
// std::invalid_argument for an iteration the events do not have, or features of another size.
MaxMargin margin_after(const Arena& arena, FeatureKind kind, const std::vector<DemoChoEvent>& events, std::size_t iteration);
// The first iteration whose design is `best_design` (the thesis's lowest-t rule picks it); the
// last one when none is.
std::size_t best_iteration(const std::vector<DemoChoEvent>& events, const std::string& best_design);

// The standard error of the demonstrations' mean feature vector: sqrt(sum_k ||phi_k - mu_E||^2
// / (m (m - 1))) over m demonstrations (0 when m is 1): the incremental protocol's default epsilon.
double demonstration_standard_error(const std::vector<Eigen::VectorXd>& demonstrations);
// The epsilon an incremental design on this arena ends at: the setting's, or the standard error
// of the arena's demonstrations under its features (0 for the thesis's loop, which has none).
double demo_cho_epsilon(const Arena& arena, const DemoChoSettings& settings);

// Why a design with these events ends after its last one under `settings` (epsilon as
// demo_cho_epsilon gives it), or nothing when it would go on: what tells a finished design from
// one a resume with a larger --iterations or --patience, or a smaller --epsilon, extends.
std::optional<DemoChoEnd> demo_cho_end_after(const DemoChoResult& result, const DemoChoSettings& settings, double epsilon);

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
// The incremental protocol keeps its runs in `cache` (its own, when null; a new design's must
// be empty); observers may save its new runs after each event. To resume, `cache` must hold
// exactly the runs of earlier's last event's `cache_runs` (a saved cache cut there).
DemoChoResult demonstration_cho(const Arena& arena, exec::Evaluator& evaluator, const DemoChoSettings& settings,
                                DemoChoObserver* observer, const DemoChoResult* earlier = nullptr, exec::RunCache* cache = nullptr);

// Throws CannotResume (or std::invalid_argument, as demonstration_cho) when demonstration_cho
// could not go on from `earlier` (with `cache`, for the incremental protocol); runs nothing and
// leaves `cache` as it is.
void check_resumable(const Arena& arena, exec::Evaluator& evaluator, const DemoChoSettings& settings, const DemoChoResult& earlier,
                     exec::RunCache* cache = nullptr);

}  // namespace sms::design
