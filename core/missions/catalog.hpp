#pragma once
// What the studio knows about each named mission objective: how it is computed and which way
// is better. The objective functions themselves live beside this file.
#include <span>
#include <string_view>

namespace sms::missions {

enum class Direction { Maximise, Minimise };
// Per-tick objectives accumulate during the run; end-time ones look at the final state only.
enum class Timing { PerTick, EndTime };

struct ObjectiveInfo {
  std::string_view name;
  std::string_view title;
  Direction direction;
  Timing timing;
  std::string_view definition;
  // Whether the score counts robots tick by tick (AAC, SAC, SCA): it ranges over robots x ticks.
  bool counts_robot_ticks = false;
};

std::span<const ObjectiveInfo> objective_catalog();
const ObjectiveInfo* find_objective(std::string_view name);

}  // namespace sms::missions
