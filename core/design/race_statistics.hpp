#pragma once
// The tests of F-race (design-core.md section 1): Friedman's test with Conover's post-hoc
// comparison, and the paired Wilcoxon signed-rank test when two candidates remain.
#include <vector>

namespace sms::design {

// costs[i][j]: cost of candidate j on instance i (every row the same length k >= 2).
struct FriedmanResult {
  double statistic = 0;  // T, chi-square distributed with k-1 degrees of freedom
  double p_value = 1;
  std::vector<double> rank_sums;  // R_j
};
FriedmanResult friedman_test(const std::vector<std::vector<double>>& costs);

// Indices of the candidates that Conover's post-hoc test keeps at the given confidence (those
// whose rank sum is not clearly worse than the best one's). Call after a significant Friedman.
std::vector<int> conover_survivors(const std::vector<std::vector<double>>& costs, const FriedmanResult& friedman,
                                   double confidence);

// Two-sided paired Wilcoxon signed-rank test on x - y (zero differences dropped, as R does):
// exact for fewer than 50 pairs without ties, else the normal approximation with continuity
// and tie corrections.
struct WilcoxonResult {
  double statistic = 0;  // V: the sum of the ranks of the positive differences
  double p_value = 1;
};
WilcoxonResult wilcoxon_signed_rank(const std::vector<double>& x, const std::vector<double>& y);

// Ranks of the values, 1-based, ties given their mean rank.
std::vector<double> average_ranks(const std::vector<double>& values);

}  // namespace sms::design
