#include "studio/cli/run_rate.hpp"

#include <algorithm>
#include <cmath>

#include "core/formats/number_text.hpp"

namespace sms::cli {

void RunRate::observe(int done, Clock::time_point now) {
  // Calls without a new run carry no information on the pace; the time they span counts
  // when the next run is done.
  if (done <= last_done_) return;
  const double seconds = std::chrono::duration<double>(now - last_).count();
  if (seconds <= 0) return;
  // Fading by the time passed, not per call, forgets at the same speed whether progress is
  // reported ten times a second or once a minute.
  const double fade = std::exp(-seconds / kMemorySeconds);
  runs_ = runs_ * fade + (done - last_done_);
  seconds_ = seconds_ * fade + seconds;
  last_ = now;
  last_done_ = done;
}

std::optional<double> RunRate::seconds_left(int remaining) const {
  if (runs_ <= 0) return std::nullopt;
  return remaining > 0 ? remaining * seconds_ / runs_ : 0;
}

std::string time_left_text(const RunRate& rate, int remaining) {
  const auto seconds = rate.seconds_left(remaining);
  if (!seconds || remaining <= 0) return "";
  return ", about " + format_rounded(std::max(1.0, *seconds), 0) + " s left";
}

}  // namespace sms::cli
