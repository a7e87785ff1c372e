#pragma once
// The files `studio experiment -o DIR` writes (docs/design.md): the scores of every design and
// the t-curves of the Demonstration-Cho designs, as CSV, and everything as one JSON document.
#include <string>

#include "core/design/experiment.hpp"

namespace sms {

// method,design,seed,score,controller
std::string write_experiment_scores_csv(const design::ExperimentResult& result);
// design,iteration,t,best_t
std::string write_experiment_t_curves_csv(const design::ExperimentResult& result);
std::string write_experiment_json(const design::ExperimentResult& result, const design::ExperimentSettings& settings,
                                  const std::string& arena, const std::string& objective);

}  // namespace sms
