// irace: its budget formulas, the Chocolate grammar, and races on problems with a known answer.
#include <doctest/doctest.h>

#include <algorithm>
#include <map>
#include <set>

#include "core/design/chocolate_grammar.hpp"
#include "core/design/irace.hpp"
#include "core/control/fsm_config.hpp"
#include "core/formats/irace_parameters.hpp"
#include "test_support.hpp"
#include "core/exec/evaluator.hpp"
#include "core/random/rng.hpp"

using namespace sms;
using namespace sms::design;
using doctest::Approx;

TEST_CASE("budget formulas: 133 parameters give 9 iterations, and B = 10,000 gives N_1 = 185") {
  CHECK(chocolate_space().size() == 133);
  CHECK(irace_iterations(133) == 9);
  const IraceSettings s;
  CHECK(irace_configurations(1, 10000 / 9, s, 0, 0) == 185);
  CHECK(irace_configurations(2, 1100, s, 9, 8) == (1100 + 9 * 8) / 9);  // max(mu + 2, 8 + 1) = 9
}

TEST_CASE("every point of the Chocolate grammar is a valid fsm-config, and comes back") {
  Rng rng(9);
  const ParameterSpace& space = chocolate_space();
  std::set<int> state_counts;
  for (int trial = 0; trial < 500; ++trial) {
    Configuration c(space.size(), kInactive);
    for (std::size_t i = 0; i < space.size(); ++i) {
      const Parameter& p = space.parameters[i];
      if (!p.active_in(c)) continue;
      const double upper = p.upper_for(c);
      c[i] = p.type == ParameterType::Real ? std::round(rng.uniform(p.lower, upper) * 100) / 100
                                           : std::floor(rng.uniform(p.lower, upper + 1 - 1e-9));
    }
    const std::string text = to_fsm_config(c);
    const auto parsed = parse_fsm_config(text);
    REQUIRE_MESSAGE(!parsed.error, text);
    const auto back = from_pfsm(*parsed.pfsm);
    REQUIRE(back);
    CHECK(same_configuration(*back, c));
    state_counts.insert(static_cast<int>(c[0]));
  }
  CHECK(state_counts.size() == 4);
  CHECK_FALSE(from_pfsm(control::PfsmDescription{}));
}

namespace {

// A two-parameter space with a known optimum and noisy costs.
ParameterSpace toy_space() {
  ParameterSpace s;
  s.parameters.push_back({"x", ParameterType::Real, 0, 10, 2, {}, {}});
  s.parameters.push_back({"k", ParameterType::Categorical, 0, 3, 0, {}, {}});
  s.parameters.push_back({"n", ParameterType::Integer, 1, 20, 0, [](const Configuration& c) { return c[1] == 2; }, {}});
  return s;
}

double toy_cost(const Configuration& c, std::uint64_t seed) {
  Rng noise(seed);
  const double n = is_active(c[2]) ? c[2] : 20;
  return (c[0] - 7.3) * (c[0] - 7.3) + (c[1] == 2 ? 0 : 3) + 0.1 * std::abs(n - 4) + noise.normal(0, 0.5);
}

// A batch cost that applies one configuration's cost to each query.
BatchCost batch_of(double (*cost)(const Configuration&, std::uint64_t)) {
  return [cost](const std::vector<CostQuery>& batch) {
    std::vector<double> out;
    for (const CostQuery& q : batch) out.push_back(cost(*q.configuration, q.instance_seed));
    return out;
  };
}

}  // namespace

TEST_CASE("irace finds the optimum of a noisy toy problem within its budget, deterministically") {
  const ParameterSpace space = toy_space();
  int calls = 0;
  const BatchCost cost = [&](const std::vector<CostQuery>& batch) {
    ++calls;
    std::vector<double> out;
    for (const CostQuery& q : batch) out.push_back(toy_cost(*q.configuration, q.instance_seed));
    return out;
  };
  IraceSettings s;
  s.budget = 1500;
  s.seed = 3;
  const IraceResult a = run_irace(space, cost, s, nullptr);
  CHECK(a.budget_used <= s.budget);
  CHECK(a.budget_used > s.budget * 0.7);
  CHECK(a.best.configuration[1] == 2);
  CHECK(a.best.configuration[0] == Approx(7.3).epsilon(0.1));
  CHECK(a.history.size() >= 3);
  const IraceResult b = run_irace(space, cost, s, nullptr);
  CHECK(same_configuration(a.best.configuration, b.best.configuration));
  CHECK(a.budget_used == b.budget_used);
}

