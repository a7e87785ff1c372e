#pragma once
// Iterated racing (irace) as design-core.md section 1 describes it: an elitist race per
// iteration with the Friedman / Conover test (Wilcoxon with two left), uniform first
// sampling, then sampling around the elites with shrinking truncated normals and updated
// categorical probabilities, and soft restarts. It minimises a cost.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/design/parameter_space.hpp"

namespace sms::design {

// irace's testType: F-race (Friedman with Conover, Wilcoxon with two left; AutoMoDe's
// choice), or paired t-tests of every candidate against the one with the best mean, with R's
// p-value adjustments. F-race keeps what wins on most instances, the t-tests what is best on
// average.
enum class RaceTest { Friedman, TTest, TTestBonferroni, TTestHolm };
// irace's names: "F-test", "t-test", "t-test-bonferroni", "t-test-holm".
std::string_view race_test_name(RaceTest test);
std::optional<RaceTest> race_test_named(std::string_view name);
std::vector<std::string> race_test_names();  // irace's order, the default first
// The names as a list for messages: "F-test, t-test, t-test-bonferroni or t-test-holm".
std::string race_test_choices();

// One experiment: a configuration on an instance seed.
struct CostQuery {
  const Configuration* configuration = nullptr;
  std::uint64_t instance_seed = 0;
};

// How irace samples around a configuration: a probability vector per categorical parameter
// and a standard deviation per numeric one (empty vectors where a parameter is of the other kind).
struct SamplingModel {
  std::vector<std::vector<double>> probabilities;
  std::vector<double> sigma;
};

// A configuration to race from the first iteration on (irace's configurations file), with
// the sampling model it brings from an earlier run (none: irace's initial model).
struct StartConfiguration {
  Configuration configuration;
  std::optional<SamplingModel> model;
};

struct IraceSettings {
  int budget = 10000;  // simulations (experiments, unless `price` says some cost none)
  int first_test = 5;  // T_first
  int each_test = 1;   // T_each
  int mu = 5;
  double confidence = 0.95;
  bool soft_restart = true;
  int elitist_limit = 2;  // tests in a row without elimination that end a race
  RaceTest test = RaceTest::Friedman;
  std::uint64_t seed = 0;
  // What a batch of experiments costs of the budget; unset, one each. A cost function that
  // answers repeated experiments from a cache prices them at 0, so the budget counts simulations.
  std::function<int(const std::vector<CostQuery>&)> price;
  // The seed of the k-th instance the run draws; unset, irace's own generator draws them as
  // they are needed. A fixed list makes the instances of several irace runs the same.
  std::function<std::uint64_t(std::size_t)> instance_seed;
  // Raced in the first iteration before the uniform samples (at most N_1 of them are used).
  std::vector<StartConfiguration> start;
  // Above 1, the run goes on where another ended: it starts at this iteration, its elites the
  // start configurations (best first, at most N_min), sampling around them with their models.
  int first_iteration = 1;
  // With `price`, experiments may cost nothing: irace also ends after this many (0: no limit).
  int evaluation_limit = 0;
};

// floor(2 + log2 N_param): the planned number of iterations, and the survivors that end a race.
int irace_iterations(std::size_t parameters);
// N_j for iteration j (1-based) given its budget, the elites carried over and the old
// instances they have results on.
int irace_configurations(int iteration, int iteration_budget, const IraceSettings& settings, int elites, int old_instances);

struct EliteReport {
  Configuration configuration;
  double mean_cost = 0;
  int instances = 0;
};

struct IterationReport {
  int iteration = 0;
  int budget_used = 0;  // after the iteration
  int configurations = 0;
  int instances = 0;  // instances the race used
  std::vector<EliteReport> elites;
};

// Costs of a batch, in its order. May throw (exec::Cancelled to stop a design).
using BatchCost = std::function<std::vector<double>(const std::vector<CostQuery>&)>;

class IraceObserver {
 public:
  virtual ~IraceObserver() = default;
  virtual void on_experiments(int used, int budget) { (void)used, (void)budget; }
  virtual void on_iteration(const IterationReport& report) { (void)report; }
};

struct IraceResult {
  EliteReport best;
  int budget_used = 0;  // as `price` counts
  int evaluations = 0;  // experiments, priced or not
  std::vector<StartConfiguration> final_elites;  // best first, with their sampling models
  std::vector<IterationReport> history;
  bool stopped = false;  // the cost function threw exec::Cancelled; best is the last known
};

IraceResult run_irace(const ParameterSpace& space, const BatchCost& cost, const IraceSettings& settings, IraceObserver* observer);

}  // namespace sms::design
