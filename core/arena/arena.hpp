#pragma once
#include <optional>
#include <string>
#include <vector>

#include "core/arena/arena_shape.hpp"
#include "core/arena/elements.hpp"
#include "core/arena/mission_settings.hpp"

namespace sms {

// The model the user edits: what the arena is made of, the mission settings and the
// demonstrations. A value type; the simulator compiles it into its own world.
struct Arena {
  ArenaShape shape;
  MissionSettings mission;
  // Later patches are painted over earlier ones.
  std::vector<FloorPatch> patches;
  std::vector<SpawnArea> spawns;
  std::vector<Obstacle> obstacles;
  std::vector<Light> lights;
  // E-pucks placed by hand and not (yet) saved as a demonstration: robots start there.
  std::vector<RobotPose> placed_robots;
  std::vector<Demonstration> demonstrations;
  // The id the next added element receives; always greater than every id in use.
  ElementId next_id = 1;
  // How this arena's real robots may differ from the design model (docs/reality.md): a reality
  // model document as core/formats/reality_model_json writes it, which studio assess and robust
  // designs draw from; empty: the studio's model.
  std::string reality_model_json{};
  bool operator==(const Arena&) const = default;
};

// Gives the element a fresh id and appends it; returns the id.
ElementId add_patch(Arena& arena, FloorPatch patch);
ElementId add_spawn(Arena& arena, SpawnArea spawn);
ElementId add_obstacle(Arena& arena, Obstacle obstacle);
ElementId add_light(Arena& arena, Light light);
ElementId add_demonstration(Arena& arena, Demonstration demonstration);

// Every element id in use (patches, spawns, obstacles, lights, demonstrations).
std::vector<ElementId> element_ids(const Arena& arena);
// Makes next_id greater than every id in use.
void repair_next_id(Arena& arena);
// Gives every element whose id is 0 (read from a file without ids) a fresh id.
void assign_missing_ids(Arena& arena);

}  // namespace sms
