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

struct IraceSettings {
  int budget = 10000;  // experiments
  int first_test = 5;  // T_first
  int each_test = 1;   // T_each
  int mu = 5;
  double confidence = 0.95;
  bool soft_restart = true;
  int elitist_limit = 2;  // tests in a row without elimination that end a race
  RaceTest test = RaceTest::Friedman;
  std::uint64_t seed = 0;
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

// One experiment: a configuration on an instance seed.
struct CostQuery {
  const Configuration* configuration = nullptr;
  std::uint64_t instance_seed = 0;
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
  int budget_used = 0;
  std::vector<IterationReport> history;
  bool stopped = false;  // the cost function threw exec::Cancelled; best is the last known
};

IraceResult run_irace(const ParameterSpace& space, const BatchCost& cost, const IraceSettings& settings, IraceObserver* observer);

}  // namespace sms::design
