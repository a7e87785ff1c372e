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

namespace {

bool made_before(const RunCache& cache, const std::optional<std::size_t>& index) { return index && *index < cache.horizon(); }

}  // namespace

int CachingEvaluator::price(const std::vector<Experiment>& batch) const {
  ExperimentSet fresh;
  for (const Experiment& e : batch)
    if (!made_before(cache_, cache_.index_of(e.controller, e.seed))) fresh.insert({&e});
  return static_cast<int>(fresh.size());
}

std::vector<Outcome> CachingEvaluator::evaluate(const std::vector<Experiment>& batch) {
  // The runs to simulate, each once, in the order they first appear; while replaying, the
  // runs made again (answered from the cache) in that order too.
  std::vector<Experiment> to_run;
  std::vector<std::size_t> replayed;
  ExperimentSet seen;
  RunCounts counts;
  for (const Experiment& e : batch) {
    const auto index = cache_.index_of(e.controller, e.seed);
    const bool before = made_before(cache_, index);
    const bool first = seen.insert({&e}).second;
    if (!first || before) {
      ++counts.hits;
      if (first && !serve_hits_) to_run.push_back(e);
      continue;
    }
    ++counts.simulations;
    if (index) {
      replayed.push_back(*index);
      if (!serve_hits_) to_run.push_back(e);
    } else {
      if (cache_.replaying())
        throw ReplayDiverged("the replayed design asked for a run its cache does not hold ('" + e.controller + "' on seed " +
                             std::to_string(e.seed) + ")");
      to_run.push_back(e);
    }
  }
  for (std::size_t index : replayed)
    if (!cache_.pass(index))
      throw ReplayDiverged("the replayed design made its runs in another order than its cache holds them (run " + std::to_string(index) +
                           " came where run " + std::to_string(cache_.horizon()) + " was made)");
  const std::vector<Outcome> ran = to_run.empty() ? std::vector<Outcome>{} : evaluator_.evaluate(to_run);
  for (std::size_t r = 0; r < to_run.size(); ++r) {
    const Outcome* kept = cache_.find(to_run[r].controller, to_run[r].seed);
    if (!kept) {
      cache_.add(to_run[r].controller, to_run[r].seed, ran[r]);
    } else if (kept->score != ran[r].score || kept->final_positions != ran[r].final_positions ||
               kept->earlier_positions != ran[r].earlier_positions || kept->trips != ran[r].trips ||
               kept->moment_positions != ran[r].moment_positions) {
      throw std::logic_error("the run cache disagrees with a simulation of '" + to_run[r].controller + "' on seed " +
                             std::to_string(to_run[r].seed) + ": a cached run must be what the simulation gives");
    }
  }
  std::vector<Outcome> out;
  out.reserve(batch.size());
  for (const Experiment& e : batch) out.push_back(*cache_.find(e.controller, e.seed));
  counts_.simulations += counts.simulations;
  counts_.hits += counts.hits;
  return out;
}

}  // namespace sms::exec
