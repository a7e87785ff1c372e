// The time-left estimate of the design and experiment progress (studio/cli/run_rate.hpp).
#include <doctest/doctest.h>

#include "studio/cli/run_rate.hpp"

namespace {

using sms::cli::RunRate;
using Clock = RunRate::Clock;

Clock::time_point at(double seconds) {
  return Clock::time_point{} + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
}

// Reports `pace` runs per second every 0.1 s from `from` to `to` seconds; returns the runs done.
int report(RunRate& rate, int done, double pace, double from, double to) {
  for (int step = 1; from + step * 0.1 <= to + 1e-9; ++step)
    rate.observe(done + static_cast<int>(pace * step * 0.1 + 1e-9), at(from + step * 0.1));
  return done + static_cast<int>(pace * (to - from) + 1e-9);
}

}  // namespace

TEST_CASE("run rate: no estimate before a run is done, then the pace of the runs") {
  RunRate rate(at(0));
  CHECK_FALSE(rate.seconds_left(100).has_value());
  rate.observe(0, at(5));
  CHECK_FALSE(rate.seconds_left(100).has_value());
  report(rate, 0, 10, 0, 30);
  REQUIRE(rate.seconds_left(100).has_value());
  CHECK(*rate.seconds_left(100) == doctest::Approx(10).epsilon(1e-6));
  CHECK(*rate.seconds_left(0) == 0);
}

TEST_CASE("run rate: a pause weighs on the estimate only for a few minutes") {
  RunRate rate(at(0));
  int done = report(rate, 0, 10, 0, 300);
  // Stopped for ten minutes (Ctrl-Z), then the pace of before.
  done += 10;
  rate.observe(done, at(901));
  CHECK(*rate.seconds_left(1000) > 10 * 100);
  done = report(rate, done, 10, 901, 901 + 8 * RunRate::kMemorySeconds);
  CHECK(*rate.seconds_left(1000) == doctest::Approx(100).epsilon(0.01));
  // Counted from the start, the same moment would say 1000 / (done / 1381 s), 70% longer.
  CHECK(1000.0 / (done / 1381.0) > 1.5 * *rate.seconds_left(1000));
}

TEST_CASE("run rate: a quick first report does not set the pace") {
  RunRate rate(at(0));
  rate.observe(500, at(0.5));  // a batch of runs all done at once
  report(rate, 500, 10, 0.5, 30.5);
  // 800 runs in 30.5 s: at least the plain average's 30.5 s for 800 more, leaning to the
  // recent 10 runs a second (80 s), far from the first report's 1,000 a second (under 1 s).
  const double left = *rate.seconds_left(800);
  CHECK(left >= 30.5);
  CHECK(left < 80);
}

TEST_CASE("run rate: follows a change of pace, however often progress is reported") {
  RunRate often(at(0)), rarely(at(0));
  const int done = report(often, 0, 20, 0, 120);
  rarely.observe(done, at(120));
  report(often, done, 5, 120, 720);
  for (int minute = 1; minute <= 10; ++minute) rarely.observe(done + 5 * 60 * minute, at(120 + 60 * minute));
  CHECK(*often.seconds_left(500) == doctest::Approx(100).epsilon(0.01));
  CHECK(*rarely.seconds_left(500) == doctest::Approx(100).epsilon(0.01));
}

TEST_CASE("run rate: the time left as the progress lines say it") {
  RunRate rate(at(0));
  CHECK(sms::cli::time_left_text(rate, 100).empty());
  report(rate, 0, 10, 0, 30);
  CHECK(sms::cli::time_left_text(rate, 100) == ", about 10 s left");
  CHECK(sms::cli::time_left_text(rate, 2) == ", about 1 s left");
  CHECK(sms::cli::time_left_text(rate, 0).empty());
}
