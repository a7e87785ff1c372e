#include <doctest/doctest.h>

#include <set>

#include "core/arena/arena_queries.hpp"
#include "core/arena/presets.hpp"
#include "core/formats/arena_argos.hpp"
#include "core/formats/arena_json.hpp"
#include "core/missions/catalog.hpp"
#include "test_support.hpp"

using namespace sms;

TEST_CASE("the catalogue holds the nine missions") {
  std::set<std::string> keys;
  for (const PresetInfo& info : preset_catalog()) keys.insert(std::string(info.key));
  CHECK(keys == std::set<std::string>{"aac", "homing", "sac", "sca", "cfa", "spc", "lcn", "foraging", "shift"});
  CHECK_FALSE(make_preset("nope"));
  for (const PresetInfo& info : preset_catalog()) {
    const Arena arena = *make_preset(info.key);
    CHECK(missions::find_objective(arena.mission.objective) != nullptr);
    CHECK(arena.mission.robots == 20);
  }
}

TEST_CASE("a preset's demonstrations hold when its objective looks: throughout for the per-tick ones, at the end for the others") {
  for (const PresetInfo& info : preset_catalog()) {
    const Arena arena = *make_preset(info.key);
    CAPTURE(info.key);
    const bool end_time = missions::find_objective(arena.mission.objective)->timing == missions::Timing::EndTime;
    CHECK(arena.mission.demonstrations_hold == (end_time ? DemonstrationHold::AtTheEnd : DemonstrationHold::Throughout));
  }
  // The files written before they did still name their arena by its fingerprint.
  const std::vector<Arena> homing = preset_versions("homing");
  REQUIRE(homing.size() == 2);
  CHECK(homing[1].mission.demonstrations_hold == DemonstrationHold::Throughout);
  const std::vector<Arena> cfa = preset_versions("cfa");
  REQUIRE(cfa.size() == 3);
  CHECK(cfa[2].mission.placement == Placement::Uniform);
  CHECK(cfa[2].mission.demonstrations_hold == DemonstrationHold::Throughout);
  CHECK(preset_versions("aac").size() == 2);
  CHECK(preset_versions("sac").size() == 1);
}

TEST_CASE("preset geometry follows missions.md") {
  const Arena aac = *make_preset("aac");
  CHECK(floor_color_at(aac, {0, 0.6}) == FloorColor::Black);
  CHECK(floor_color_at(aac, {0, -0.6}) == FloorColor::White);
  CHECK(floor_color_at(aac, {0, 0}) == FloorColor::Gray);
  REQUIRE(aac.lights.size() == 1);
  CHECK(aac.lights[0].position == Vec2{0, -1.5});
  CHECK(aac.lights[0].intensity == 3);
  CHECK(aac.mission.length_s == 180);

  const Arena homing = *make_preset("homing");
  CHECK(floor_color_at(homing, {0, -0.7}) == FloorColor::Black);
  CHECK(homing.lights.empty());
  REQUIRE(homing.spawns.size() == 1);
  CHECK(contains(homing.spawns[0].area, {0, 0.7}));
  CHECK_FALSE(contains(homing.spawns[0].area, {0, 0.5}));

  const Arena sca = *make_preset("sca");
  CHECK(floor_color_at(sca, {0.29, 0.07}) == FloorColor::White);
  CHECK(floor_color_at(sca, {0.8, -0.1}) == FloorColor::Black);
  CHECK(floor_color_at(sca, {-0.8, -0.1}) == FloorColor::Black);
  CHECK(sca.obstacles.size() == 3);
  CHECK(sca.lights[0].intensity == 2);

  const Arena sac = *make_preset("sac");
  CHECK(floor_color_at(sac, {0, 0}) == FloorColor::White);
  CHECK(floor_color_at(sac, {0, -0.8}) == FloorColor::Black);
  CHECK(floor_color_at(sac, {0, 0.8}) == FloorColor::Gray);
  CHECK(sac.obstacles.size() == 3);
  CHECK(sac.lights[0].position.y() > 1.3);  // the opening faces the light

  const Arena cfa = *make_preset("cfa");
  CHECK(cfa.patches.size() == 3);
  for (const Vec2& spot : {Vec2{0.5, 0.5}, Vec2{0.5, -0.5}, Vec2{-0.5, 0}}) CHECK(floor_color_at(cfa, spot) == FloorColor::Black);
}

TEST_CASE("the thesis's four missions have five demonstrations of 20 robots where the mission wants them") {
  auto robots_where = [](const Arena& arena, auto predicate) {
    REQUIRE(arena.demonstrations.size() == 5);
    for (const Demonstration& demo : arena.demonstrations) {
      CHECK_MESSAGE(demo.robots.size() == 20, arena.mission.name << ": " << demo.name);
      for (const RobotPose& r : demo.robots) CHECK_MESSAGE(predicate(r.position), arena.mission.name << ": " << demo.name);
    }
  };
  const Arena aac = *make_preset("aac");
  robots_where(aac, [&](const Vec2& p) { return floor_color_at(aac, p) == FloorColor::Black; });
  const Arena homing = *make_preset("homing");
  robots_where(homing, [&](const Vec2& p) { return floor_color_at(homing, p) == FloorColor::Black; });
  const Arena sac = *make_preset("sac");
  robots_where(sac, [&](const Vec2& p) { return floor_color_at(sac, p) == FloorColor::White; });
  const Arena cfa = *make_preset("cfa");
  robots_where(cfa, [&](const Vec2& p) { return floor_color_at(cfa, p) == FloorColor::Gray; });
  // The five demonstrations differ from one another.
  for (const Arena* arena : {&aac, &homing, &sac, &cfa}) {
    for (std::size_t i = 0; i < 5; ++i)
      for (std::size_t j = i + 1; j < 5; ++j) CHECK(arena->demonstrations[i].robots != arena->demonstrations[j].robots);
  }
}

TEST_CASE("assets/missions holds exactly what the presets produce") {
  for (const PresetInfo& info : preset_catalog()) {
    const Arena arena = *make_preset(info.key);
    const auto base = test::source_dir() / "assets/missions" / std::string(info.key);
    CHECK_MESSAGE(test::read_file(base.string() + ".json") == write_arena_json(arena),
                  info.key << ".json is stale: run `studio presets --write assets/missions`");
    CHECK_MESSAGE(test::read_file(base.string() + ".argos") == write_arena_argos(arena),
                  info.key << ".argos is stale: run `studio presets --write assets/missions`");
  }
}
