#pragma once
// A design's result as JSON (docs/formats.md): what `studio design -o` writes.
#include <cstdint>
#include <optional>
#include <string>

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
};

std::string write_design_json(const design::DesignResult& result, const DesignContext& context);
// Demonstration-Cho: the same header, "best" with its t and true score, and "t_curve": one
// event per iteration (docs/design.md).
std::string write_demo_cho_json(const design::DemoChoResult& result, const design::DemoChoSettings& settings,
                                const DesignContext& context);

// One history entry, or one t-curve event, as compact JSON: what a server job streams.
std::string write_design_iteration_json(const design::DesignIteration& iteration, exec::ControllerKind kind);
std::string write_demo_cho_event_json(const design::DemoChoEvent& event);

}  // namespace sms
