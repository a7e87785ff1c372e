#include "core/design/race_statistics.hpp"

#include <algorithm>
#include <boost/math/distributions/chi_squared.hpp>
#include <boost/math/distributions/normal.hpp>
#include <boost/math/distributions/students_t.hpp>
#include <cmath>
#include <numeric>

#include "core/stats/summary.hpp"

namespace sms::design {

std::vector<double> average_ranks(const std::vector<double>& values) {
  std::vector<std::size_t> order(values.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return values[a] < values[b]; });
  std::vector<double> ranks(values.size());
  for (std::size_t i = 0; i < order.size();) {
    std::size_t j = i;
    while (j + 1 < order.size() && values[order[j + 1]] == values[order[i]]) ++j;
    const double mean_rank = (static_cast<double>(i + j) / 2) + 1;
    for (std::size_t k = i; k <= j; ++k) ranks[order[k]] = mean_rank;
    i = j + 1;
  }
  return ranks;
}

namespace {

// The sizes of the groups of equal values.
std::vector<std::size_t> tie_sizes(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  std::vector<std::size_t> sizes;
  for (std::size_t i = 0; i < values.size();) {
    std::size_t j = i;
    while (j + 1 < values.size() && values[j + 1] == values[i]) ++j;
    if (j > i) sizes.push_back(j - i + 1);
    i = j + 1;
  }
  return sizes;
}

}  // namespace

FriedmanResult friedman_test(const std::vector<std::vector<double>>& costs) {
  FriedmanResult result;
  const std::size_t n = costs.size();
  if (n == 0) return result;
  const std::size_t k = costs[0].size();
  result.rank_sums.assign(k, 0);
  if (k < 2) return result;
  double ties = 0;
  for (const auto& row : costs) {
    const auto ranks = average_ranks(row);
    for (std::size_t j = 0; j < k; ++j) result.rank_sums[j] += ranks[j];
    for (std::size_t t : tie_sizes(row)) ties += static_cast<double>(t * t * t - t);
  }
  const double nd = static_cast<double>(n), kd = static_cast<double>(k);
  double spread = 0;
  for (double r : result.rank_sums) spread += (r - nd * (kd + 1) / 2) * (r - nd * (kd + 1) / 2);
  const double denominator = nd * kd * (kd + 1) - ties / (kd - 1);
  if (denominator <= 0) return result;  // every row entirely tied: no evidence of anything
  result.statistic = 12 * spread / denominator;
  result.p_value = boost::math::cdf(boost::math::complement(boost::math::chi_squared(kd - 1), result.statistic));
  return result;
}

std::vector<int> conover_survivors(const std::vector<std::vector<double>>& costs, const FriedmanResult& friedman,
                                   double confidence) {
  const std::size_t n = costs.size(), k = friedman.rank_sums.size();
  std::vector<int> all(k);
  std::iota(all.begin(), all.end(), 0);
  if (n < 2 || k < 2) return all;
  double squared_ranks = 0;  // A
  for (const auto& row : costs)
    for (double r : average_ranks(row)) squared_ranks += r * r;
  double sum_r2 = 0;
  for (double r : friedman.rank_sums) sum_r2 += r * r;
  const double dof = static_cast<double>((n - 1) * (k - 1));
  const double scale = 2 * (static_cast<double>(n) * squared_ranks - sum_r2) / dof;
  if (scale <= 0) return all;
  const double t = boost::math::quantile(boost::math::students_t(dof), 1 - (1 - confidence) / 2);
  const double best = *std::min_element(friedman.rank_sums.begin(), friedman.rank_sums.end());
  std::vector<int> keep;
  for (std::size_t j = 0; j < k; ++j)
    if (friedman.rank_sums[j] - best <= t * std::sqrt(scale)) keep.push_back(static_cast<int>(j));
  return keep;
}

namespace {

// P(V >= v) for the exact null distribution of V with ranks 1..n.
double exact_upper_tail(int n, double v) {
  const int total = n * (n + 1) / 2;
  std::vector<double> ways(static_cast<std::size_t>(total) + 1, 0);
  ways[0] = 1;
  for (int r = 1; r <= n; ++r)
    for (int s = total; s >= r; --s) ways[static_cast<std::size_t>(s)] += ways[static_cast<std::size_t>(s - r)];
  double tail = 0;
  for (int s = static_cast<int>(std::ceil(v - 1e-9)); s <= total; ++s) tail += ways[static_cast<std::size_t>(s)];
  return tail / std::pow(2.0, n);
}

}  // namespace

