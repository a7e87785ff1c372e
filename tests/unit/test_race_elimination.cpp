// The race's elimination rules for each of irace's test types.
#include <doctest/doctest.h>

#include "core/design/race_elimination.hpp"
#include "core/random/rng.hpp"

using namespace sms;
using namespace sms::design;

namespace {

// Rows are instances: {candidate 0, candidate 1, ...}.
RaceCosts by_columns(const std::vector<std::vector<double>>& columns) {
  RaceCosts rows(columns.front().size(), std::vector<double>(columns.size()));
  for (std::size_t j = 0; j < columns.size(); ++j)
    for (std::size_t i = 0; i < columns[j].size(); ++i) rows[i][j] = columns[j][i];
  return rows;
}

}  // namespace

TEST_CASE("F-race with two left drops one that is no better anywhere, without a test") {
  // Five instances: Wilcoxon's exact p would be 0.0625, not significant; irace does not ask.
  const RaceCosts dominated = by_columns({{1, 2, 3, 4, 5}, {1.5, 2.5, 3, 4.5, 6}});
  CHECK(race_survivors(dominated, RaceTest::Friedman, 0.95) == std::vector<bool>{true, false});
  const RaceCosts reversed = by_columns({{1.5, 2.5, 3, 4.5, 6}, {1, 2, 3, 4, 5}});
  CHECK(race_survivors(reversed, RaceTest::Friedman, 0.95) == std::vector<bool>{false, true});
  const RaceCosts tied = by_columns({{1, 2, 3, 4, 5}, {1, 2, 3, 4, 5}});
  CHECK(race_survivors(tied, RaceTest::Friedman, 0.95) == std::vector<bool>{true, false});
}

TEST_CASE("F-race with two left drops the worse by the pseudo-median, not by the sum") {
  // Candidate 0 is better on 14 of 15 instances by about 1, and worse on one by 100: its sum is
  // worse, the Wilcoxon test is significant, and the pseudo-median says candidate 0 is better.
  std::vector<double> a, b;
  for (int i = 0; i < 14; ++i) {
    a.push_back(10 - 1 - 0.01 * i);
    b.push_back(10);
  }
  a.push_back(110);
  b.push_back(10);
  CHECK(race_survivors(by_columns({a, b}), RaceTest::Friedman, 0.95) == std::vector<bool>{true, false});
  // Not significant: both stay.
  CHECK(race_survivors(by_columns({{1, 5, 2, 6, 3}, {2, 4, 3, 5, 4}}), RaceTest::Friedman, 0.95) == std::vector<bool>{true, true});
}

namespace {

// Ten instances; "risky" wins by 1 on eight and loses by 9 on two, "steady" never varies much,
// "bad" is clearly worst.
RaceCosts risky_steady_bad() {
  std::vector<double> risky, steady, bad;
  for (int i = 0; i < 10; ++i) {
    const double wobble = 0.01 * ((i * 7) % 10);
    steady.push_back(-9 + wobble);
    risky.push_back((i == 3 || i == 8) ? 0 + wobble : -10 + wobble);
    bad.push_back(-1 + 2 * wobble);
  }
  return by_columns({risky, steady, bad});
}

}  // namespace

TEST_CASE("F-race ranks what wins most often first, the t-tests what is best on average") {
  const RaceCosts costs = risky_steady_bad();
  const auto ranks = race_ranks(costs, RaceTest::Friedman);
  CHECK(ranks[0] < ranks[1]);
  CHECK(ranks[1] < ranks[2]);
  for (RaceTest t : {RaceTest::TTest, RaceTest::TTestBonferroni, RaceTest::TTestHolm}) {
    const auto means = race_ranks(costs, t);
    CHECK(means[1] < means[0]);
    CHECK(means[0] < means[2]);
    // The risky one is not significantly worse on average than the steady one; the bad one is.
    CHECK(race_survivors(costs, t, 0.95) == std::vector<bool>{true, true, false});
  }
}

TEST_CASE("t-test race: equal means stay, constant or never-better candidates go untested") {
  // Candidate 1 has the best mean's value exactly; candidate 2 is constant; candidate 3 is
  // worse than candidate 0 on every instance by a varying amount.
  const RaceCosts costs = by_columns({{1, 3, 2, 4, 5}, {3, 1, 4, 2, 5}, {4, 4, 4, 4, 4}, {1.1, 3.3, 2.2, 4.1, 5.4}});
  CHECK(race_survivors(costs, RaceTest::TTest, 0.95) == std::vector<bool>{true, true, false, false});
}

TEST_CASE("adjusted t-tests never drop what the plain t-test keeps") {
  Rng rng(11);
  for (int trial = 0; trial < 200; ++trial) {
    const std::size_t k = 3 + rng.below(6), n = 5 + rng.below(10);
    RaceCosts costs(n, std::vector<double>(k));
    for (auto& row : costs)
      for (std::size_t j = 0; j < k; ++j) row[j] = rng.normal(0.3 * static_cast<double>(j), 1);
    const auto plain = race_survivors(costs, RaceTest::TTest, 0.95);
    const auto holm = race_survivors(costs, RaceTest::TTestHolm, 0.95);
    const auto bonferroni = race_survivors(costs, RaceTest::TTestBonferroni, 0.95);
    for (std::size_t j = 0; j < k; ++j) {
      if (plain[j]) CHECK(holm[j]);
      if (holm[j]) CHECK(bonferroni[j]);
    }
  }
}

TEST_CASE("irace's test type names") {
  for (RaceTest t : {RaceTest::Friedman, RaceTest::TTest, RaceTest::TTestBonferroni, RaceTest::TTestHolm})
    CHECK(race_test_named(race_test_name(t)) == t);
  CHECK(race_test_name(RaceTest::Friedman) == "F-test");
  CHECK_FALSE(race_test_named("friedman"));
  CHECK(race_test_names().front() == "F-test");
  CHECK(race_test_choices() == "F-test, t-test, t-test-bonferroni or t-test-holm");
}
