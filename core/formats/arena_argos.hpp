#pragma once
// The ARGoS3 experiment file (.argos) that the Orchestra builder saves and the reference
// ARGoS3 + AutoMoDe stack runs. docs/formats.md describes what we write and what we read.
#include <optional>
#include <string>
#include <string_view>

#include "core/arena/arena.hpp"
#include "core/arena/problem.hpp"

namespace sms {

struct ArgosExportOptions {
  // The controller every e-puck runs (an AutoMoDe --fsm-config string).
  std::string fsm_config = "--nstates 1 --s0 0 --rwm0 20";
};

std::string write_arena_argos(const Arena& arena, const ArgosExportOptions& options = {});

// A demonstrated flow's region as a <flow> element's from and to say it: "patch:3", "spawn:4"
// or "color:black"; and the rate of a flow as often as the robots can.
std::string argos_region(const FlowRegion& region);
std::optional<FlowRegion> parse_argos_region(std::string_view text);
inline constexpr std::string_view kArgosAsOftenAsTheyCan = "as-often-as-they-can";

struct ArgosReadResult {
  std::optional<Arena> arena;  // empty when any problem is an error
  Problems problems;           // errors and warnings, each with element path and line
  std::string fsm_config;      // the automode controller's fsm-config, when the file has one
};

// Reads any well-formed .argos file. Unknown elements and attributes are ignored; a field we
// need that is malformed is an error naming the element, the attribute and the line.
// Nothing named in the file (libraries, scripts) is ever loaded.
ArgosReadResult read_arena_argos(std::string_view text);

}  // namespace sms
