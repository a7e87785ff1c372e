#pragma once
// The protocol of thesis chapter 7 (design-core.md section 6): K independent designs per method
// (Demonstration-Cho, Objective-Cho, Objective-Evo) on one mission, each design scored on the
// mission's explicit objective, with Demonstration-Cho's t-curves.
#include <cstdint>
#include <string>
#include <vector>

#include "core/arena/arena.hpp"
#include "core/design/features.hpp"
#include "core/exec/evaluator.hpp"

namespace sms::design {

struct ExperimentSettings {
  int designs = 10;        // K per method
  int iterations = 50;     // Demonstration-Cho's N
  int budget = 10000;      // runs per design (per iteration for Demonstration-Cho)
  int evaluation_runs = 1;  // runs of each final design on the objective (the thesis: one)
  FeatureKind features = FeatureKind::PatchesObstaclesNeighbours;
  std::uint64_t seed = 0;
};

struct DesignOutcome {
  std::string method;  // "demo-cho", "chocolate" or "evostick"
  int design = 0;      // 1..K
  std::uint64_t seed = 0;
  std::string controller;
  double score = 0;           // mean over the evaluation runs on the explicit objective
  std::vector<double> t_curve;  // Demonstration-Cho: t_i per iteration
};

struct ExperimentProgress {
  virtual ~ExperimentProgress() = default;
  virtual void on_design(const DesignOutcome& outcome, int done, int total) = 0;
};

struct ExperimentResult {
  std::vector<DesignOutcome> designs;
  bool stopped = false;
};

// Throws std::invalid_argument when the arena has no objective or no demonstration.
ExperimentResult run_experiment(const Arena& arena, exec::Evaluator& evaluator, const ExperimentSettings& settings,
                                ExperimentProgress* progress);

}  // namespace sms::design
