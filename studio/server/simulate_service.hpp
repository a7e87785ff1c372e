#pragma once
// POST /api/v1/simulate: runs a controller in a stored or posted arena, synchronously, within
// documented limits (the request thread does the work).
#include "studio/server/api_error.hpp"
#include "studio/server/arena_service.hpp"

namespace sms::server {

// What one request may ask for (`studio serve --simulate-max-runs`, `--simulate-max-length`):
// the request thread does the work, so these bound what one request costs the server.
struct SimulateLimits {
  int max_runs = 100;
  double max_length_s = 600;  // seconds per run
};

// body: {"arena_id" | "arena", "fsm_config" | "weights", "seed", "runs", "length_s", "robots",
// "objective", "trace"}; returns the runs (docs/formats.md section 4) and, with "trace": true,
// the first run's trace.
Json simulate(const Json& body, ArenaService& arenas, const SimulateLimits& limits);

}  // namespace sms::server
