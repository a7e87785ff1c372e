#pragma once
// studio experiment --assess K: every design of a finished experiment scored in the design
// model and in K pseudo-realities (as studio assess), written to assessment.json, drawn as each
// method's two box plots side by side (boxplot-reality.png) and summed up per method.
#include <cstdint>
#include <string>

#include "core/arena/arena.hpp"
#include "core/design/experiment.hpp"

namespace sms::cli {

struct ExperimentAssessOptions {
  int realities = 0;  // K; 0: no assessment
  int runs = 10;      // N, in the design model and in each pseudo-reality
  std::uint64_t seed = 100000;
  std::string reality_model;  // a file; empty: the studio's
  int threads = 0;            // <= 0: one per core
};

// False after saying why (exit_code set); `dir` is the experiment's directory.
bool assess_experiment(const ExperimentAssessOptions& o, const Arena& arena, const design::ExperimentResult& result,
                       const std::string& dir, int& exit_code);

}  // namespace sms::cli
