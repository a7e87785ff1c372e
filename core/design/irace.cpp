#include "core/design/irace.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/design/name_table.hpp"
#include "core/design/race_elimination.hpp"
#include "core/exec/evaluator.hpp"
#include "core/random/rng.hpp"

namespace sms::design {

namespace {

constexpr std::pair<RaceTest, std::string_view> kRaceTestNames[] = {
    {RaceTest::Friedman, "F-test"}, {RaceTest::TTest, "t-test"}, {RaceTest::TTestBonferroni, "t-test-bonferroni"}, {RaceTest::TTestHolm, "t-test-holm"}};

}  // namespace

std::string_view race_test_name(RaceTest test) { return name_in(kRaceTestNames, test); }
std::optional<RaceTest> race_test_named(std::string_view name) { return value_named(kRaceTestNames, name); }
std::vector<std::string> race_test_names() { return names_in(kRaceTestNames); }
std::string race_test_choices() { return choice_list(race_test_names()); }

int irace_iterations(std::size_t parameters) {
  return static_cast<int>(std::floor(2 + std::log2(static_cast<double>(std::max<std::size_t>(parameters, 1)))));
}

int irace_configurations(int iteration, int iteration_budget, const IraceSettings& s, int elites, int old_instances) {
  const int first = std::max(s.mu, s.first_test) + s.each_test * std::min(5, iteration);
  if (iteration == 1 || elites == 0) return std::min(1024, iteration_budget / first);
  const int per = std::max(s.mu + s.each_test * std::min(5, iteration), old_instances + 1);
  return std::min(1024, (iteration_budget + elites * old_instances) / per);
}

namespace {

// Each configuration carries its own sampling model; new configurations inherit their parent's.
using Model = SamplingModel;

struct Candidate {
  Configuration configuration;
  Model model;
  std::vector<double> costs;  // by instance index, NaN where not run
  bool alive = true;
  bool elite = false;
};

constexpr double kNotRun = std::numeric_limits<double>::quiet_NaN();

class Irace {
 public:
  Irace(const ParameterSpace& space, const BatchCost& cost, const IraceSettings& settings, IraceObserver* observer)
      : space_(space), cost_(cost), s_(settings), observer_(observer), rng_(settings.seed),
        planned_iterations_(irace_iterations(space.size())), minimum_survivors_(planned_iterations_) {}

  IraceResult run() {
    IraceResult result;
    try {
      if (s_.first_iteration > 1) adopt_start_as_elites();
      for (int iteration = std::max(1, s_.first_iteration);; ++iteration) {
        if (!iterate(iteration)) break;
        result.history.push_back(report(iteration));
        if (observer_) observer_->on_iteration(result.history.back());
      }
    } catch (const exec::Cancelled&) {
      result.stopped = true;
      settle_interrupted_race();
    }
    result.budget_used = used_;
    result.evaluations = evaluations_;
    if (!elites_.empty()) result.best = elite_report(elites_.front());
    for (std::size_t e : elites_) result.final_elites.push_back({candidates_[e].configuration, candidates_[e].model});
    return result;
  }

 private:
  // One iteration: sample, race, keep the elites. False when the budget cannot pay for one.
  bool iterate(int iteration) {
    const int remaining = s_.budget - used_;
    const int iterations_left = std::max(planned_iterations_, iteration) - iteration + 1;
    const int iteration_budget = remaining / iterations_left;
    const int old_instances = static_cast<int>(seeds_.size());
    const int n = irace_configurations(iteration, iteration_budget, s_, static_cast<int>(elites_.size()), old_instances);
    const int fresh = n - static_cast<int>(elites_.size());
    if (fresh < 1 || iteration_budget < s_.first_test) return false;
    if (s_.evaluation_limit > 0 && evaluations_ >= s_.evaluation_limit) return false;
    std::vector<std::size_t> race = elites_;
    configurations_before_ = static_cast<int>(candidates_.size()) - static_cast<int>(elites_.size());
    if (iteration == 1 || elites_.empty()) {
      int k = iteration == 1 ? add_start_configurations(fresh, race) : 0;
      for (; k < fresh; ++k) race.push_back(add_candidate(sample_uniform(), initial_model()));
    } else {
      update_models(iteration, fresh);
      for (int k = 0; k < fresh; ++k) race.push_back(sample_from_elites(fresh));
    }
    race_configurations(iteration, race, iteration_budget, old_instances);
    return true;
  }

