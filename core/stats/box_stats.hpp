#pragma once
// The numbers of a notched box plot as R's boxplot.stats() computes them: Tukey's hinges
// (fivenum), whiskers at the most extreme data within 1.5 IQR of the hinges, the points
// beyond them, and the notch median +- 1.58 IQR / sqrt(n) (about a 95% confidence interval of
// the median: two medians differ when the notches do not overlap, McGill et al. 1978).
#include <algorithm>
#include <cmath>
#include <vector>

namespace sms::stats {

struct BoxStats {
  std::size_t n = 0;
  double lower_whisker = 0, lower_hinge = 0, median = 0, upper_hinge = 0, upper_whisker = 0;
  double notch_low = 0, notch_high = 0;
  std::vector<double> outliers;
};

inline BoxStats box_stats(std::vector<double> x) {
  BoxStats b;
  b.n = x.size();
  if (x.empty()) return b;
  std::sort(x.begin(), x.end());
  const double n = static_cast<double>(x.size());
  const double n4 = std::floor((n + 3) / 2) / 2;
  const auto at = [&](double d) {  // the mean of the order statistics at floor(d) and ceil(d), 1-based
    return 0.5 * (x[static_cast<std::size_t>(std::floor(d)) - 1] + x[static_cast<std::size_t>(std::ceil(d)) - 1]);
  };
  b.lower_hinge = at(n4);
  b.median = at((n + 1) / 2);
  b.upper_hinge = at(n + 1 - n4);
  const double iqr = b.upper_hinge - b.lower_hinge;
  const double low_fence = b.lower_hinge - 1.5 * iqr, high_fence = b.upper_hinge + 1.5 * iqr;
  b.lower_whisker = b.upper_whisker = b.median;
  bool first = true;
  for (double v : x) {
    if (v < low_fence || v > high_fence) {
      b.outliers.push_back(v);
      continue;
    }
    if (first) b.lower_whisker = v;
    first = false;
    b.upper_whisker = v;
  }
  const double half = 1.58 * iqr / std::sqrt(n);
  b.notch_low = b.median - half;
  b.notch_high = b.median + half;
  return b;
}

}  // namespace sms::stats