namespace {

std::vector<double> nonzero_differences(const std::vector<double>& x, const std::vector<double>& y) {
  std::vector<double> differences;
  for (std::size_t i = 0; i < std::min(x.size(), y.size()); ++i)
    if (x[i] != y[i]) differences.push_back(x[i] - y[i]);
  return differences;
}

}  // namespace

WilcoxonResult wilcoxon_signed_rank(const std::vector<double>& x, const std::vector<double>& y) {
  const std::vector<double> differences = nonzero_differences(x, y);
  const bool had_zeros = differences.size() < std::min(x.size(), y.size());
  WilcoxonResult result;
  const std::size_t n = differences.size();
  if (n == 0) return result;
  std::vector<double> magnitudes;
  for (double d : differences) magnitudes.push_back(std::abs(d));
  const auto ranks = average_ranks(magnitudes);
  for (std::size_t i = 0; i < n; ++i)
    if (differences[i] > 0) result.statistic += ranks[i];
  const auto ties = tie_sizes(magnitudes);
  const double nd = static_cast<double>(n);
  if (n < 50 && ties.empty() && !had_zeros) {
    const double mean = nd * (nd + 1) / 4;
    const double v = result.statistic;
    const double p = v > mean ? exact_upper_tail(static_cast<int>(n), v) : 1 - exact_upper_tail(static_cast<int>(n), v + 1);
    result.p_value = std::min(1.0, 2 * p);
    return result;
  }
  double tie_term = 0;
  for (std::size_t t : ties) tie_term += static_cast<double>(t * t * t - t);
  const double variance = nd * (nd + 1) * (2 * nd + 1) / 24 - tie_term / 48;
  if (variance <= 0) return result;
  const double centred = result.statistic - nd * (nd + 1) / 4;
  const double corrected = centred - (centred > 0 ? 0.5 : (centred < 0 ? -0.5 : 0));
  const double z = corrected / std::sqrt(variance);
  result.p_value = std::min(1.0, 2 * boost::math::cdf(boost::math::complement(boost::math::normal(), std::abs(z))));
  return result;
}

double pseudo_median_difference(const std::vector<double>& x, const std::vector<double>& y) {
  const std::vector<double> d = nonzero_differences(x, y);
  std::vector<double> walsh;
  walsh.reserve(d.size() * (d.size() + 1) / 2);
  for (std::size_t i = 0; i < d.size(); ++i)
    for (std::size_t j = i; j < d.size(); ++j) walsh.push_back((d[i] + d[j]) / 2);
  return stats::summarise(std::move(walsh)).median;
}

TTestResult paired_t_test(const std::vector<double>& x, const std::vector<double>& y) {
  const std::size_t n = std::min(x.size(), y.size());
  TTestResult result;
  if (n < 2) return result;
  double mean = 0;
  for (std::size_t i = 0; i < n; ++i) mean += x[i] - y[i];
  mean /= static_cast<double>(n);
  double squares = 0;
  for (std::size_t i = 0; i < n; ++i) squares += (x[i] - y[i] - mean) * (x[i] - y[i] - mean);
  result.degrees_of_freedom = static_cast<double>(n - 1);
  const double standard_error = std::sqrt(squares / result.degrees_of_freedom / static_cast<double>(n));
  if (!(standard_error > 0)) {
    result.p_value = mean == 0 ? 1 : 0;
    return result;
  }
  result.statistic = mean / standard_error;
  const boost::math::students_t t(result.degrees_of_freedom);
  result.p_value = std::min(1.0, 2 * boost::math::cdf(boost::math::complement(t, std::abs(result.statistic))));
  return result;
}

std::vector<double> adjust_p_values(const std::vector<double>& p, PValueAdjustment method) {
  const double n = static_cast<double>(p.size());
  std::vector<double> adjusted = p;
  if (method == PValueAdjustment::Bonferroni) {
    for (double& v : adjusted) v = std::min(1.0, n * v);
  } else if (method == PValueAdjustment::Holm) {
    std::vector<std::size_t> order(p.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return p[a] < p[b]; });
    double running = 0;  // the step-down adjustment never lets a larger p get a smaller value
    for (std::size_t k = 0; k < order.size(); ++k) {
      running = std::max(running, (n - static_cast<double>(k)) * p[order[k]]);
      adjusted[order[k]] = std::min(1.0, running);
    }
  }
  return adjusted;
}

}  // namespace sms::design
