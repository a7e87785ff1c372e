#pragma once
// The elimination step of irace's race (design-core.md section 1) for each of its test types:
// which of the candidates still alive survive a test on the instances seen so far, and how
// they rank.
#include <vector>

#include "core/design/irace.hpp"

namespace sms::design {

// costs[i][j]: the cost of alive candidate j on instance i; every row has k >= 2 entries.
using RaceCosts = std::vector<std::vector<double>>;

// Which candidates survive. F-test: Friedman, then Conover's comparisons when it is
// significant; with two left, one that is no better on any instance goes without a test, and
// otherwise a significant Wilcoxon test drops the one the pseudo-median of the differences
// says is worse. t-tests: each candidate against the one with the best mean, paired, two-sided,
// the p-values adjusted together; one whose mean equals the best's always stays, and one that
// is never better than the best, or whose costs (or the best's) are constant, goes untested.
std::vector<bool> race_survivors(const RaceCosts& costs, RaceTest test, double confidence);

// What the race ranks the candidates by, lower first: rank sums for the F-test, mean costs for
// the t-tests.
std::vector<double> race_ranks(const RaceCosts& costs, RaceTest test);

}  // namespace sms::design
