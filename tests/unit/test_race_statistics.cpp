// The race's statistics pinned to R's own results.
#include <doctest/doctest.h>

#include <algorithm>

#include "core/design/race_statistics.hpp"

using namespace sms::design;
using doctest::Approx;

TEST_CASE("Friedman's test on R's RoundingTimes example: chi-squared 11.1429, p = 0.003805") {
  // friedman.test(RoundingTimes): 22 players, 3 ways of rounding first base.
  const std::vector<std::vector<double>> times{
      {5.40, 5.50, 5.55}, {5.85, 5.70, 5.75}, {5.20, 5.60, 5.50}, {5.55, 5.50, 5.40}, {5.90, 5.85, 5.70}, {5.45, 5.55, 5.60},
      {5.40, 5.40, 5.35}, {5.45, 5.50, 5.35}, {5.25, 5.15, 5.00}, {5.85, 5.80, 5.70}, {5.25, 5.20, 5.10}, {5.65, 5.55, 5.45},
      {5.60, 5.35, 5.45}, {5.05, 5.00, 4.95}, {5.50, 5.50, 5.40}, {5.45, 5.55, 5.50}, {5.55, 5.55, 5.35}, {5.45, 5.50, 5.55},
      {5.50, 5.45, 5.25}, {5.65, 5.60, 5.40}, {5.70, 5.65, 5.55}, {6.30, 6.30, 6.25}};
  const FriedmanResult f = friedman_test(times);
  CHECK(f.statistic == Approx(11.1429).epsilon(1e-5));
  CHECK(f.p_value == Approx(0.003805).epsilon(1e-3));
  CHECK(f.rank_sums[2] < f.rank_sums[0]);  // the wide angle is fastest
  const auto keep = conover_survivors(times, f, 0.95);
  CHECK(std::find(keep.begin(), keep.end(), 2) != keep.end());
  CHECK(std::find(keep.begin(), keep.end(), 0) == keep.end());
}

TEST_CASE("Friedman: all rows tied gives no evidence, never a division by zero") {
  const FriedmanResult f = friedman_test({{1, 1, 1}, {2, 2, 2}});
  CHECK(f.p_value == 1);
  CHECK(f.statistic == 0);
}

TEST_CASE("Wilcoxon's signed-rank test on R's depression example: V = 40, two-sided p = 0.03906") {
  // wilcox.test(x, y, paired = TRUE): Hollander and Wolfe's depression scale data.
  const std::vector<double> x{1.83, 0.50, 1.62, 2.48, 1.68, 1.88, 1.55, 3.06, 1.30};
  const std::vector<double> y{0.878, 0.647, 0.598, 2.05, 1.06, 1.29, 1.06, 3.14, 1.29};
  const WilcoxonResult w = wilcoxon_signed_rank(x, y);
  CHECK(w.statistic == 40);
  CHECK(w.p_value == Approx(0.03906).epsilon(1e-3));
  CHECK(wilcoxon_signed_rank(y, x).p_value == Approx(0.03906).epsilon(1e-3));
  CHECK(wilcoxon_signed_rank(x, x).p_value == 1);
}

TEST_CASE("Wilcoxon with ties uses the corrected normal approximation") {
  const std::vector<double> x{1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12};
  const std::vector<double> y{0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11};  // all differences 1: tied
  const WilcoxonResult w = wilcoxon_signed_rank(x, y);
  CHECK(w.statistic == 78);
  CHECK(w.p_value == Approx(0.002089).epsilon(0.01));  // R: V = 78, p-value = 0.002089 (with a ties warning)
}

TEST_CASE("Wilcoxon with zero differences uses the normal approximation, as R does") {
  // wilcox.test(c(1, 0, 2, -3, 4, 5, 0, 6), rep(0, 8), paired = TRUE): p = 0.1422 ("cannot
  // compute exact p-value with zeroes"); the exact test on the six non-zero ones gives 0.15625.
  const std::vector<double> x{1, 0, 2, -3, 4, 5, 0, 6};
  const std::vector<double> zeros(8, 0);
  CHECK(wilcoxon_signed_rank(x, zeros).p_value == Approx(0.1422132).epsilon(1e-5));
  CHECK(wilcoxon_signed_rank({1, 2, -3, 4, 5, 6}, std::vector<double>(6, 0)).p_value == Approx(0.15625).epsilon(1e-9));
}

