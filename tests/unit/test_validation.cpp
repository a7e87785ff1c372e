#include <doctest/doctest.h>

#include "core/arena/presets.hpp"
#include "core/arena/start_region.hpp"
#include "core/arena/validation.hpp"
#include "test_support.hpp"

using namespace sms;
using sms::test::all;
using sms::test::error_count;
using sms::test::has_problem_at;

namespace {

Arena valid_arena() {
  Arena arena;
  arena.mission.name = "test";
  arena.mission.objective = "AAC";
  add_patch(arena, FloorPatch{0, Disk{{0, 0.6}, 0.6}, FloorColor::Black});
  add_light(arena, Light{0, {0, -1.5}, 0.4, 3});
  return arena;
}

}  // namespace

TEST_CASE("a plain arena has no problems") {
  const Problems problems = validate(valid_arena());
  CHECK_MESSAGE(problems.empty(), all(problems));
}

TEST_CASE("every preset is valid, without even a warning") {
  for (const PresetInfo& info : preset_catalog()) {
    const Problems problems = validate(*make_preset(info.key));
    CHECK_MESSAGE(problems.empty(), info.key << ":\n" << all(problems));
  }
}

TEST_CASE("shape rules") {
  Arena arena = valid_arena();
  arena.shape.sides = 2;
  CHECK(has_problem_at(validate(arena), "/shape/sides"));
  arena = valid_arena();
  arena.shape.side_length = -1;
  CHECK(has_problem_at(validate(arena), "/shape/side_length"));
  arena = valid_arena();
  arena.shape.wall_thickness = 0;
  CHECK(has_problem_at(validate(arena), "/shape/wall_thickness"));
  arena = valid_arena();
  arena.shape.kind = ShapeKind::Rectangle;
  arena.shape.width = 0;
  CHECK(has_problem_at(validate(arena), "/shape/width"));
  arena.shape.width = 0.05;
  arena.shape.height = 0.05;
  arena.patches.clear();
  CHECK(has_problem_at(validate(arena), "/shape"));  // no e-puck fits
}

TEST_CASE("patch rules: sizes and placement") {
  Arena arena = valid_arena();
  std::get<Disk>(arena.patches[0].area).diameter = 0;
  CHECK(has_problem_at(validate(arena), "/patches/0/diameter"));

  arena = valid_arena();
  add_patch(arena, FloorPatch{0, Quad{{0, 0}, -0.5, 0.2, 0}, FloorColor::White});
  CHECK(has_problem_at(validate(arena), "/patches/1/width"));

  arena = valid_arena();
  add_patch(arena, FloorPatch{0, Quad{{0, 0}, 0.5, 0.2, 0}, FloorColor::White});
  std::get<Quad>(arena.patches[1].area).height = 0;
  CHECK(has_problem_at(validate(arena), "/patches/1/height"));

  arena = valid_arena();
  std::get<Disk>(arena.patches[0].area).center = {2, 0};
  const Problems outside = validate(arena);
  CHECK(has_problem_at(outside, "/patches/0/center"));
  CHECK(all(outside).find("outside the arena") != std::string::npos);
}

TEST_CASE("spawn rules: placement and capacity") {
  Arena arena = valid_arena();
  add_spawn(arena, SpawnArea{0, Disk{{0, 0}, 0.2}});  // room for a handful, not 20
  const Problems problems = validate(arena);
  CHECK(has_problem_at(problems, "/spawns"));
  CHECK(all(problems).find("can hold about") != std::string::npos);

  arena.mission.robots = 3;
  CHECK_MESSAGE(validate(arena).empty(), all(validate(arena)));

  arena = valid_arena();
  add_spawn(arena, SpawnArea{0, Quad{{3, 3}, 0.5, 0.5, 0}});
  CHECK(has_problem_at(validate(arena), "/spawns/0/center"));
}

TEST_CASE("the capacity check's coarse first count never changes its verdict") {
  // Validation settles a region far larger than needed on 4 cm cells; the verdict must be the
  // one the 1 cm measurement gives, near the limit and far from it.
  for (double diameter = 0.1; diameter < 1.2; diameter += 0.02) {
    CAPTURE(diameter);
    Arena arena = valid_arena();
    add_spawn(arena, SpawnArea{0, Disk{{0, 0}, diameter}});
    const bool too_small = StartRegion(arena).capacity() < arena.mission.robots;
    CHECK(has_problem_at(validate(arena), "/spawns") == too_small);
  }
  for (const PresetInfo& info : preset_catalog()) {
    CAPTURE(info.key);
    const Arena arena = *make_preset(info.key);
    const StartRegion region(arena);
    CHECK(region.capacity(0.04) == doctest::Approx(region.capacity()).epsilon(0.1));
  }
}

TEST_CASE("obstacle rules") {
  Arena arena = valid_arena();
  add_obstacle(arena, Obstacle{0, {1.1, 0}, 0.5, 0, 0.01, 0.08});  // pokes through the wall
  CHECK(has_problem_at(validate(arena), "/obstacles/0/center"));
  arena = valid_arena();
  add_obstacle(arena, Obstacle{0, {0, 0}, 0.01, 0, 0.05, 0.08});
  CHECK(has_problem_at(validate(arena), "/obstacles/0/length"));
  arena = valid_arena();
  add_obstacle(arena, Obstacle{0, {0, 0}, 0.3, 0, 0.01, -1});
  CHECK(has_problem_at(validate(arena), "/obstacles/0/height"));
}

