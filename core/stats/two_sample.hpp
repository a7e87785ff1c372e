#pragma once
// Two samples of scores compared as the studio checks that two controllers behave alike
// (`studio simplify --check`): the difference of the means in standard errors, and the
// Wilcoxon-Mann-Whitney rank-sum test (normal approximation with the tie correction and a
// continuity correction; two-sided).
#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

#include "core/stats/summary.hpp"

namespace sms::stats {

struct TwoSampleComparison {
  Summary a, b;
  double difference = 0;         // mean(a) - mean(b)
  double standard_error = 0;     // of the difference: sqrt(sd_a^2 / n_a + sd_b^2 / n_b)
  double rank_sum_p = 1;         // two-sided p-value of the rank-sum test
  bool identical = false;        // the samples are equal value for value, in order
  // Alike at the studio's thresholds: equal, or means within 3 standard errors of their
  // difference and no rejection by the rank-sum test at the 1% level.
  bool alike() const { return identical || (std::abs(difference) <= 3 * standard_error && rank_sum_p >= 0.01); }
};

// The p-value of the rank-sum test of a against b (1 when a sample is empty or all values tie).
inline double rank_sum_p_value(const std::vector<double>& a, const std::vector<double>& b) {
  const std::size_t na = a.size(), nb = b.size(), n = na + nb;
  if (na == 0 || nb == 0) return 1;
  std::vector<std::pair<double, bool>> all;  // value, from a
  for (double v : a) all.emplace_back(v, true);
  for (double v : b) all.emplace_back(v, false);
  std::sort(all.begin(), all.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  double rank_sum_a = 0, ties = 0;
  for (std::size_t i = 0; i < n;) {
    std::size_t j = i;
    while (j < n && all[j].first == all[i].first) ++j;
    const double average_rank = (static_cast<double>(i + 1) + static_cast<double>(j)) / 2;
    const double t = static_cast<double>(j - i);
    ties += t * t * t - t;
    for (std::size_t k = i; k < j; ++k)
      if (all[k].second) rank_sum_a += average_rank;
    i = j;
  }
  const double nad = static_cast<double>(na), nbd = static_cast<double>(nb), nd = static_cast<double>(n);
  const double u = rank_sum_a - nad * (nad + 1) / 2;
  const double variance = nad * nbd / 12 * ((nd + 1) - ties / (nd * (nd - 1)));
  if (!(variance > 0)) return 1;
  const double z = std::max(0.0, std::abs(u - nad * nbd / 2) - 0.5) / std::sqrt(variance);
  return std::erfc(z / std::sqrt(2.0));
}

inline TwoSampleComparison compare_samples(const std::vector<double>& a, const std::vector<double>& b) {
  TwoSampleComparison c;
  c.a = summarise(a);
  c.b = summarise(b);
  c.difference = c.a.mean - c.b.mean;
  const double va = c.a.n > 0 ? c.a.sd * c.a.sd / static_cast<double>(c.a.n) : 0;
  const double vb = c.b.n > 0 ? c.b.sd * c.b.sd / static_cast<double>(c.b.n) : 0;
  c.standard_error = std::sqrt(va + vb);
  c.rank_sum_p = rank_sum_p_value(a, b);
  c.identical = a == b;
  return c;
}

}  // namespace sms::stats