TEST_CASE("irace beats random search at equal budget on the toy problem") {
  const ParameterSpace space = toy_space();
  const BatchCost cost = batch_of(toy_cost);
  int irace_wins = 0;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    IraceSettings s;
    s.budget = 600;
    s.seed = seed;
    const auto best = run_irace(space, cost, s, nullptr).best.configuration;
    // Random search: 60 configurations x 10 instances, the best mean.
    Rng rng(seed + 100);
    double best_random = 1e9;
    Configuration random_best;
    for (int k = 0; k < 60; ++k) {
      Configuration c{std::round(rng.uniform(0, 10) * 100) / 100, static_cast<double>(rng.below(4)), std::floor(rng.uniform(1, 21))};
      normalise(space, c);
      double mean = 0;
      for (int i = 0; i < 10; ++i) mean += toy_cost(c, 1000 + static_cast<std::uint64_t>(i)) / 10;
      if (mean < best_random) {
        best_random = mean;
        random_best = c;
      }
    }
    double irace_true = 0, random_true = 0;
    for (int i = 0; i < 200; ++i) {
      irace_true += toy_cost(best, 50000 + static_cast<std::uint64_t>(i));
      random_true += toy_cost(random_best, 50000 + static_cast<std::uint64_t>(i));
    }
    irace_wins += irace_true < random_true ? 1 : 0;
  }
  CHECK(irace_wins >= 4);
}

TEST_CASE("a stopped irace keeps the best configuration it knows") {
  const ParameterSpace space = toy_space();
  int batches = 0;
  const BatchCost cost = [&](const std::vector<CostQuery>& batch) -> std::vector<double> {
    if (++batches > 8) throw exec::Cancelled();
    std::vector<double> out;
    for (const CostQuery& q : batch) out.push_back(toy_cost(*q.configuration, q.instance_seed));
    return out;
  };
  IraceSettings s;
  s.budget = 5000;
  const IraceResult r = run_irace(space, cost, s, nullptr);
  CHECK(r.stopped);
  CHECK(r.budget_used < 5000);
  CHECK_FALSE(r.best.configuration.empty());
}

TEST_CASE("the committed irace parameter file is the Chocolate grammar") {
  const std::string committed = test::read_file(test::source_dir() / "tests/irace/parameters-chocolate.txt");
  CHECK(committed == write_irace_parameters(chocolate_space()));
  CHECK(std::count(committed.begin(), committed.end(), '\n') == 134);  // a header and 133 parameters
}

TEST_CASE("a race runs the instances between two statistical tests as one batch") {
  const ParameterSpace space = toy_space();
  for (int each_test : {1, 2}) {
    CAPTURE(each_test);
    std::vector<std::vector<std::uint64_t>> batch_seeds;
    std::vector<std::size_t> batch_sizes;
    const BatchCost cost = [&](const std::vector<CostQuery>& batch) {
      std::vector<std::uint64_t> seeds;
      std::vector<double> out;
      for (const CostQuery& q : batch) {
        if (std::find(seeds.begin(), seeds.end(), q.instance_seed) == seeds.end()) seeds.push_back(q.instance_seed);
        out.push_back(toy_cost(*q.configuration, q.instance_seed));
      }
      batch_seeds.push_back(seeds);
      batch_sizes.push_back(batch.size());
      return out;
    };
    IraceSettings s;
    s.budget = 1500;
    s.seed = 5;
    s.each_test = each_test;
    const IraceResult r = run_irace(space, cost, s, nullptr);
    REQUIRE(batch_seeds.size() > 2);
    // Before the first test: T_first instances, every configuration on each of them.
    CHECK(batch_seeds[0].size() == static_cast<std::size_t>(s.first_test));
    CHECK(batch_sizes[0] == static_cast<std::size_t>(s.first_test * r.history.front().configurations));
    // Then one test every T_each instances (fewer at the end of a race or of the budget).
    for (std::size_t b = 1; b < batch_seeds.size(); ++b) CHECK(batch_seeds[b].size() <= static_cast<std::size_t>(std::max(each_test, s.first_test)));
    CHECK(r.budget_used <= s.budget);
  }
}

