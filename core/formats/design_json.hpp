#pragma once
// A design's result as JSON (docs/formats.md): what `studio design -o` writes.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "core/design/demonstration_cho.hpp"
#include "core/design/held_out.hpp"
#include "core/design/objective_design.hpp"

namespace sms {

struct DesignContext {
  std::string arena;      // the arena's mission name
  std::string objective;  // the objective designed for
  std::uint64_t seed = 0;
  double seconds = 0;  // wall time of the design
  std::optional<design::HeldOutScore> held_out;  // written as "held_out" when present
  std::string arena_digest;  // text_digest of the arena's JSON as the design ran it (written when not empty)
  // The best PFSM as studio simplify leaves it for the arena, when that removes something:
  // written beside it as best.simplified_fsm_config (the design itself is kept as it was raced).
  std::optional<std::string> simplified_best{};
};

std::string write_design_json(const design::DesignResult& result, const DesignContext& context);
// Demonstration-Cho: the same header, "best" with its t and true score, and "t_curve": one
// event per iteration (docs/design.md).
std::string write_demo_cho_json(const design::DemoChoResult& result, const design::DemoChoSettings& settings,
                                const DesignContext& context);

// A Demonstration-Cho result read back: what `studio design --resume` goes on from.
struct DemoChoFile {
  DesignContext context;             // held_out is not read back
  design::DemoChoSettings settings;  // objective_direction is not stored: it follows from the arena
  design::DemoChoResult result;      // events without "features" (older files) have none
};
// Nullopt, with `error` naming the field (a JSON pointer), for anything else.
std::optional<DemoChoFile> read_demo_cho_json(std::string_view text, std::string& error);

// One t-curve event read back (a server job's stored event), or nullopt with `error`.
std::optional<design::DemoChoEvent> read_demo_cho_event_json(std::string_view text, std::string& error);

// One history entry, or one t-curve event, as compact JSON: what a server job streams.
std::string write_design_iteration_json(const design::DesignIteration& iteration, exec::ControllerKind kind);
std::string write_demo_cho_event_json(const design::DemoChoEvent& event);

}  // namespace sms
