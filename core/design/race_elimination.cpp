#include "core/design/race_elimination.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/design/race_statistics.hpp"
#include "core/stats/summary.hpp"

namespace sms::design {

namespace {

std::vector<double> column(const RaceCosts& costs, std::size_t j) {
  std::vector<double> values;
  values.reserve(costs.size());
  for (const auto& row : costs) values.push_back(row[j]);
  return values;
}

double variance(const std::vector<double>& v) {
  const double sd = stats::summarise(v).sd;
  return sd * sd;
}

// R's all.equal on two numbers: a relative difference (absolute near zero) within 1.5e-8.
bool nearly_equal(double reference, double value) {
  constexpr double kTolerance = 1.5e-8;
  const double scale = std::abs(reference) > kTolerance ? std::abs(reference) : 1.0;
  return std::abs(reference - value) / scale <= kTolerance;
}

std::vector<bool> wilcoxon_survivors(const RaceCosts& costs, double confidence) {
  const std::vector<double> a = column(costs, 0), b = column(costs, 1);
  const bool a_never_worse = std::equal(a.begin(), a.end(), b.begin(), [](double x, double y) { return x <= y; });
  const bool b_never_worse = std::equal(a.begin(), a.end(), b.begin(), [](double x, double y) { return x >= y; });
  if (a_never_worse) return {true, false};  // all tied included: the second goes, as in irace
  if (b_never_worse) return {false, true};
  if (wilcoxon_signed_rank(a, b).p_value >= 1 - confidence) return {true, true};
  return pseudo_median_difference(a, b) <= 0 ? std::vector<bool>{true, false} : std::vector<bool>{false, true};
}

std::vector<bool> friedman_survivors(const RaceCosts& costs, double confidence) {
  const std::size_t k = costs.front().size();
  if (k == 2) return wilcoxon_survivors(costs, confidence);
  const FriedmanResult f = friedman_test(costs);
  if (!(f.p_value < 1 - confidence)) return std::vector<bool>(k, true);
  std::vector<bool> keep(k, false);
  for (int j : conover_survivors(costs, f, confidence)) keep[static_cast<std::size_t>(j)] = true;
  return keep;
}

PValueAdjustment adjustment_of(RaceTest test) {
  switch (test) {
    case RaceTest::TTestBonferroni: return PValueAdjustment::Bonferroni;
    case RaceTest::TTestHolm: return PValueAdjustment::Holm;
    default: return PValueAdjustment::None;
  }
}

std::vector<bool> t_test_survivors(const RaceCosts& costs, RaceTest test, double confidence) {
  const std::size_t k = costs.front().size();
  const std::vector<double> means = race_ranks(costs, test);
  const std::size_t best = static_cast<std::size_t>(std::min_element(means.begin(), means.end()) - means.begin());
  const std::vector<double> best_costs = column(costs, best);
  constexpr double kConstant = 10 * std::numeric_limits<double>::epsilon();
  std::vector<double> p(k);
  for (std::size_t j = 0; j < k; ++j) {
    p[j] = nearly_equal(means[best], means[j]) ? 1 : 0;
    if (p[j] == 1) continue;
    const std::vector<double> other = column(costs, j);
    if (std::min(variance(best_costs), variance(other)) < kConstant) continue;
    if (std::equal(best_costs.begin(), best_costs.end(), other.begin(), [](double x, double y) { return x <= y; })) continue;
    p[j] = paired_t_test(best_costs, other).p_value;
  }
  const std::vector<double> adjusted = adjust_p_values(p, adjustment_of(test));
  std::vector<bool> keep(k);
  for (std::size_t j = 0; j < k; ++j) keep[j] = !(adjusted[j] < 1 - confidence);
  return keep;
}

}  // namespace

std::vector<bool> race_survivors(const RaceCosts& costs, RaceTest test, double confidence) {
  if (costs.empty() || costs.front().size() < 2) return std::vector<bool>(costs.empty() ? 0 : costs.front().size(), true);
  return test == RaceTest::Friedman ? friedman_survivors(costs, confidence) : t_test_survivors(costs, test, confidence);
}

std::vector<double> race_ranks(const RaceCosts& costs, RaceTest test) {
  if (test == RaceTest::Friedman) return friedman_test(costs).rank_sums;
  const std::size_t k = costs.empty() ? 0 : costs.front().size();
  std::vector<double> means(k);
  for (std::size_t j = 0; j < k; ++j) means[j] = stats::summarise(column(costs, j)).mean;
  return means;
}

}  // namespace sms::design