namespace {

// Two kinds of configuration: "risky" ones (k = 0) beat "steady" ones (k = 1) by 1 on four
// instances in five and lose by 9 on the fifth, so they win most races but are worse on
// average (-8 against -9). x only tells configurations apart.
ParameterSpace risky_or_steady_space() {
  ParameterSpace s;
  s.parameters.push_back({"k", ParameterType::Categorical, 0, 1, 0, {}, {}});
  s.parameters.push_back({"x", ParameterType::Real, 0, 10, 2, {}, {}});
  return s;
}

double risky_or_steady_cost(const Configuration& c, std::uint64_t seed) {
  Rng instance(seed);
  const bool bad_instance = instance.below(5) == 0;
  const double base = c[0] == 0 ? (bad_instance ? 0 : -10) : -9;
  return base + 0.001 * (c[1] - 5) * (c[1] - 5) + instance.uniform(0, 0.1);
}

}  // namespace

TEST_CASE("with a t-test race irace picks the best on average, with F-race what wins most often") {
  const ParameterSpace space = risky_or_steady_space();
  const BatchCost cost = batch_of(risky_or_steady_cost);
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    CAPTURE(seed);
    IraceSettings s;
    s.budget = 600;
    s.seed = seed;
    CHECK(run_irace(space, cost, s, nullptr).best.configuration[0] == 0);
    for (RaceTest t : {RaceTest::TTest, RaceTest::TTestBonferroni, RaceTest::TTestHolm}) {
      s.test = t;
      CHECK(run_irace(space, cost, s, nullptr).best.configuration[0] == 1);
    }
  }
}

namespace {

// Costs that remember what they were asked: a cache keyed by configuration and instance, and
// its price (what it has not seen yet), as Demonstration-Cho's incremental protocol has them.
struct RememberingCost {
  std::map<std::pair<std::string, std::uint64_t>, double> seen;
  int computed = 0;
  static std::string key(const Configuration& c) {
    std::string k;
    for (double v : c) k += std::to_string(v) + ",";
    return k;
  }
  BatchCost cost() {
    return [this](const std::vector<CostQuery>& batch) {
      std::vector<double> out;
      for (const CostQuery& q : batch) {
        const auto [it, added] = seen.try_emplace({key(*q.configuration), q.instance_seed}, 0.0);
        if (added) {
          it->second = toy_cost(*q.configuration, q.instance_seed);
          ++computed;
        }
        out.push_back(it->second);
      }
      return out;
    };
  }
  std::function<int(const std::vector<CostQuery>&)> price() {
    return [this](const std::vector<CostQuery>& batch) {
      std::set<std::pair<std::string, std::uint64_t>> fresh;
      for (const CostQuery& q : batch)
        if (!seen.count({key(*q.configuration), q.instance_seed})) fresh.insert({key(*q.configuration), q.instance_seed});
      return static_cast<int>(fresh.size());
    };
  }
};

}  // namespace

TEST_CASE("with a price, irace's budget counts what costs, and experiments that cost nothing are extra") {
  const ParameterSpace space = toy_space();
  RememberingCost memory;
  const std::vector<std::uint64_t> instances{11, 22, 33, 44, 55, 66, 77, 88, 99, 111, 222, 333, 444, 555, 666, 777, 888, 999};
  IraceSettings s;
  s.budget = 400;
  s.seed = 4;
  s.price = memory.price();
  s.instance_seed = [&](std::size_t k) { return k < instances.size() ? instances[k] : 5000 + k; };
  const IraceResult first = run_irace(space, memory.cost(), s, nullptr);
  CHECK(first.budget_used <= s.budget);
  CHECK(first.budget_used == memory.computed);
  CHECK(first.evaluations == first.budget_used);  // nothing was known before
  // A second run over the same instances, started from the first's elites: their old
  // experiments cost nothing, so it makes more of them than its budget.
  for (const StartConfiguration& e : first.final_elites) s.start.push_back({e.configuration, std::nullopt});
  s.seed = 5;
  const int before = memory.computed;
  const IraceResult second = run_irace(space, memory.cost(), s, nullptr);
  CHECK(second.budget_used == memory.computed - before);
  CHECK(second.budget_used <= s.budget);
  CHECK(second.evaluations > second.budget_used);
  for (const auto& [key, cost] : memory.seen) {
    const std::uint64_t seed = key.second;
    CHECK((std::find(instances.begin(), instances.end(), seed) != instances.end() || seed >= 5000));
  }
}

