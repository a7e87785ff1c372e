#include <doctest/doctest.h>

#include <regex>

#include "core/arena/presets.hpp"
#include "core/arena/validation.hpp"
#include "core/formats/arena_argos.hpp"
#include "test_support.hpp"

using namespace sms;
using doctest::Approx;
using sms::test::all;
using sms::test::has_problem_at;

namespace {

ArgosReadResult read_data(const std::string& name) {
  return read_arena_argos(test::read_file(test::source_dir() / "tests/data/argos" / name));
}

int count(const std::string& text, const std::string& needle) {
  int n = 0;
  for (auto pos = text.find(needle); pos != std::string::npos; pos = text.find(needle, pos + 1)) ++n;
  return n;
}

const Problem* find_at(const Problems& problems, const std::string& path_part, const std::string& message_part) {
  for (const auto& p : problems) {
    if (p.path.find(path_part) != std::string::npos && p.message.find(message_part) != std::string::npos) return &p;
  }
  return nullptr;
}

}  // namespace

TEST_CASE("AAC export: reference walls, discs, light and robots epuck1..epuck20") {
  const std::string text = write_arena_argos(*make_preset("aac"));
  CHECK(count(text, "<box id=\"wall_") == 12);
  for (const char* wall : {"-1.231,0,0\" orientation=\"0,", "1.231,0,0\" orientation=\"0,", "0,1.231,0\" orientation=\"90,",
                           "0,-1.231,0\" orientation=\"90,", "-0.615,-1.066,0\" orientation=\"60,",
                           "-1.066,-0.615,0\" orientation=\"30,", "0.615,1.066,0\" orientation=\"60,",
                           "1.066,0.615,0\" orientation=\"30,", "-0.615,1.066,0\" orientation=\"-60,",
                           "-1.066,0.615,0\" orientation=\"-30,", "0.615,-1.066,0\" orientation=\"-60,",
                           "1.066,-0.615,0\" orientation=\"-30,"}) {
    CHECK_MESSAGE(count(text, std::string("<body position=\"") + wall) == 1, wall);
  }
  CHECK(count(text, "size=\"0.01,0.66,0.08\"") == 12);
  CHECK(count(text, "<circle id=\"1\" position=\"0,0.6\" radius=\"0.3\" color=\"black\"") == 1);
  CHECK(count(text, "<circle id=\"2\" position=\"0,-0.6\" radius=\"0.3\" color=\"white\"") == 1);
  CHECK(count(text, "position=\"0,-1.5,0.4\"") == 1);
  CHECK(count(text, "intensity=\"3\"") == 1);
  CHECK(count(text, "<e-puck id=\"epuck") == 20);
  CHECK(count(text, "<e-puck id=\"epuck1\">") == 1);
  CHECK(count(text, "<e-puck id=\"epuck20\">") == 1);
  CHECK(count(text, "<e-puck id=\"epuck21\">") == 0);
  CHECK(count(text, "nois_std_deviation=\"1.5\"") == 1);
  CHECK(count(text, "number_robots=\"20\"") == 1);
  CHECK(count(text, "length=\"180\"") == 1);
  CHECK(count(text, "<demonstration ") == 5);
}

TEST_CASE(".argos round trip of every preset is lossless") {
  for (const PresetInfo& info : preset_catalog()) {
    const Arena arena = *make_preset(info.key);
    const ArgosReadResult back = read_arena_argos(write_arena_argos(arena));
    REQUIRE_MESSAGE(back.arena, info.key << ":\n" << all(back.problems));
    CHECK_MESSAGE(back.problems.empty(), info.key << ":\n" << all(back.problems));
    CHECK_MESSAGE(*back.arena == arena, info.key);
  }
}

TEST_CASE("the exported controller string is read back") {
  const auto back = read_arena_argos(write_arena_argos(*make_preset("aac"), {"--nstates 1 --s0 2"}));
  CHECK(back.fsm_config == "--nstates 1 --s0 2");
}

