#pragma once
// What a Demonstration-Cho design is asked to do: its protocol, its settings and the ways it can
// end (docs/design.md, "Two protocols" and "How the defaults were chosen").
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "core/arena/arena.hpp"
#include "core/design/features.hpp"
#include "core/design/irace.hpp"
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

// The simulations a design may run: N iterations of B, and the runs of its random first design
// (its feature runs, and with an objective its scoring). The incremental protocol never passes it; the thesis's loop adds the feature runs of
// every design (and the scoring of its best designs) on top.
long demo_cho_design_budget(const DemoChoSettings& settings);

// The standard error of the demonstrations' mean feature vector: sqrt(sum_k ||phi_k - mu_E||^2
// / (m (m - 1))) over m demonstrations (0 when m is 1): the incremental protocol's default epsilon.
double demonstration_standard_error(const std::vector<Eigen::VectorXd>& demonstrations);
// The epsilon an incremental design on this arena ends at: the setting's, or the standard error
// of the arena's demonstrations under its features (0 for the thesis's loop, which has none).
double demo_cho_epsilon(const Arena& arena, const DemoChoSettings& settings);

}  // namespace sms::design