  // ---------------------------------------------------------------- sampling

  Model initial_model() const {
    Model m;
    for (const Parameter& p : space_.parameters) {
      const bool categorical = p.type == ParameterType::Categorical;
      m.probabilities.emplace_back(categorical ? static_cast<std::size_t>(p.upper + 1) : 0, categorical ? 1 / (p.upper + 1) : 0);
      m.sigma.push_back(categorical ? 0 : (p.upper - p.lower) / 2);
    }
    return m;
  }

  Configuration sample_uniform() { return uniform_configuration(space_, rng_); }

  bool fits(const Model& m) const {
    if (m.probabilities.size() != space_.size() || m.sigma.size() != space_.size()) return false;
    for (std::size_t i = 0; i < space_.size(); ++i) {
      const Parameter& p = space_.parameters[i];
      const std::size_t categories = p.type == ParameterType::Categorical ? static_cast<std::size_t>(p.upper + 1) : 0;
      if (m.probabilities[i].size() != categories) return false;
    }
    return true;
  }

  // A run that goes on where another ended: the start configurations, best first, are the
  // elites its first iteration samples around (with no results yet: the race runs them again).
  // They take at most half of that iteration's configurations, so that it samples new ones.
  void adopt_start_as_elites() {
    const int j = s_.first_iteration;
    const int first_budget = s_.budget / (std::max(planned_iterations_, j) - j + 1);
    const int room = std::min(minimum_survivors_, std::max(1, irace_configurations(j, first_budget, s_, 0, 0) / 2));
    for (const StartConfiguration& start : s_.start) {
      if (static_cast<int>(elites_.size()) >= room) break;
      Configuration c = start.configuration;
      normalise(space_, c);
      if (!is_new(c)) continue;
      elites_.push_back(add_candidate(std::move(c), start.model && fits(*start.model) ? *start.model : initial_model()));
    }
  }

  // The settings' start configurations, up to `room` distinct ones; returns how many joined.
  int add_start_configurations(int room, std::vector<std::size_t>& race) {
    int added = 0;
    for (const StartConfiguration& start : s_.start) {
      if (added >= room) break;
      Configuration c = start.configuration;
      normalise(space_, c);
      if (!is_new(c)) continue;
      race.push_back(add_candidate(std::move(c), start.model && fits(*start.model) ? *start.model : initial_model()));
      ++added;
    }
    return added;
  }

  double truncated_normal(double mean, double sigma, double low, double high) {
    if (sigma <= 0 || high <= low) return std::clamp(mean, low, high);
    for (int attempt = 0; attempt < 1000; ++attempt) {
      const double v = rng_.normal(mean, sigma);
      if (v >= low && v <= high) return v;
    }
    return std::clamp(mean, low, high);
  }

  Configuration sample_around(const Candidate& parent) {
    Configuration c(space_.size(), kInactive);
    for (std::size_t i = 0; i < space_.size(); ++i) {
      const Parameter& p = space_.parameters[i];
      if (!p.active_in(c)) continue;
      const double from = parent.configuration[i];
      const double upper = p.upper_for(c);
      if (p.type == ParameterType::Categorical) {
        c[i] = static_cast<double>(pick(parent.model.probabilities[i]));
      } else if (!is_active(from)) {
        c[i] = uniform_value(p, c, rng_);
      } else if (p.type == ParameterType::Integer) {
        const double v = truncated_normal(from + 0.5, parent.model.sigma[i], p.lower, upper + 1 - 1e-9);
        c[i] = std::min(upper, std::floor(v));
      } else {
        c[i] = round_to_digits(p, truncated_normal(from, parent.model.sigma[i], p.lower, upper));
      }
    }
    return c;
  }

  std::size_t pick(const std::vector<double>& weights) {
    const double total = std::accumulate(weights.begin(), weights.end(), 0.0);
    double u = rng_.uniform() * total;
    for (std::size_t k = 0; k < weights.size(); ++k) {
      if (u < weights[k]) return k;
      u -= weights[k];
    }
    return weights.size() - 1;
  }

