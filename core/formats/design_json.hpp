#pragma once
// A design's result as JSON (docs/formats.md): what `studio design -o` writes.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>
#include <string_view>

#include "core/design/demonstration_cho.hpp"
#include "core/design/held_out.hpp"
#include "core/design/objective_design.hpp"
#include "core/design/retired_settings.hpp"
#include "core/formats/arena_json.hpp"

namespace sms {

// One of a Demonstration-Cho design's most different good designs (design --portfolio K,
// core/design/portfolio), with its medians in the design model and in pseudo-reality when it
// was assessed.
struct PortfolioEntry {
  int iteration = 0;
  double t = 0, distance = 0;
  std::string fsm_config;
  std::optional<double> design_model_median{}, pseudo_reality_median{};
};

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
  // write_arena_json of the arena as the design ran it, its --length or --robots override
  // included: written as "arena_as_designed" when not empty (version 2 on).
  std::string arena_json{};
  // A robust design's reality model as write_reality_model_json gives it (empty: designed in
  // the design model): written as "robust": {"reality_digest", "reality_model"}.
  std::string robust_model_json{};
  // Demonstration-Cho with --portfolio: written as "portfolio" when not empty.
  std::vector<PortfolioEntry> portfolio{};
};

std::string write_design_json(const design::DesignResult& result, const DesignContext& context);
// Demonstration-Cho: the same header, "best" with its t and true score, and "t_curve": one
// event per iteration (docs/design.md).
std::string write_demo_cho_json(const design::DemoChoResult& result, const design::DemoChoSettings& settings,
                                const DesignContext& context);

// The version of the design result format this studio writes: 2 carries the arena as designed
// and none of the retired Demonstration-Cho settings (version 1 may record them).
inline constexpr int kDesignFormatVersion = 2;

// A Demonstration-Cho result read back: what `studio design --resume` goes on from.
struct DemoChoFile {
  DesignContext context;             // held_out and arena_json are not read back
  design::DemoChoSettings settings;  // objective_direction is not stored: it follows from the arena
  design::DemoChoResult result;      // events without "features" (older files) have none
  std::optional<Arena> designed_arena;  // "arena_as_designed" (results of version 1 lack it)
  // Settings this studio no longer runs that the design was made with (version 1 files): it
  // opens and renders, and cannot be resumed here. With final-inside features, `settings.features`
  // is the final features, which the design did not use.
  std::vector<design::RetiredSetting> retired;
};
// Nullopt, with `error` naming the field (a JSON pointer), for anything else.
std::optional<DemoChoFile> read_demo_cho_json(std::string_view text, std::string& error);

// The preset a result recorded as run on: the version of the preset named `mission` (a
// mission name, any case) whose JSON fingerprint is `arena_digest` (preset_versions keeps every
// earlier version); none when no version has it.
std::optional<Arena> preset_as_recorded(const std::string& mission, const std::string& arena_digest);

// Whether `text` is a design result of the studio (any method): "format" says so.
bool is_design_result(std::string_view text);
// The arena a design result (any method) records as designed, read as an arena file is (for a
// result of version 1, which records none, the preset it ran on: preset_as_recorded); an
// ArenaReadResult with no arena and an error problem for a result with neither.
ArenaReadResult read_designed_arena(std::string_view result_text);

// The best controller a design result (any method) records as "best"; nullopt when it holds
// none (a design stopped before any controller was assessed) or `text` is no design result.
struct RecordedController {
  exec::ControllerKind kind = exec::ControllerKind::Pfsm;
  std::string text;  // the --fsm-config or --weights
};
std::optional<RecordedController> best_controller_of(std::string_view result_text);

// One t-curve event read back (a server job's stored event), or nullopt with `error`.
std::optional<design::DemoChoEvent> read_demo_cho_event_json(std::string_view text, std::string& error);

// One history entry, or one t-curve event, as compact JSON: what a server job streams.
std::string write_design_iteration_json(const design::DesignIteration& iteration, exec::ControllerKind kind);
std::string write_demo_cho_event_json(const design::DemoChoEvent& event);

}  // namespace sms
