#include "core/exec/caching_evaluator.hpp"

#include <stdexcept>
#include <string>
#include <unordered_set>

namespace sms::exec {

namespace {

struct ExperimentKey {
  const Experiment* experiment;
  bool operator==(const ExperimentKey& other) const {
    return experiment->seed == other.experiment->seed && experiment->controller == other.experiment->controller;
  }
};

struct ExperimentKeyHash {
  std::size_t operator()(const ExperimentKey& k) const {
    return std::hash<std::string>{}(k.experiment->controller) ^ (k.experiment->seed * 0x9e3779b97f4a7c15ULL);
  }
};

using ExperimentSet = std::unordered_set<ExperimentKey, ExperimentKeyHash>;

}  // namespace

int CachingEvaluator::price(const std::vector<Experiment>& batch) const {
  ExperimentSet fresh;
  for (const Experiment& e : batch)
    if (!cache_.find(e.controller, e.seed)) fresh.insert({&e});
  return static_cast<int>(fresh.size());
}

std::vector<Outcome> CachingEvaluator::evaluate(const std::vector<Experiment>& batch) {
  // The runs to simulate, each once, in the order they first appear.
  std::vector<Experiment> to_run;
  ExperimentSet seen;
  RunCounts counts;
  for (const Experiment& e : batch) {
    const bool kept = cache_.find(e.controller, e.seed) != nullptr;
    const bool first = seen.insert({&e}).second;
    if (first && (!kept || !serve_hits_)) to_run.push_back(e);
    if (first && !kept) ++counts.simulations;
    else ++counts.hits;
  }
  const std::vector<Outcome> ran = to_run.empty() ? std::vector<Outcome>{} : evaluator_.evaluate(to_run);
  for (std::size_t r = 0; r < to_run.size(); ++r) {
    const Outcome* kept = cache_.find(to_run[r].controller, to_run[r].seed);
    if (!kept) {
      cache_.add(to_run[r].controller, to_run[r].seed, ran[r]);
    } else if (kept->score != ran[r].score || kept->final_positions != ran[r].final_positions) {
      throw std::logic_error("the run cache disagrees with a simulation of '" + to_run[r].controller + "' on seed " +
                             std::to_string(to_run[r].seed) + ": a cached run must be what the simulation gives");
    }
  }
  std::vector<Outcome> out;
  out.reserve(batch.size());
  for (std::size_t k = 0; k < batch.size(); ++k) {
    const Experiment& e = batch[k];
    out.push_back(*cache_.find(e.controller, e.seed));
  }
  counts_.simulations += counts.simulations;
  counts_.hits += counts.hits;
  return out;
}

}  // namespace sms::exec