TEST_CASE("start configurations race in the first iteration, with the models they bring") {
  const ParameterSpace space = toy_space();
  std::vector<Configuration> first_batch;
  bool first = true;
  const BatchCost cost = [&](const std::vector<CostQuery>& batch) {
    std::vector<double> out;
    for (const CostQuery& q : batch) {
      if (first) first_batch.push_back(*q.configuration);
      out.push_back(toy_cost(*q.configuration, q.instance_seed));
    }
    first = false;
    return out;
  };
  IraceSettings s;
  s.budget = 600;
  s.seed = 8;
  const Configuration optimum{7.3, 2, 4};
  SamplingModel narrow;
  for (const Parameter& p : space.parameters) {
    const bool categorical = p.type == ParameterType::Categorical;
    narrow.probabilities.emplace_back(categorical ? 4 : 0, categorical ? 0.25 : 0);
    narrow.sigma.push_back(categorical ? 0 : 0.01);
  }
  s.start = {{optimum, narrow}, {optimum, std::nullopt}, {Configuration{1, 0, kInactive}, std::nullopt}};
  const IraceResult r = run_irace(space, cost, s, nullptr);
  // The duplicate is raced once; both distinct ones are in the first batch.
  const auto count = [&](const Configuration& c) {
    return std::count_if(first_batch.begin(), first_batch.end(), [&](const Configuration& b) { return same_configuration(b, c); });
  };
  CHECK(count(optimum) == s.first_test);
  CHECK(count(Configuration{1, 0, kInactive}) == s.first_test);
  CHECK(r.best.configuration[1] == 2);
  CHECK(r.best.configuration[0] == Approx(7.3).epsilon(0.05));
  REQUIRE_FALSE(r.final_elites.empty());
  CHECK(same_configuration(r.final_elites.front().configuration, r.best.configuration));
  CHECK(r.final_elites.front().model.has_value());
}

TEST_CASE("an irace whose experiments all cost nothing ends at its evaluation limit") {
  const ParameterSpace space = toy_space();
  IraceSettings s;
  s.budget = 300;
  s.seed = 2;
  s.price = [](const std::vector<CostQuery>&) { return 0; };
  s.evaluation_limit = 2000;
  const IraceResult r = run_irace(space, batch_of(toy_cost), s, nullptr);
  CHECK(r.budget_used == 0);
  CHECK(r.evaluations <= 2000);
  CHECK(r.evaluations > 1500);
  CHECK_FALSE(r.best.configuration.empty());
}

TEST_CASE("an irace that goes on from elites samples around them from its first iteration, with their models") {
  const ParameterSpace space = toy_space();
  std::vector<Configuration> raced;  // the first batch's configurations
  const BatchCost cost = [&](const std::vector<CostQuery>& batch) {
    std::vector<double> out;
    const bool first = raced.empty();
    for (const CostQuery& q : batch) {
      if (first) raced.push_back(*q.configuration);
      out.push_back(toy_cost(*q.configuration, q.instance_seed));
    }
    return out;
  };
  SamplingModel narrow;
  for (const Parameter& p : space.parameters) {
    const bool categorical = p.type == ParameterType::Categorical;
    narrow.probabilities.emplace_back(categorical ? 4 : 0, 0.0);
    if (categorical) narrow.probabilities.back()[2] = 1;  // the elite's own category, always
    narrow.sigma.push_back(categorical ? 0 : 0.2);
  }
  IraceSettings s;
  s.budget = 600;
  s.seed = 4;
  s.first_iteration = 2;
  s.start = {{Configuration{6.5, 2, 4}, narrow}};
  const IraceResult r = run_irace(space, cost, s, nullptr);
  REQUIRE_FALSE(raced.empty());
  // No uniform sampling: the first configurations raced are drawn around the elite with its model
  // (irace caps a category's probability, so some have others), far more than a uniform draw's 25%.
  const auto near_elite = [](const std::vector<Configuration>& cs) {
    return static_cast<double>(std::count_if(cs.begin(), cs.end(), [](const Configuration& c) { return c[1] == 2 && std::abs(c[0] - 6.5) < 2; })) /
           static_cast<double>(cs.size());
  };
  CHECK(near_elite(raced) > 0.5);
  CHECK(r.history.front().iteration == 2);
  CHECK(r.best.configuration[1] == 2);
  CHECK(r.best.configuration[0] == Approx(7.3).epsilon(0.1));
  // From its first iteration, the same start configuration races among uniform samples.
  raced.clear();
  s.first_iteration = 1;
  run_irace(space, cost, s, nullptr);
  CHECK(near_elite(raced) < 0.25);
}
