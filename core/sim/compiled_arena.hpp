#pragma once
// The model half of the simulator (ARCHITECTURE.md section 3): what a run needs from an Arena,
// computed once and shared read-only by every run, on any number of threads.
#include "core/arena/arena.hpp"
#include "core/sim/floor_map.hpp"
#include "core/sim/static_scene.hpp"

namespace sms::sim {

class CompiledArena {
 public:
  explicit CompiledArena(Arena arena) : arena_(std::move(arena)), scene_(arena_), floor_(arena_) {}
  CompiledArena(const CompiledArena&) = delete;
  CompiledArena& operator=(const CompiledArena&) = delete;

  const Arena& arena() const { return arena_; }
  const StaticScene& scene() const { return scene_; }
  const FloorMap& floor() const { return floor_; }

 private:
  Arena arena_;
  StaticScene scene_;
  FloorMap floor_;
};

}  // namespace sms::sim
