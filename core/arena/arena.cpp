#include "core/arena/arena.hpp"

#include <algorithm>

namespace sms {

namespace {

template <class Element>
ElementId append_with_fresh_id(Arena& arena, std::vector<Element>& list, Element element) {
  repair_next_id(arena);
  element.id = arena.next_id++;
  list.push_back(std::move(element));
  return list.back().id;
}

}  // namespace

ElementId add_patch(Arena& arena, FloorPatch patch) { return append_with_fresh_id(arena, arena.patches, patch); }
ElementId add_spawn(Arena& arena, SpawnArea spawn) { return append_with_fresh_id(arena, arena.spawns, spawn); }
ElementId add_obstacle(Arena& arena, Obstacle obstacle) {
  return append_with_fresh_id(arena, arena.obstacles, obstacle);
}
ElementId add_light(Arena& arena, Light light) { return append_with_fresh_id(arena, arena.lights, light); }
ElementId add_demonstration(Arena& arena, Demonstration demonstration) {
  return append_with_fresh_id(arena, arena.demonstrations, std::move(demonstration));
}

std::vector<ElementId> element_ids(const Arena& arena) {
  std::vector<ElementId> ids;
  for (const auto& e : arena.patches) ids.push_back(e.id);
  for (const auto& e : arena.spawns) ids.push_back(e.id);
  for (const auto& e : arena.obstacles) ids.push_back(e.id);
  for (const auto& e : arena.lights) ids.push_back(e.id);
  for (const auto& e : arena.demonstrations) ids.push_back(e.id);
  return ids;
}

void repair_next_id(Arena& arena) {
  for (ElementId id : element_ids(arena)) arena.next_id = std::max(arena.next_id, id + 1);
  arena.next_id = std::max<ElementId>(arena.next_id, 1);
}

void assign_missing_ids(Arena& arena) {
  repair_next_id(arena);
  auto fill = [&](auto& list) {
    for (auto& element : list) {
      if (element.id == 0) element.id = arena.next_id++;
    }
  };
  fill(arena.patches);
  fill(arena.spawns);
  fill(arena.obstacles);
  fill(arena.lights);
  fill(arena.demonstrations);
}

}  // namespace sms