  // A parent by rank (weight N_elite - rank + 1), a child around it; a child identical to a
  // known configuration triggers a soft restart of the parent's model and one resample.
  std::size_t sample_from_elites(int fresh) {
    const std::size_t n = elites_.size();
    std::vector<double> weights;
    for (std::size_t r = 0; r < n; ++r) weights.push_back(static_cast<double>(n - r));
    for (int attempt = 0; attempt < 100; ++attempt) {
      Candidate& parent = candidates_[elites_[pick(weights)]];
      Configuration child = sample_around(parent);
      if (is_new(child)) return add_candidate(std::move(child), parent.model);
      if (s_.soft_restart) {
        soft_restart(parent.model, fresh);
        child = sample_around(parent);
        if (is_new(child)) return add_candidate(std::move(child), parent.model);
      }
    }
    return add_candidate(sample_uniform(), initial_model());  // the space is nearly exhausted
  }

  bool is_new(const Configuration& c) const {
    return std::none_of(candidates_.begin(), candidates_.end(),
                        [&](const Candidate& k) { return same_configuration(k.configuration, c); });
  }

  void soft_restart(Model& m, int fresh) const {
    const double n_param = static_cast<double>(space_.size());
    for (std::size_t i = 0; i < space_.size(); ++i) {
      const Parameter& p = space_.parameters[i];
      if (p.type == ParameterType::Categorical) {
        auto& probabilities = m.probabilities[i];
        const double top = *std::max_element(probabilities.begin(), probabilities.end());
        for (double& v : probabilities) v = 0.9 * v + 0.1 * top;
        normalise_probabilities(probabilities);
      } else {
        const double initial = (p.upper - p.lower) / 2;
        m.sigma[i] = std::min(m.sigma[i] * std::pow(fresh, 2 / n_param), initial * std::pow(1.0 / fresh, 1 / n_param));
      }
    }
  }

  static void normalise_probabilities(std::vector<double>& probabilities) {
    const double total = std::accumulate(probabilities.begin(), probabilities.end(), 0.0);
    if (total > 0)
      for (double& v : probabilities) v /= total;
  }

  // Before sampling iteration j: every elite's categorical probabilities move toward its own
  // values, capped; every elite's standard deviations shrink.
  void update_models(int iteration, int fresh) {
    const double n_param = static_cast<double>(space_.size());
    const double weight = std::min(1.0, static_cast<double>(iteration - 1) / planned_iterations_);
    const double cap = std::pow(0.2, 1 / n_param);
    const double shrink = std::pow(1.0 / fresh, 1 / n_param);
    for (std::size_t e : elites_) {
      Candidate& elite = candidates_[e];
      for (std::size_t i = 0; i < space_.size(); ++i) {
        if (space_.parameters[i].type != ParameterType::Categorical) {
          elite.model.sigma[i] *= shrink;
          continue;
        }
        auto& probabilities = elite.model.probabilities[i];
        for (std::size_t v = 0; v < probabilities.size(); ++v) {
          const bool own = is_active(elite.configuration[i]) && static_cast<std::size_t>(elite.configuration[i]) == v;
          probabilities[v] = probabilities[v] * (1 - weight) + (own ? weight : 0);
        }
        for (double& v : probabilities) v = std::min(v, cap);
        normalise_probabilities(probabilities);
      }
    }
  }

  std::size_t add_candidate(Configuration c, Model model) {
    normalise(space_, c);
    candidates_.push_back({std::move(c), std::move(model), std::vector<double>(seeds_.size(), kNotRun)});
    return candidates_.size() - 1;
  }

  // ---------------------------------------------------------------- racing

  std::size_t new_instance() {
    seeds_.push_back(s_.instance_seed ? s_.instance_seed(seeds_.size()) : rng_.next() >> 1);
    for (Candidate& c : candidates_) c.costs.push_back(kNotRun);
    return seeds_.size() - 1;
  }