TEST_CASE("the pseudo-median is the median of the Walsh averages of the non-zero differences") {
  // R: d <- c(1, 2, -3, 4, 5, 6); w <- outer(d, d, "+"); median(w[!lower.tri(w)] / 2) is 3.
  const std::vector<double> x{1, 0, 2, -3, 4, 5, 0, 6};
  CHECK(pseudo_median_difference(x, std::vector<double>(8, 0)) == 3);
  CHECK(pseudo_median_difference({1, 2}, {1, 2}) == 0);
  CHECK(pseudo_median_difference({0, 0, 0}, {1, 1, 10}) == -3.25);  // Walsh averages -1, -1, -5.5, -1, -5.5, -10
}

TEST_CASE("the paired t-test on R's sleep data: t = -4.0621, df = 9, p = 0.002833") {
  // t.test(extra[group == 1], extra[group == 2], paired = TRUE)
  const std::vector<double> drug1{0.7, -1.6, -0.2, -1.2, -0.1, 3.4, 3.7, 0.8, 0.0, 2.0};
  const std::vector<double> drug2{1.9, 0.8, 1.1, 0.1, -0.1, 4.4, 5.5, 1.6, 4.6, 3.4};
  const TTestResult t = paired_t_test(drug1, drug2);
  CHECK(t.statistic == Approx(-4.0621).epsilon(1e-4));
  CHECK(t.degrees_of_freedom == 9);
  CHECK(t.p_value == Approx(0.002833).epsilon(1e-3));
  CHECK(paired_t_test(drug2, drug1).p_value == Approx(t.p_value));
  // t.test(c(10, 12, 9, 11, 13), rep(10, 5), paired = TRUE)$p.value
  CHECK(paired_t_test({10, 12, 9, 11, 13}, {10, 10, 10, 10, 10}).p_value == Approx(0.2301996).epsilon(1e-6));
}

TEST_CASE("the paired t-test on constant differences decides without dividing by zero") {
  CHECK(paired_t_test({1, 2, 3}, {1, 2, 3}).p_value == 1);
  CHECK(paired_t_test({2, 3, 4}, {1, 2, 3}).p_value == 0);
}

TEST_CASE("p-values adjusted as R's p.adjust does") {
  const std::vector<double> p{0.04, 0.01, 0.03, 0.2};
  // p.adjust(c(0.04, 0.01, 0.03, 0.2), "holm"): 0.09 0.04 0.09 0.20; "bonferroni": 0.16 0.04 0.12 0.80
  const auto holm = adjust_p_values(p, PValueAdjustment::Holm);
  const auto bonferroni = adjust_p_values(p, PValueAdjustment::Bonferroni);
  const std::vector<double> expected_holm{0.09, 0.04, 0.09, 0.20}, expected_bonferroni{0.16, 0.04, 0.12, 0.80};
  for (std::size_t i = 0; i < p.size(); ++i) {
    CHECK(holm[i] == Approx(expected_holm[i]));
    CHECK(bonferroni[i] == Approx(expected_bonferroni[i]));
  }
  CHECK(adjust_p_values(p, PValueAdjustment::None) == p);
  // p.adjust(c(0.01, 0.02, 0.03, 0.04, 0.05), "holm"): 0.05 0.08 0.09 0.09 0.09
  const auto steps = adjust_p_values({0.01, 0.02, 0.03, 0.04, 0.05}, PValueAdjustment::Holm);
  const std::vector<double> expected_steps{0.05, 0.08, 0.09, 0.09, 0.09};
  for (std::size_t i = 0; i < steps.size(); ++i) CHECK(steps[i] == Approx(expected_steps[i]));
  CHECK(adjust_p_values({0.5, 0.6}, PValueAdjustment::Bonferroni) == std::vector<double>{1, 1});
}

TEST_CASE("average ranks share ties") {
  CHECK(average_ranks({3, 1, 2, 2}) == std::vector<double>{4, 1, 2.5, 2.5});
}