TEST_CASE("placed robots keep their pose in the file") {
  Arena arena = *make_preset("lcn");
  arena.placed_robots = {{{0.1, 0.2}, 45}, {{-0.3, 0.4}, -90}};
  const std::string text = write_arena_argos(arena);
  CHECK(count(text, "<body position=\"0.1,0.2,0\" orientation=\"45,0,0\"") == 1);
  const auto back = read_arena_argos(text);
  REQUIRE(back.arena);
  CHECK(back.arena->placed_robots == arena.placed_robots);
}

TEST_CASE("walls thicker than they are long read back as walls, not obstacles") {
  Arena arena;
  arena.shape.wall_thickness = 1.01;  // more than the side of 0.66: the box's long side is its thickness
  const std::string text = write_arena_argos(arena);
  const auto back = read_arena_argos(text);
  REQUIRE_MESSAGE(back.arena, all(back.problems));
  CHECK(back.arena->obstacles.empty());
  CHECK(back.arena->shape.wall_thickness == Approx(1.01));
  CHECK(write_arena_argos(*back.arena) == text);
}

TEST_CASE("shapes are recognised from walls alone (files without our metadata)") {
  auto check_shape = [](ArenaShape shape) {
    Arena arena;
    arena.shape = shape;
    std::string text = write_arena_argos(arena);
    text = std::regex_replace(text, std::regex("<arena_shape [^>]*/>"), "");
    const auto back = read_arena_argos(text);
    REQUIRE_MESSAGE(back.arena, all(back.problems));
    const ArenaShape& got = back.arena->shape;
    CHECK(got.kind == shape.kind);
    CHECK(back.arena->obstacles.empty());
    if (shape.kind == ShapeKind::RegularPolygon) {
      CHECK(got.sides == shape.sides);
      CHECK(got.side_length == Approx(shape.side_length).epsilon(0.002));
    } else {
      CHECK(got.width == Approx(shape.width).epsilon(0.002));
      CHECK(got.height == Approx(shape.height).epsilon(0.002));
    }
    CHECK(got.rotation_deg == Approx(shape.rotation_deg).epsilon(0.001).scale(100));
    CHECK(got.wall_thickness == Approx(shape.wall_thickness));
  };
  ArenaShape s;
  check_shape(s);
  s.sides = 6;
  s.side_length = 1.2;
  check_shape(s);
  s.sides = 8;
  s.side_length = 0.9;
  s.rotation_deg = 22.5;
  check_shape(s);
  s.sides = 4;
  s.side_length = 2;
  s.rotation_deg = 0;
  check_shape(s);
  ArenaShape r;
  r.kind = ShapeKind::Rectangle;
  r.width = 3;
  r.height = 1.5;
  check_shape(r);
  r.rotation_deg = 30;
  check_shape(r);
}

TEST_CASE("import a reference AutoMoDe AAC file") {
  const auto result = read_data("reference_aac.argos");
  REQUIRE_MESSAGE(result.arena, all(result.problems));
  const Arena& arena = *result.arena;
  CHECK(arena.shape.kind == ShapeKind::RegularPolygon);
  CHECK(arena.shape.sides == 12);
  CHECK(arena.shape.side_length == 0.66);
  CHECK(arena.shape.rotation_deg == 0);
  CHECK(arena.obstacles.empty());
  REQUIRE(arena.lights.size() == 1);
  CHECK(arena.lights[0].position == Vec2{0, -1.5});
  CHECK(arena.lights[0].height == 0.4);
  CHECK(arena.lights[0].intensity == 3.0);
  CHECK(arena.mission.robots == 20);
  CHECK(arena.mission.length_s == 120);
  CHECK(arena.mission.loop_functions_label == "chocolate_aac_loop_functions");
  CHECK(result.fsm_config == "--nstates 1 --s0 0 --rwm0 50");
  CHECK(arena.mission.objective == "AAC");  // recognised in the loop functions' label
  CHECK_MESSAGE(validate(arena).empty(), all(validate(arena)));
}

