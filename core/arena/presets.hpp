#pragma once
// The mission presets of the thesis (AAC, Homing, SAC, CFA) and of the same family (SCA, SPC,
// LCN), with the geometry of missions.md and, for the thesis's four, five demonstrations each.
#include <optional>
#include <span>
#include <string_view>

#include "core/arena/arena.hpp"

namespace sms {

struct PresetInfo {
  std::string_view key;    // file stem under assets/missions, e.g. "aac"
  std::string_view title;
};

std::span<const PresetInfo> preset_catalog();
std::optional<Arena> make_preset(std::string_view key);

}  // namespace sms
