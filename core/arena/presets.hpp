#pragma once
// The mission presets of the thesis (AAC, Homing, SAC, CFA) and of the same family (SCA, SPC,
// LCN), with the geometry of missions.md and, for the thesis's four, five demonstrations each.
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "core/arena/arena.hpp"

namespace sms {

struct PresetInfo {
  std::string_view key;    // file stem under assets/missions, e.g. "aac"
  std::string_view title;
};

std::span<const PresetInfo> preset_catalog();
std::optional<Arena> make_preset(std::string_view key);
// The preset as it is, then as it was before each change that altered its file, newest first
// (empty for no preset): a result kept before a change still finds the arena it ran on by its
// fingerprint.
std::vector<Arena> preset_versions(std::string_view key);

}  // namespace sms
