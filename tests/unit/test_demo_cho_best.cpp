// Which design Demonstration-Cho returns (core/design/demo_cho_best.hpp), on made-up t-values
// and distances.
#include <doctest/doctest.h>

#include "core/design/demo_cho_best.hpp"

using sms::design::BestDesignRule;

TEST_CASE("the thesis's loop returns the lowest-t design, however far its own features lie") {
  BestDesignRule rule(false, 0.1);
  CHECK(rule.best() == -1);
  rule.add(4.8, 4.8, false);
  rule.add(4.15, 4.15, false);
  rule.add(4.12, 5.2, false);  // a far corner of the hull
  CHECK(rule.lowest_t() == 2);
  CHECK(rule.best() == 2);
}

TEST_CASE("the incremental protocol returns the closest design when it is closer by more than epsilon, else the lowest-t one") {
  BestDesignRule rule(true, 0.1);
  rule.add(4.8, 4.8, false);
  rule.add(4.15, 4.15, false);
  rule.add(4.12, 5.2, false);
  CHECK(rule.lowest_t() == 2);
  CHECK(rule.best() == 1);  // 4.15 against 5.2: closer by far more than epsilon
  CHECK(rule.t_of(rule.best()) == 4.15);
  BestDesignRule near(true, 0.1);
  near.add(4.8, 4.8, false);
  near.add(4.15, 4.15, false);
  near.add(4.12, 4.2, false);  // within epsilon of the closest: t decides
  CHECK(near.best() == 2);
}

TEST_CASE("a design of a new line lowers an earlier line's t only by more than epsilon") {
  BestDesignRule rule(true, 0.1);
  rule.add(1.0, 1.0, false);
  rule.add(0.95, 0.95, true);  // lower, but within epsilon
  CHECK(rule.lowest_t() == 0);
  rule.add(0.8, 0.8, true);
  CHECK(rule.lowest_t() == 2);
  rule.add(0.79, 0.79, false);  // within its own line, any lower t
  CHECK(rule.lowest_t() == 3);
}
