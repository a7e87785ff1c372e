#include <doctest/doctest.h>

#include "core/arena/presets.hpp"
#include "core/formats/arena_json.hpp"
#include "test_support.hpp"

using namespace sms;
using sms::test::all;
using sms::test::has_problem_at;

namespace {

ArenaReadResult read(const std::string& body) {
  return read_arena_json(R"({"format": "swarm-mission-studio/arena", "version": 1)" + body + "}");
}

}  // namespace

TEST_CASE("JSON round trip of every preset is lossless") {
  for (const PresetInfo& info : preset_catalog()) {
    const Arena arena = *make_preset(info.key);
    const std::string text = write_arena_json(arena);
    const ArenaReadResult back = read_arena_json(text);
    REQUIRE_MESSAGE(back.arena, info.key << ":\n" << all(back.problems));
    CHECK_MESSAGE(*back.arena == arena, info.key);
    CHECK(write_arena_json(*back.arena) == text);
  }
}

TEST_CASE("JSON keeps awkward values exactly") {
  Arena arena;
  arena.mission.name = "quote \" and \\ and \u00e9";
  arena.mission.seed = 18446744073709551615ull;
  arena.shape.kind = ShapeKind::Rectangle;
  arena.shape.width = 0.1 + 0.2;  // 0.30000000000000004
  arena.shape.height = 1.0 / 3.0;
  arena.shape.rotation_deg = -12.345678901234567;
  add_patch(arena, FloorPatch{0, Quad{{1e-17, -0.0}, 0.1, 0.2, 33.3}, FloorColor::Gray});
  add_obstacle(arena, Obstacle{0, {0.1, 0.1}, 0.3, 123.456, 0.02, 0.1});
  arena.placed_robots.push_back({{0.25, -0.125}, 359.9});
  const auto back = read_arena_json(write_arena_json(arena));
  REQUIRE_MESSAGE(back.arena, all(back.problems));
  CHECK(*back.arena == arena);
  CHECK(back.arena->shape.width == 0.1 + 0.2);
}

TEST_CASE("a short hand-written file gets defaults and fresh ids") {
  const auto result = read(R"(,
    "mission": {"name": "mine", "objective": "Homing"},
    "patches": [{"kind": "disk", "center": [0, -0.7], "diameter": 0.6, "color": "grey"}],
    "demonstrations": [{"robots": [{"position": [0, -0.7]}]}])");
  REQUIRE_MESSAGE(result.arena, all(result.problems));
  const Arena& arena = *result.arena;
  CHECK(arena.mission.robots == 20);
  CHECK(arena.shape == standard_dodecagon());
  CHECK(arena.patches[0].color == FloorColor::Gray);
  CHECK(arena.patches[0].id == 1);
  CHECK(arena.demonstrations[0].id == 2);
  CHECK(arena.demonstrations[0].name == "demo 1");
  CHECK(arena.next_id == 3);
  CHECK(arena.mission.demonstrations_hold == DemonstrationHold::Throughout);  // not written: as every file before it existed
  CHECK(write_arena_json(arena).find("demonstrations_hold") == std::string::npos);
}

