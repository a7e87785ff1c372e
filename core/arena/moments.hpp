#pragma once
// Demonstrations at moments (docs/design.md, "Demonstrations at moments"): the moments an
// arena's demonstrations name, in time order, and the ticks of a run whose positions stand for
// each of them.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/arena/arena.hpp"

namespace sms {

// A window stands for the mean of the features at this many ticks spread evenly over it, its
// two ends among them (fewer when it is shorter than that many ticks).
inline constexpr int kWindowSamples = 5;

// The distinct moments of the demonstrations that place robots, earliest first (a window after
// the instants it starts with, the shorter window first).
std::vector<Moment> demonstrated_moments(const Arena& arena);
// The ticks a moment stands for in a run of `ticks` ticks at `ticks_per_second`: tick k is the
// swarm after k ticks, 0 its start. An instant is the tick nearest to it; a window
// kWindowSamples ticks from its start to its end. Clamped to the run.
std::vector<int> moment_ticks(const Moment& moment, int ticks_per_second, int ticks);
// Every tick any demonstrated moment stands for, each once, in order: the ticks a run keeps
// the swarm's positions at (sim::RunResult::moment_samples).
std::vector<int> demonstrated_moment_ticks(const Arena& arena, int ticks_per_second, int ticks);
// "at 30 s", "30 - 60 s".
std::string describe_moment(const Moment& moment);
// Drops the demonstrations' moments: what a run that only scores a controller (simulate, with a
// length of its own) does, since no moment changes its score and a shorter run than a moment is
// then no error.
void drop_moments(Arena& arena);
// What a builder's moment field shows: "30", "30 - 60".
std::string moment_field_text(const Moment& moment);

// A builder's moment field: "60" (seconds), "0 - 60" (a window, "s" allowed after it), or
// empty (no moment). Validation judges the values against the run.
struct MomentText {
  std::optional<Moment> moment;
  std::string error;  // non-empty when the text is no moment
};
MomentText parse_moment_text(std::string_view text);

}  // namespace sms
