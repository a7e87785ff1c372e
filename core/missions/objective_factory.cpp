#include <algorithm>
#include <cmath>

#include "core/arena/arena_queries.hpp"
#include "core/missions/coverage_objectives.hpp"
#include "core/missions/foraging_objective.hpp"
#include "core/missions/network_objective.hpp"
#include "core/missions/objective.hpp"
#include "core/missions/patch_count_objectives.hpp"

namespace sms::missions {

namespace {

const FloorPatch* first_patch(const Arena& arena, FloorColor color, bool disk_only) {
  for (const FloorPatch& p : arena.patches) {
    if (p.color == color && (!disk_only || std::holds_alternative<Disk>(p.area))) return &p;
  }
  return nullptr;
}

ObjectiveLookup missing(const std::string& name, const std::string& what) {
  return {nullptr, "the " + name + " objective needs " + what + " in the arena"};
}

}  // namespace

ObjectiveLookup make_objective(const std::string& name, const Arena& arena) {
  if (name == "AAC") {
    const FloorPatch* spot = first_patch(arena, FloorColor::Black, true);
    if (!spot) return missing(name, "a black disc patch");
    return {std::make_unique<PatchOccupancyOverTime>(spot->area, false), {}};
  }
  if (name == "Homing") {
    const FloorPatch* home = first_patch(arena, FloorColor::Black, false);
    if (!home) return missing(name, "a black patch");
    return {std::make_unique<PatchOccupancyAtEnd>(home->area), {}};
  }
  if (name == "SAC" || name == "SCA") {
    const FloorPatch* shelter = first_patch(arena, FloorColor::White, false);
    if (!shelter) return missing(name, "a white patch (the shelter)");
    return {std::make_unique<PatchOccupancyOverTime>(shelter->area, true), {}};
  }
  if (name == "CFA") {
    std::vector<Area> forbidden;
    for (const FloorPatch& p : arena.patches)
      if (p.color == FloorColor::Black) forbidden.push_back(p.area);
    return {std::make_unique<CoverageWithForbiddenAreas>(inner_floor(arena.shape), std::move(forbidden)), {}};
  }
  if (name == "SPC") {
    const FloorPatch* surface = first_patch(arena, FloorColor::White, false);
    const FloorPatch* disc = first_patch(arena, FloorColor::Black, true);
    if (!surface || !disc) return missing(name, "a white patch and a black disc patch");
    return {std::make_unique<SurfaceAndPerimeterCoverage>(surface->area, to_circle(std::get<Disk>(disc->area))), {}};
  }
  if (name == "LCN") return {std::make_unique<LargestCoveringNetwork>(inner_floor(arena.shape)), {}};
  if (name == "Foraging") {
    std::vector<Area> sources;
    for (const FloorPatch& p : arena.patches)
      if (p.color == FloorColor::Black) sources.push_back(p.area);
    const FloorPatch* nest = first_patch(arena, FloorColor::White, false);
    if (sources.empty() || !nest) return missing(name, "a black patch (a source) and a white patch (the nest)");
    return {std::make_unique<ForagingObjective>(std::move(sources), nest->area), {}};
  }
  if (name == "Shift") {
    const FloorPatch* first = first_patch(arena, FloorColor::White, false);
    const FloorPatch* second = first_patch(arena, FloorColor::Black, false);
    if (!first || !second) return missing(name, "a white patch and a black patch");
    const auto ticks = static_cast<int>(std::lround(arena.mission.length_s * arena.mission.ticks_per_second));
    return {std::make_unique<ShiftingOccupancy>(first->area, second->area, ticks), {}};
  }
  if (name.empty()) return {nullptr, "the arena names no objective (mission.objective is empty)"};
  return {nullptr, "unknown objective '" + name + "'"};
}

}  // namespace sms::missions