TEST_CASE("JSON errors name the path of the bad field") {
  SUBCASE("not JSON") {
    const auto r = read_arena_json("{\n  \"format\": ");
    CHECK_FALSE(r.arena);
    CHECK(all(r.problems).find("not valid JSON") != std::string::npos);
    CHECK(all(r.problems).find("line 2") != std::string::npos);
  }
  SUBCASE("a number no double holds") {
    const auto r = read_arena_json(R"({"format": "swarm-mission-studio/arena", "version": 1, "mission": {"robots": 20, "length_s": 1e400}})");
    CHECK_FALSE(r.arena);
    CHECK(has_problem_at(r.problems, "/mission/length_s"));
    CHECK(all(r.problems).find("1e400") != std::string::npos);
    CHECK(has_problem_at(read_arena_json(R"({"patches": [{"center": [0, 0]}, {"center": [0.5, -1e999]}]})").problems, "/patches/1/center/1"));
  }
  SUBCASE("not an object") { CHECK(has_problem_at(read_arena_json("[1, 2]").problems, "")); }
  SUBCASE("another format") {
    CHECK(has_problem_at(read_arena_json(R"({"format": "geojson", "version": 1})").problems, "/format"));
  }
  SUBCASE("a newer version") {
    CHECK(has_problem_at(read_arena_json(R"({"format": "swarm-mission-studio/arena", "version": 3})").problems, "/version"));
  }
  SUBCASE("missing header") {
    const auto r = read_arena_json("{}");
    CHECK(has_problem_at(r.problems, "/format"));
    CHECK(has_problem_at(r.problems, "/version"));
  }
  SUBCASE("unknown colour") {
    const auto r = read(R"(, "patches": [{"kind": "disk", "center": [0, 0], "diameter": 0.5, "color": "purple"}])");
    CHECK_FALSE(r.arena);
    CHECK(has_problem_at(r.problems, "/patches/0/color"));
  }
  SUBCASE("a flag that is not a boolean") {
    const auto r = read(R"(, "mission": {"obstacles_after_placement": "yes"})");
    CHECK_FALSE(r.arena);
    CHECK(has_problem_at(r.problems, "/mission/obstacles_after_placement"));
  }
  SUBCASE("a placement the studio does not know") {
    const auto r = read(R"(, "mission": {"placement": "hexagonal"})");
    CHECK_FALSE(r.arena);
    CHECK(has_problem_at(r.problems, "/mission/placement"));
    CHECK(test::all(r.problems).find("unknown placement 'hexagonal' (expected: uniform, reference-grid)") != std::string::npos);
  }
  SUBCASE("a demonstrations_hold the studio does not know") {
    const auto r = read(R"(, "mission": {"demonstrations_hold": "sometimes"})");
    CHECK_FALSE(r.arena);
    CHECK(has_problem_at(r.problems, "/mission/demonstrations_hold"));
    CHECK(test::all(r.problems).find("unknown demonstrations_hold 'sometimes' (expected: throughout, at-the-end)") != std::string::npos);
  }
  SUBCASE("misspelt field") {
    const auto r = read(R"(, "patches": [{"kind": "disk", "center": [0, 0], "diamter": 0.5, "color": "black"}])");
    CHECK(has_problem_at(r.problems, "/patches/0/diamter"));
    CHECK(has_problem_at(r.problems, "/patches/0/diameter"));  // and the missing one
  }
  SUBCASE("wrong types") {
    const auto r = read(R"(, "mission": {"robots": "twenty", "length_s": true},
      "obstacles": [{"center": [0], "length": 0.3}],
      "lights": [{"position": [0, 1], "intensity": "bright"}],
      "shape": {"kind": "regular_polygon", "sides": 6.5})");
    CHECK(has_problem_at(r.problems, "/mission/robots"));
    CHECK(has_problem_at(r.problems, "/mission/length_s"));
    CHECK(has_problem_at(r.problems, "/obstacles/0/center"));
    CHECK(has_problem_at(r.problems, "/lights/0/intensity"));
    CHECK(has_problem_at(r.problems, "/shape/sides"));
  }
  SUBCASE("unknown kinds") {
    const auto r = read(R"(, "shape": {"kind": "star"}, "spawns": [{"kind": "blob", "center": [0, 0]}])");
    CHECK(has_problem_at(r.problems, "/shape/kind"));
    CHECK(has_problem_at(r.problems, "/spawns/0/kind"));
  }
  SUBCASE("numbers out of range for their type") {
    const auto r = read(R"(, "mission": {"robots": 1e30, "seed": -1}, "next_id": 99999999999)");
    CHECK(has_problem_at(r.problems, "/mission/robots"));
    CHECK(has_problem_at(r.problems, "/mission/seed"));
    CHECK(has_problem_at(r.problems, "/next_id"));
  }
}
