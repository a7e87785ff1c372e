#pragma once
// The reality model a command draws pseudo-realities from: a file (docs/reality.md), or the
// studio's own when none is named.
#include <optional>
#include <string>

#include "core/arena/arena.hpp"
#include "core/sim/reality_model.hpp"

namespace sms::cli {

// The model in `path` (empty: the one the arena names, else the studio's), or nullopt after
// printing each fault with its place in the file and setting exit_code.
std::optional<sim::RealityModel> load_reality_model_or_report(const std::string& path, const Arena& arena, int& exit_code);

}  // namespace sms::cli
