#include <doctest/doctest.h>

#include "core/arena/arena.hpp"
#include "core/arena/start_region.hpp"

using namespace sms;

TEST_CASE("element ids are unique, stable and never reused") {
  Arena arena;
  const ElementId a = add_patch(arena, FloorPatch{0, Disk{}, FloorColor::Black});
  const ElementId b = add_spawn(arena, SpawnArea{0, Disk{}});
  const ElementId c = add_obstacle(arena, Obstacle{});
  const ElementId d = add_light(arena, Light{});
  const ElementId e = add_demonstration(arena, Demonstration{0, "demo", {}, {}, std::nullopt});
  CHECK(a == 1);
  CHECK(b == 2);
  CHECK(c == 3);
  CHECK(d == 4);
  CHECK(e == 5);
  arena.obstacles.clear();  // delete obstacle 3 ...
  const ElementId f = add_obstacle(arena, Obstacle{});
  CHECK(f == 6);  // ... and the next element does not take its id
  CHECK(arena.patches[0].id == 1);
}

TEST_CASE("repair and assign ids") {
  Arena arena;
  arena.patches.push_back(FloorPatch{7, Disk{}, FloorColor::White});
  arena.patches.push_back(FloorPatch{0, Disk{}, FloorColor::White});
  arena.next_id = 2;
  assign_missing_ids(arena);
  CHECK(arena.patches[0].id == 7);
  CHECK(arena.patches[1].id == 8);
  CHECK(arena.next_id == 9);
}

TEST_CASE("start region: default disc, spawn areas, obstacles") {
  Arena arena;
  const StartRegion default_region(arena);
  CHECK(default_region.contains({1.1, 0}));
  CHECK_FALSE(default_region.contains({0, 1.21}));  // beyond the 1.2 m disc
  CHECK(default_region.area() == doctest::Approx(kPi * 1.2 * 1.2).epsilon(0.03));
  CHECK(default_region.capacity() > 200);

  add_spawn(arena, SpawnArea{0, Quad{{0, 0.8}, 1.3, 0.4, 0}});
  add_obstacle(arena, Obstacle{0, {0, 0.8}, 0.6, 0, 0.01, 0.08});
  const StartRegion region(arena);
  CHECK(region.contains({0.5, 0.7}));
  CHECK_FALSE(region.contains({0, 0}));
  CHECK_FALSE(region.contains({0, 0.8}));  // on the obstacle
  CHECK_FALSE(region.contains({0, 0.83}));  // touching it
  CHECK(region.area() == doctest::Approx(0.52 - 0.6 * 0.08).epsilon(0.05));
}
