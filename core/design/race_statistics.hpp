#pragma once
// The tests of the race (design-core.md section 1): Friedman's test with Conover's post-hoc
// comparison and the paired Wilcoxon signed-rank test when two candidates remain (F-race,
// irace's default), and the paired Student t-test with R's p-value adjustments (irace's other
// test types).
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
// exact for fewer than 50 pairs without ties or zero differences, else the normal
// approximation with continuity and tie corrections.
struct WilcoxonResult {
  double statistic = 0;  // V: the sum of the ranks of the positive differences
  double p_value = 1;
};
WilcoxonResult wilcoxon_signed_rank(const std::vector<double>& x, const std::vector<double>& y);

// The pseudo-median of x - y (Hodges-Lehmann): the median of the Walsh averages of the
// differences that are not zero; 0 when there are none.
double pseudo_median_difference(const std::vector<double>& x, const std::vector<double>& y);

// Two-sided paired Student t-test on x - y, as R's t.test(x, y, paired = TRUE). Differences
// that are all equal give p = 0 when they are not zero and 1 when they are (R refuses both).
struct TTestResult {
  double statistic = 0;
  double degrees_of_freedom = 0;
  double p_value = 1;
};
TTestResult paired_t_test(const std::vector<double>& x, const std::vector<double>& y);

// R's p.adjust: none, Bonferroni (n p, capped at 1) or Holm's step-down.
enum class PValueAdjustment { None, Bonferroni, Holm };
std::vector<double> adjust_p_values(const std::vector<double>& p, PValueAdjustment method);

// Ranks of the values, 1-based, ties given their mean rank.
std::vector<double> average_ranks(const std::vector<double>& values);

}  // namespace sms::design
