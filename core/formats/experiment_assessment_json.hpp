#pragma once
// An experiment's designs assessed in pseudo-realities (studio experiment --assess K):
// assessment.json beside experiment.json, each design's scores in the design model and in each
// pseudo-reality, from which render-boxplot draws each method in both side by side.
#include <cstdint>
#include <string>
#include <vector>

#include "core/sim/assessment.hpp"

namespace sms {

inline constexpr const char* kExperimentAssessmentFormat = "swarm-mission-studio/experiment-assessment";

struct DesignAssessment {
  std::string method;  // as experiment.json names it
  int design = 0;      // 1..K
  sim::Assessment assessment;
};

struct ExperimentAssessment {
  std::string arena, objective;
  int realities = 0, runs = 0;
  std::uint64_t first_seed = 0;
  std::string reality_digest;  // text_digest of the reality model's JSON as the studio writes it
  std::vector<DesignAssessment> designs;
};

std::string write_experiment_assessment_json(const ExperimentAssessment& assessment);

}  // namespace sms