  // The instance the race uses at position `step`: in later iterations one new instance,
  // then the old ones in order, then new ones.
  std::size_t instance_at(int step, int iteration, int old_instances, std::vector<std::size_t>& order) {
    while (static_cast<int>(order.size()) <= step) {
      const int position = static_cast<int>(order.size());
      if (iteration > 1 && position >= 1 && position <= old_instances) order.push_back(static_cast<std::size_t>(position - 1));
      else order.push_back(new_instance());
    }
    return order[static_cast<std::size_t>(step)];
  }

  void race_configurations(int iteration, std::vector<std::size_t> alive, int iteration_budget, int old_instances) {
    for (std::size_t e : elites_) candidates_[e].elite = true;
    std::vector<std::size_t>& order = race_order_;
    order.clear();
    race_alive_ = alive;
    const int start_used = used_;
    int quiet_tests = 0;
    // Instances between two statistical tests are run as one batch: nothing the race decides
    // can change in between, and one large batch keeps many cores busy where one instance's
    // handful of runs would not (docs/cluster.md). The runs and their seeds are the same.
    std::vector<std::pair<std::size_t, std::size_t>> pending;  // (candidate, instance)
    for (int step = 0;; ++step) {
      const std::size_t instance = instance_at(step, iteration, old_instances, order);
      std::vector<std::size_t> to_run;
      for (std::size_t c : alive)
        if (!is_active(candidates_[c].costs[instance])) to_run.push_back(c);
      const bool over_evaluations =
          s_.evaluation_limit > 0 && evaluations_ + static_cast<int>(pending.size() + to_run.size()) > s_.evaluation_limit;
      if (over_evaluations || used_ - start_used + price_of(pending, to_run, instance) > iteration_budget) {
        order.resize(static_cast<std::size_t>(step));  // this instance was not run
        run_batch(pending);
        break;
      }
      for (std::size_t c : to_run) pending.emplace_back(c, instance);
      const int seen = step + 1;
      // Elites keep their old results; they cannot be dropped until the race has seen them.
      const bool elites_protected = iteration > 1 && seen < old_instances + 1;
      const bool test_now = seen >= s_.first_test && (seen - s_.first_test) % s_.each_test == 0 && alive.size() > 1;
      const bool may_end = static_cast<int>(alive.size()) <= minimum_survivors_ && !elites_protected && seen >= s_.first_test;
      if (!test_now && !may_end) continue;
      run_batch(pending);
      pending.clear();
      if (test_now) {
        const std::size_t before = alive.size();
        alive = eliminate(alive, order, elites_protected);
        race_alive_ = alive;
        quiet_tests = alive.size() < before ? 0 : quiet_tests + 1;
        if (!elites_protected && quiet_tests >= s_.elitist_limit && iteration > 1) break;
      }
      if (static_cast<int>(alive.size()) <= minimum_survivors_ && !elites_protected && seen >= s_.first_test) break;
    }
    race_instances_ = static_cast<int>(order.size());
    race_alive_.clear();
    for (std::size_t e : elites_) candidates_[e].elite = false;
    elites_ = rank(alive, order);
    if (static_cast<int>(elites_.size()) > minimum_survivors_) elites_.resize(static_cast<std::size_t>(minimum_survivors_));
  }

  // After a stop inside a race: rank what is alive on the instances all of it has finished.
  void settle_interrupted_race() {
    if (race_alive_.empty()) return;
    std::vector<std::size_t> complete;
    for (std::size_t i : race_order_) {
      const bool all = std::all_of(race_alive_.begin(), race_alive_.end(),
                                   [&](std::size_t c) { return is_active(candidates_[c].costs[i]); });
      if (all) complete.push_back(i);
    }
    if (complete.empty()) return;
    elites_ = rank(race_alive_, complete);
  }

  // What the runs pending and those of `instance` would cost of the budget together.
  int price_of(const std::vector<std::pair<std::size_t, std::size_t>>& pending, const std::vector<std::size_t>& to_run,
               std::size_t instance) const {
    if (!s_.price) return static_cast<int>(pending.size() + to_run.size());
    std::vector<CostQuery> batch = queries(pending);
    for (std::size_t c : to_run) batch.push_back({&candidates_[c].configuration, seeds_[instance]});
    return s_.price(batch);
  }