TEST_CASE("light rules: outside the arena is fine, negative intensity is not") {
  Arena arena = valid_arena();
  arena.lights[0].position = {0, 5};
  CHECK(validate(arena).empty());
  arena.lights[0].intensity = -1;
  CHECK(has_problem_at(validate(arena), "/lights/0/intensity"));
}

TEST_CASE("demonstration rules") {
  Arena arena = valid_arena();
  Demonstration demo{0, "d", {}, {}, std::nullopt};
  for (int i = 0; i < 20; ++i) demo.robots.push_back({{-0.9 + 0.09 * i, 0}, 0});
  add_demonstration(arena, demo);
  CHECK_MESSAGE(validate(arena).empty(), all(validate(arena)));

  arena.demonstrations[0].robots[1].position = {1.5, 0};
  CHECK(has_problem_at(validate(arena), "/demonstrations/0/robots/1/position"));

  arena.demonstrations[0].robots[1].position = {1.21, 0};  // centre inside, body through the wall
  CHECK(has_problem_at(validate(arena), "/demonstrations/0/robots/1/position"));

  arena.demonstrations[0].robots[1].position = arena.demonstrations[0].robots[0].position + Vec2{0.05, 0};
  const Problems overlap = validate(arena);
  CHECK(has_problem_at(overlap, "/demonstrations/0/robots/1/position"));
  CHECK(all(overlap).find("robot 2 overlaps robot 1") != std::string::npos);  // numbered from 1, as the builders list them

  arena.demonstrations[0].robots[1].position = {-0.81, 0.5};
  add_obstacle(arena, Obstacle{0, {-0.81, 0.5}, 0.3, 0, 0.01, 0.08});
  CHECK(has_problem_at(validate(arena), "/demonstrations/0/robots/1/position"));

  arena = valid_arena();
  add_demonstration(arena, Demonstration{0, "empty", {}, {}, std::nullopt});
  CHECK(has_problem_at(validate(arena), "/demonstrations/0/robots"));

  arena = valid_arena();
  add_demonstration(arena, Demonstration{0, "few", {{{0, 0}, 0}, {{0.2, 0}, 0}}, {}, std::nullopt});
  const Problems few = validate(arena);
  CHECK(error_count(few) == 0);
  CHECK(has_problem_at(few, "/demonstrations/0/robots", Severity::Warning));
}

TEST_CASE("placed robots") {
  Arena arena = valid_arena();
  arena.mission.robots = 2;
  arena.placed_robots = {{{0, 0}, 0}, {{0.3, 0}, 90}, {{0.6, 0}, 0}};
  CHECK(has_problem_at(validate(arena), "/placed_robots"));
  arena.placed_robots.pop_back();
  CHECK(validate(arena).empty());
  arena.placed_robots[1].position = {0.04, 0};
  CHECK(has_problem_at(validate(arena), "/placed_robots/1/position"));
}

TEST_CASE("mission settings") {
  Arena arena = valid_arena();
  arena.mission.objective = "Flocking";
  const Problems unknown = validate(arena);
  CHECK(has_problem_at(unknown, "/mission/objective"));
  CHECK(all(unknown).find("known: AAC") != std::string::npos);
  arena.mission.objective = "";  // demonstrations only: allowed
  CHECK(validate(arena).empty());
  arena.mission.robots = 0;
  CHECK(has_problem_at(validate(arena), "/mission/robots"));
  arena = valid_arena();
  arena.mission.length_s = 0;
  CHECK(has_problem_at(validate(arena), "/mission/length_s"));
  arena = valid_arena();
  arena.mission.ticks_per_second = 0;
  CHECK(has_problem_at(validate(arena), "/mission/ticks_per_second"));
}

TEST_CASE("ids must be unique and below next_id") {
  Arena arena = valid_arena();
  arena.lights[0].id = arena.patches[0].id;
  CHECK(has_problem_at(validate(arena), "/next_id"));
  arena = valid_arena();
  arena.next_id = 1;
  CHECK(has_problem_at(validate(arena), "/next_id"));
}

TEST_CASE("every problem is reported at once") {
  Arena arena = valid_arena();
  std::get<Disk>(arena.patches[0].area).diameter = -1;
  arena.lights[0].intensity = -2;
  arena.mission.objective = "nope";
  add_obstacle(arena, Obstacle{0, {5, 5}, 0.3, 0, 0.01, 0.08});
  const Problems problems = validate(arena);
  CHECK(has_problem_at(problems, "/patches/0/diameter"));
  CHECK(has_problem_at(problems, "/lights/0/intensity"));
  CHECK(has_problem_at(problems, "/mission/objective"));
  CHECK(has_problem_at(problems, "/obstacles/0/center"));
  CHECK(error_count(problems) >= 4);
}