TEST_CASE("import the reference SCA file: shelter boxes become obstacles") {
  const auto result = read_data("reference_sca.argos");
  REQUIRE_MESSAGE(result.arena, all(result.problems));
  const auto& obstacles = result.arena->obstacles;
  REQUIRE(obstacles.size() == 3);
  CHECK(obstacles[0].length == 0.65);
  CHECK(obstacles[0].thickness == 0.05);
  CHECK(obstacles[0].height == 0.2);
  CHECK(obstacles[0].orientation_deg == 0);
  CHECK(obstacles[1].length == 0.2);
  CHECK(obstacles[1].orientation_deg == 90);
  CHECK(obstacles[2].center == Vec2{0.3125, -0.025});
  CHECK(result.arena->mission.objective == "SCA");
  CHECK(test::error_count(validate(*result.arena)) == 0);
}

TEST_CASE("import a foreign file with a rectangle arena and entities we do not know") {
  const auto result = read_data("rectangle_with_extras.argos");
  REQUIRE_MESSAGE(result.arena, all(result.problems));
  const Arena& arena = *result.arena;
  CHECK(arena.shape.kind == ShapeKind::Rectangle);
  CHECK(arena.shape.width == Approx(3));
  CHECK(arena.shape.height == Approx(2));
  CHECK(arena.shape.wall_thickness == Approx(0.02));
  REQUIRE(arena.obstacles.size() == 1);
  CHECK(arena.obstacles[0].length == Approx(0.6));
  CHECK(arena.obstacles[0].orientation_deg == Approx(45));
  REQUIRE(arena.patches.size() == 1);
  CHECK(arena.patches[0].color == FloorColor::White);
  CHECK(std::get<Quad>(arena.patches[0].area).width == Approx(0.4));  // half extents in the file
  CHECK(std::get<Quad>(arena.patches[0].area).orientation_deg == 30);
  REQUIRE(arena.spawns.size() == 1);
  REQUIRE(arena.placed_robots.size() == 2);
  CHECK(arena.placed_robots[1].heading_deg == 180);
  CHECK(arena.mission.robots == 3);  // three e-puck entities, no number_robots
  CHECK(arena.mission.ticks_per_second == 5);
  CHECK(arena.mission.seed == 42);
  CHECK(arena.mission.loop_functions_library == "liblabs_foraging.so");
  CHECK(result.fsm_config.empty());
  CHECK(test::error_count(result.problems) == 0);
}

TEST_CASE("import a file missing every optional part") {
  const auto result = read_data("minimal.argos");
  REQUIRE_MESSAGE(result.arena, all(result.problems));
  CHECK(result.arena->shape == standard_dodecagon());
  CHECK(result.arena->mission.robots == 20);
  CHECK(find_at(result.problems, "/argos-configuration", "no <loop_functions>"));
  CHECK(find_at(result.problems, "/argos-configuration", "20 robots are assumed"));
  CHECK(test::error_count(result.problems) == 0);
}

TEST_CASE("malformed values name element, attribute and line") {
  const auto result = read_data("bad_values.argos");
  CHECK_FALSE(result.arena);
  const Problem* length = find_at(result.problems, "/argos-configuration/framework/experiment", "'length'");
  REQUIRE(length);
  CHECK(length->line == 4);
  CHECK(length->message.find("'long'") != std::string::npos);
  const Problem* radius = find_at(result.problems, "/argos-configuration/loop_functions/circle[1]", "'radius'");
  REQUIRE(radius);
  CHECK(radius->line == 7);
  const Problem* colour = find_at(result.problems, "circle[2]", "mauve");
  REQUIRE(colour);
  CHECK(colour->line == 8);
  CHECK(find_at(result.problems, "loop_functions/rectangle", "'center'"));
  CHECK(find_at(result.problems, "/argos-configuration/arena/box", "'size'"));
}

TEST_CASE("XML that is not well formed, and XML that is not ARGoS") {
  const auto broken = read_data("not_well_formed.argos");
  CHECK_FALSE(broken.arena);
  REQUIRE(broken.problems.size() == 1);
  CHECK(broken.problems[0].message.find("not well-formed XML") != std::string::npos);
  CHECK(broken.problems[0].line >= 4);

  const auto other = read_arena_argos("<?xml version=\"1.0\"?>\n<svg width=\"10\"/>");
  CHECK_FALSE(other.arena);
  CHECK(all(other.problems).find("expected <argos-configuration>") != std::string::npos);
  CHECK_FALSE(read_arena_argos("").arena);
}