  std::vector<CostQuery> queries(const std::vector<std::pair<std::size_t, std::size_t>>& runs) const {
    std::vector<CostQuery> batch;
    for (const auto& [c, instance] : runs) batch.push_back({&candidates_[c].configuration, seeds_[instance]});
    return batch;
  }

  // Runs (candidate, instance) pairs as one batch and records their costs.
  void run_batch(const std::vector<std::pair<std::size_t, std::size_t>>& runs) {
    if (runs.empty()) return;
    const std::vector<CostQuery> batch = queries(runs);
    const int price = s_.price ? s_.price(batch) : static_cast<int>(batch.size());
    const std::vector<double> costs = cost_(batch);
    for (std::size_t k = 0; k < runs.size(); ++k) candidates_[runs[k].first].costs[runs[k].second] = costs[k];
    used_ += price;
    evaluations_ += static_cast<int>(batch.size());
    if (observer_) observer_->on_experiments(used_, s_.budget);
  }

  std::vector<std::vector<double>> cost_matrix(const std::vector<std::size_t>& who, const std::vector<std::size_t>& instances) const {
    std::vector<std::vector<double>> m;
    for (std::size_t i : instances) {
      std::vector<double> row;
      for (std::size_t c : who) row.push_back(candidates_[c].costs[i]);
      m.push_back(std::move(row));
    }
    return m;
  }

  std::vector<std::size_t> eliminate(const std::vector<std::size_t>& alive, const std::vector<std::size_t>& instances,
                                     bool elites_protected) const {
    const std::vector<bool> keep = race_survivors(cost_matrix(alive, instances), s_.test, s_.confidence);
    std::vector<std::size_t> out;
    for (std::size_t k = 0; k < alive.size(); ++k)
      if (keep[k] || (elites_protected && candidates_[alive[k]].elite)) out.push_back(alive[k]);
    return out;
  }

  // Best first: by the test's ranks over the race's instances (all alive candidates have
  // results on all of them), then by the mean cost.
  std::vector<std::size_t> rank(const std::vector<std::size_t>& alive, const std::vector<std::size_t>& instances) const {
    const std::vector<double> ranks =
        instances.empty() ? std::vector<double>(alive.size(), 0) : race_ranks(cost_matrix(alive, instances), s_.test);
    std::vector<std::size_t> order(alive.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      if (ranks[a] != ranks[b]) return ranks[a] < ranks[b];
      return mean_cost(candidates_[alive[a]]) < mean_cost(candidates_[alive[b]]);
    });
    std::vector<std::size_t> ranked;
    for (std::size_t k : order) ranked.push_back(alive[k]);
    return ranked;
  }

  static double mean_cost(const Candidate& c) {
    double sum = 0;
    int n = 0;
    for (double v : c.costs)
      if (is_active(v)) {
        sum += v;
        ++n;
      }
    return n ? sum / n : 0;
  }

  EliteReport elite_report(std::size_t index) const {
    const Candidate& c = candidates_[index];
    int n = 0;
    for (double v : c.costs) n += is_active(v) ? 1 : 0;
    return {c.configuration, mean_cost(c), n};
  }

  IterationReport report(int iteration) const {
    IterationReport r{iteration, used_, 0, race_instances_, {}};
    r.configurations = static_cast<int>(candidates_.size()) - configurations_before_;
    for (std::size_t e : elites_) r.elites.push_back(elite_report(e));
    return r;
  }

  const ParameterSpace& space_;
  const BatchCost& cost_;
  IraceSettings s_;
  IraceObserver* observer_;
  Rng rng_;
  int planned_iterations_;
  int minimum_survivors_;
  std::vector<Candidate> candidates_;
  std::vector<std::uint64_t> seeds_;
  std::vector<std::size_t> elites_;
  int used_ = 0;
  int evaluations_ = 0;
  std::vector<std::size_t> race_alive_, race_order_;  // the race under way
  int race_instances_ = 0;
  int configurations_before_ = 0;
};

}  // namespace

IraceResult run_irace(const ParameterSpace& space, const BatchCost& cost, const IraceSettings& settings, IraceObserver* observer) {
  return Irace(space, cost, settings, observer).run();
}

}  // namespace sms::design
