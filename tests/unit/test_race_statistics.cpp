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

TEST_CASE("average ranks share ties") {
  CHECK(average_ranks({3, 1, 2, 2}) == std::vector<double>{4, 1, 2.5, 2.5});
}
