#pragma once
// The time left of a long job from its recent pace: runs done over time taken, both summed
// with weights that fade over about a minute of wall time. A pause (Ctrl-Z, a machine busy with
// something else) or a change of pace (a method whose runs are slower) fades out of the
// estimate within minutes, where a rate counted from the start would weigh on it until the
// end; and at the start it is the plain average, so an early burst does not dominate.
#include <chrono>
#include <optional>
#include <string>

namespace sms::cli {

class RunRate {
 public:
  using Clock = std::chrono::steady_clock;
  static constexpr double kMemorySeconds = 60;

  explicit RunRate(Clock::time_point start) : last_(start) {}
  // `done` runs finished by `now` (never decreasing).
  void observe(int done, Clock::time_point now);
  // Seconds until `remaining` more runs are done at the recent pace; empty until a run is done.
  std::optional<double> seconds_left(int remaining) const;

 private:
  Clock::time_point last_;
  int last_done_ = 0;
  double runs_ = 0, seconds_ = 0;  // faded sums
};

// ", about N s left" for `remaining` runs at the rate's pace (1 s at least), or "" without one.
std::string time_left_text(const RunRate& rate, int remaining);

}  // namespace sms::cli
