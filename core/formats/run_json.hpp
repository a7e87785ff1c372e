#pragma once
// Simulation results as JSON: what `studio simulate --json` prints and `--trace` writes.
// docs/formats.md describes both.
#include <cstdint>
#include <string>
#include <vector>

#include "core/sim/run.hpp"

namespace sms {

struct SeededRun {
  std::uint64_t seed = 0;
  sim::RunResult result;
};

// {"arena", "objective", "settings", "runs": [{"seed", "score", "details", "final"}], "summary"}
std::string write_runs_json(const std::string& arena_name, const std::string& objective, const sim::RunSettings& settings,
                            const std::vector<SeededRun>& runs);

// {"format": "swarm-mission-studio/trace", "version": 1, "seed", "ticks_per_second", "robots",
//  "start": [[x, y, heading_deg]...], "ticks": [{"poses": [[x, y, heading_deg]...], "states": [...]}]}
std::string write_trace_json(const SeededRun& run, const sim::RunSettings& settings);

}  // namespace sms
