#pragma once
// What every benchmark runs under: the calibration table's settings (../shared/calibration,
// the reference Chocolate settings: 20 robots for 120 s) on a mission preset, so that its
// figures compare with the table's and with one another.
#include <cstdio>
#include <optional>
#include <string>

#include "core/arena/presets.hpp"
#include "core/exec/simulation_target.hpp"
#include "core/sim/run.hpp"

namespace sms::bench {

inline Arena calibration_arena(const std::string& preset) {
  Arena arena = *make_preset(preset);
  arena.mission.length_s = 120;
  return arena;
}

// The preset scored on its own objective.
inline exec::SimulationTarget calibration_target(const std::string& preset) {
  exec::SimulationTarget target{calibration_arena(preset), "", {}};
  target.objective = target.arena.mission.objective;
  target.settings = sim::settings_for(target.arena);
  return target;
}

// The one option of a benchmark that prints one table: whether --quick was given. Empty, with
// the usage printed, for anything else on the command line.
inline std::optional<bool> quick_option(int argc, char** argv, const char* program) {
  if (argc == 1) return false;
  if (argc == 2 && std::string(argv[1]) == "--quick") return true;
  std::fprintf(stderr, "usage: %s [--quick]\n", program);
  return std::nullopt;
}

}  // namespace sms::bench
