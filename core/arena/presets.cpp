#include "core/arena/presets.hpp"

#include <array>
#include <string>
#include <tuple>

#include "core/arena/arena_queries.hpp"
#include "core/arena/epuck.hpp"
#include "core/arena/preset_demonstrations.hpp"
#include "core/arena/start_region.hpp"

namespace sms {

namespace {

constexpr std::array kPresets{
    PresetInfo{"aac", "AAC -- aggregation with ambient cues (thesis 7.1)"},
    PresetInfo{"homing", "Homing (thesis 7.2)"},
    PresetInfo{"sac", "SAC -- sheltering with ambient cues (thesis 7.3)"},
    PresetInfo{"sca", "SCA -- shelter with constrained access (AutoMoDe-Chocolate)"},
    PresetInfo{"cfa", "CFA -- coverage with forbidden areas (thesis 7.4)"},
    PresetInfo{"spc", "SPC -- surface and perimeter coverage"},
    PresetInfo{"lcn", "LCN -- largest covering network"},
    PresetInfo{"foraging", "Foraging -- two sources and a nest (AutoMoDe-Vanilla)"},
    PresetInfo{"shift", "Shift -- on the white disc for a minute, then on the black one"},
};

constexpr int kRobots = 20;
constexpr double kDiscRadius = 0.3;

// `hold`: when the objective looks at the swarm, which is what the demonstrations of a user who
// knew it would say (every tick: throughout; the final state: at the end).
Arena base(const std::string& name, const std::string& objective, double length_s, DemonstrationHold hold) {
  Arena arena;
  arena.mission.demonstrations_hold = hold;
  arena.mission.name = name;
  arena.mission.objective = objective;
  arena.mission.robots = kRobots;
  arena.mission.length_s = length_s;
  return arena;
}

void disc_patch(Arena& arena, Vec2 center, FloorColor color) {
  add_patch(arena, FloorPatch{0, Disk{center, 2 * kDiscRadius}, color});
}

void demo(Arena& arena, const std::string& name, std::vector<RobotPose> robots) {
  add_demonstration(arena, Demonstration{0, name, std::move(robots), {}, std::nullopt});
}

// A robot whose centre is on the disc, its body on the floor and off every obstacle.
layouts::Accept on_disc(const Arena& arena, Vec2 center, double radius) {
  return [&arena, center, radius](const Vec2& p) {
    return (p - center).norm() <= radius && StartRegion(arena).robot_fits(p, epuck::kRadius + 0.002);
  };
}

// Five aggregates on one disc, as thesis figures 7.1 and 7.3 show them: tight clusters,
// looser ones, rings, and a cluster pushed to one side.
void aggregation_demos(Arena& arena, Vec2 spot, Vec2 toward) {
  const double r = kDiscRadius - 0.01;
  const auto accept = on_disc(arena, spot, r);
  const Vec2 low = spot - Vec2{r, r}, high = spot + Vec2{r, r};
  demo(arena, "tight cluster on the spot", layouts::on_sites(layouts::hex_sites(spot, r, 0.075), kRobots, accept, false, 1));
  demo(arena, "spread over the spot", layouts::random_packing(low, high, kRobots, accept, 11));
  demo(arena, "rings on the spot", layouts::rings(spot, {0, 0.12, 0.23}, {1, 6, 13}));
  const Vec2 shifted = spot + 0.09 * toward.normalized();
  demo(arena, "cluster on one side of the spot",
       layouts::on_sites(layouts::hex_sites(shifted, r, 0.075), kRobots, accept, false, 3));
  demo(arena, "loose group on the spot", layouts::on_sites(layouts::hex_sites(spot, r, 0.09), kRobots, accept, true, 5));
}

Arena aac() {
  // Reference (Chocolate) geometry: black spot away from the light. The Orchestra version of
  // the thesis swaps the two colours; docs/missions.md says why the reference one is kept.
  Arena arena = base("AAC", "AAC", 180, DemonstrationHold::Throughout);
  arena.mission.placement = Placement::ReferenceGrid;  // as the reference (docs/fidelity.md, "Where a run starts")
  disc_patch(arena, {0, 0.6}, FloorColor::Black);
  disc_patch(arena, {0, -0.6}, FloorColor::White);
  add_light(arena, Light{0, {0, -1.5}, 0.4, 3.0});
  aggregation_demos(arena, {0, 0.6}, {0, 1});
  return arena;
}

Arena homing() {
  Arena arena = base("Homing", "Homing", 120, DemonstrationHold::AtTheEnd);
  disc_patch(arena, {0, -0.7}, FloorColor::Black);
  add_spawn(arena, SpawnArea{0, Quad{{0, 0.8}, 1.3, 0.4, 0}});
  aggregation_demos(arena, {0, -0.7}, {0, -1});
  return arena;
}

Arena sac() {
  // Thesis 7.3 geometry. Orchestra's rectangle sizes are half extents, so the thesis's
  // 25 x 15 cm shelter is 0.5 x 0.3 m, which its 0.50 m back wall and 0.35 m side walls close.
  Arena arena = base("SAC", "SAC", 180, DemonstrationHold::Throughout);
  const double half_w = 0.25, half_h = 0.15, t = 0.01;
  add_patch(arena, FloorPatch{0, Quad{{0, -0.575}, 2.6, 1.45, 0}, FloorColor::Black});
  add_patch(arena, FloorPatch{0, Quad{{0, 0}, 2 * half_w, 2 * half_h, 0}, FloorColor::White});
  add_obstacle(arena, Obstacle{0, {0, -half_h - t / 2}, 0.50, 0, t, 0.08});
  add_obstacle(arena, Obstacle{0, {-half_w - t / 2, 0}, 0.35, 90, t, 0.08});
  add_obstacle(arena, Obstacle{0, {half_w + t / 2, 0}, 0.35, 90, t, 0.08});
  add_light(arena, Light{0, {0, 1.5}, 0.4, 3.0});

  const auto accept = [&arena, half_w, half_h](const Vec2& p) {
    return std::abs(p.x()) < half_w && p.y() > -half_h && p.y() < half_h &&
           StartRegion(arena).robot_fits(p, epuck::kRadius + 0.002);
  };
  const auto sites = [&](Vec2 from) { return layouts::hex_sites(from, 0.6, 0.075); };
  demo(arena, "packed at the back of the shelter", layouts::on_sites(sites({0, -half_h}), kRobots, accept, false, 0));
  demo(arena, "scattered in the shelter", layouts::on_sites(sites({0, 0}), kRobots, accept, true, 21));
  demo(arena, "gathered in the middle", layouts::on_sites(sites({0, 0}), kRobots, accept, false, 0));
  demo(arena, "crowding the entrance", layouts::on_sites(sites({0, half_h}), kRobots, accept, false, 0));
  demo(arena, "filling the shelter", layouts::on_sites(sites({0.02, 0.01}), kRobots, accept, true, 23));
  return arena;
}

Arena sca() {
  Arena arena = base("SCA", "SCA", 120, DemonstrationHold::Throughout);
  arena.mission.obstacles_after_placement = true;  // as the reference Chocolate loop function
  arena.mission.placement = Placement::ReferenceGrid;  // likewise (docs/fidelity.md, "Where a run starts")
  add_patch(arena, FloorPatch{0, Quad{{0, 0}, 0.6, 0.15, 0}, FloorColor::White});
  disc_patch(arena, {0.8, -0.1}, FloorColor::Black);
  disc_patch(arena, {-0.8, -0.1}, FloorColor::Black);
  add_obstacle(arena, Obstacle{0, {0, -0.1}, 0.65, 0, 0.05, 0.2});
  add_obstacle(arena, Obstacle{0, {-0.3125, -0.025}, 0.2, 90, 0.05, 0.2});
  add_obstacle(arena, Obstacle{0, {0.3125, -0.025}, 0.2, 90, 0.05, 0.2});
  add_light(arena, Light{0, {0, 1.5}, 0.4, 2.0});
  return arena;
}

Arena cfa() {
  Arena arena = base("CFA", "CFA", 180, DemonstrationHold::AtTheEnd);
  arena.mission.placement = Placement::ReferenceGrid;  // as AAC
  const std::array<Vec2, 3> spots{Vec2{0.5, 0.5}, Vec2{0.5, -0.5}, Vec2{-0.5, 0}};
  for (const Vec2& s : spots) disc_patch(arena, s, FloorColor::Black);
  const auto accept = [&arena, spots](const Vec2& p) {
    for (const Vec2& s : spots) {
      if ((p - s).norm() <= kDiscRadius + epuck::kRadius) return false;
    }
    return StartRegion(arena).robot_fits(p, epuck::kRadius + 0.03);
  };
  const double extent = 1.25;
  const std::array<const char*, 5> names{"spread evenly", "spread evenly, another draw", "spread evenly, a third draw",
                                         "spread evenly, a fourth draw", "spread evenly, a fifth draw"};
  for (std::size_t k = 0; k < names.size(); ++k)
    demo(arena, names[k], layouts::spread({-extent, -extent}, {extent, extent}, kRobots, accept, 31 + k));
  return arena;
}

Arena spc() {
  Arena arena = base("SPC", "SPC", 120, DemonstrationHold::AtTheEnd);
  add_patch(arena, FloorPatch{0, Quad{{-0.6, 0}, 0.6, 0.6, 0}, FloorColor::White});
  disc_patch(arena, {0.6, 0}, FloorColor::Black);
  return arena;
}

Arena lcn() { return base("LCN", "LCN", 120, DemonstrationHold::AtTheEnd); }

// The reference's two-spot foraging (missions.md section 6): black sources of radius 0.15 m,
// the nest white where y < -0.6 (a patch reaching past the walls), the light behind it.
Arena foraging() {
  Arena arena = base("Foraging", "Foraging", 250, DemonstrationHold::Throughout);
  arena.mission.placement = Placement::ReferenceGrid;  // as AAC
  for (const double x : {0.75, -0.75}) add_patch(arena, FloorPatch{0, Disk{{x, 0}, 0.3}, FloorColor::Black});
  const ElementId nest = add_patch(arena, FloorPatch{0, Quad{{0, -1.0}, 3.0, 0.8, 0}, FloorColor::White});
  add_light(arena, Light{0, {0, -1.25}, 0.75, 5.0});
  // What the mission asks, demonstrated rather than written: carry from either source to the
  // nest, as often as the robots can.
  const FlowRegion sources{FlowRegion::Kind::Color, 0, FloorColor::Black};
  const FlowRegion home{FlowRegion::Kind::Patch, nest};
  add_demonstration(arena, Demonstration{0, "carry from the sources to the nest", {}, {Flow{sources, home, std::nullopt}}, std::nullopt});
  return arena;
}

// A sequence (docs/missions.md, "Shift"): AAC's arena, the swarm on the white disc during the
// first minute and on the black one during the second. The controller has no clock; what can
// end its first phase is what the modules have (a fixed-probability transition, the neighbours).
Arena shift() {
  Arena arena = base("Shift", "Shift", 120, DemonstrationHold::Throughout);
  arena.mission.placement = Placement::ReferenceGrid;  // as AAC
  const Vec2 black{0, 0.6}, white{0, -0.6};
  disc_patch(arena, black, FloorColor::Black);
  disc_patch(arena, white, FloorColor::White);
  add_light(arena, Light{0, {0, -1.5}, 0.4, 3.0});
  const double r = kDiscRadius - 0.01;
  for (const auto& [spot, colour, moment] : {std::tuple{white, "white", Moment{0, 60}}, std::tuple{black, "black", Moment{60, 120}}}) {
    const auto accept = on_disc(arena, spot, r);
    const std::string when = moment.from_s == 0 ? "in the first minute" : "in the second minute";
    add_demonstration(arena, Demonstration{0, std::string("on the ") + colour + " disc " + when,
                                           layouts::on_sites(layouts::hex_sites(spot, r, 0.075), kRobots, accept, false, 1), {}, moment});
    add_demonstration(arena, Demonstration{0, std::string("spread over the ") + colour + " disc " + when,
                                           layouts::random_packing(spot - Vec2{r, r}, spot + Vec2{r, r}, kRobots, accept, 11), {}, moment});
  }
  return arena;
}

}  // namespace

std::span<const PresetInfo> preset_catalog() { return kPresets; }

std::optional<Arena> make_preset(std::string_view key) {
  if (key == "aac") return aac();
  if (key == "homing") return homing();
  if (key == "sac") return sac();
  if (key == "sca") return sca();
  if (key == "cfa") return cfa();
  if (key == "spc") return spc();
  if (key == "lcn") return lcn();
  if (key == "foraging") return foraging();
  if (key == "shift") return shift();
  return std::nullopt;
}

std::vector<Arena> preset_versions(std::string_view key) {
  std::vector<Arena> versions;
  auto preset = make_preset(key);
  if (!preset) return versions;
  versions.push_back(*preset);
  // Before 2026-12-22 every preset's demonstrations held throughout (the end-time missions'
  // now hold at the end).
  if (preset->mission.demonstrations_hold != DemonstrationHold::Throughout) {
    preset->mission.demonstrations_hold = DemonstrationHold::Throughout;
    versions.push_back(*preset);
  }
  // Before 2026-12-21 AAC and CFA drew their robots uniformly (SCA before 2026-12-18, when it
  // had no demonstrations, so no design result names it).
  if (key == "aac" || key == "cfa") {
    preset->mission.placement = Placement::Uniform;
    versions.push_back(*preset);
  }
  return versions;
}

}  // namespace sms
