#include <pugixml.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/arena/arena_queries.hpp"
#include "core/formats/arena_argos.hpp"
#include "core/formats/arena_json.hpp"
#include "core/formats/number_text.hpp"

namespace sms {

namespace {

std::string pair_text(const Vec2& p) { return format_number(p.x()) + "," + format_number(p.y()); }

// Derived geometry (walls, parked robots) is written to the millimetre, cut toward the centre:
// it is recomputed from the shape on import, and this reproduces the reference stack's wall
// coordinates (1.231, 0.615, 1.066 for the dodecagon) exactly.
std::string rounded_triple(double x, double y, double z) {
  return format_truncated(x, 3) + "," + format_truncated(y, 3) + "," + format_truncated(z, 3);
}

void set(pugi::xml_node node, const char* name, const std::string& value) { node.append_attribute(name) = value.c_str(); }

void write_framework(pugi::xml_node root, const MissionSettings& m) {
  auto framework = root.append_child("framework");
  set(framework.append_child("system"), "threads", "0");
  auto experiment = framework.append_child("experiment");
  set(experiment, "length", format_number(m.length_s));
  set(experiment, "ticks_per_second", std::to_string(m.ticks_per_second));
  set(experiment, "random_seed", std::to_string(m.seed));
}

void write_area(pugi::xml_node parent, const Area& area, const char* circle_tag, const char* rectangle_tag) {
  if (const auto* disk = std::get_if<Disk>(&area)) {
    auto node = parent.append_child(circle_tag);
    set(node, "position", pair_text(disk->center));
    set(node, "radius", format_number(disk->diameter / 2));
    return;
  }
  const Quad& q = std::get<Quad>(area);
  auto node = parent.append_child(rectangle_tag);
  set(node, "center", pair_text(q.center));
  set(node, "angle", format_number(q.orientation_deg));
  set(node, "width", format_number(q.width / 2));  // the Orchestra format uses half extents
  set(node, "height", format_number(q.height / 2));
}

void write_pose(pugi::xml_node parent, const RobotPose& r) {
  auto node = parent.append_child("epuck");
  set(node, "position", pair_text(r.position));
  set(node, "heading", format_number(r.heading_deg));
}

void write_loop_functions(pugi::xml_node root, const Arena& arena) {
  const MissionSettings& m = arena.mission;
  auto lf = root.append_child("loop_functions");
  set(lf, "library", m.loop_functions_library);
  set(lf, "label", m.loop_functions_label);
  auto params = lf.append_child("params");
  set(params, "dist_radius", "1.2");
  set(params, "number_robots", std::to_string(m.robots));

  auto mission = lf.append_child("mission");
  set(mission, "format", std::string(kArenaFormatName));
  set(mission, "version", std::to_string(arena_format_version(arena)));
  set(mission, "name", m.name);
  set(mission, "objective", m.objective);
  set(mission, "next_id", std::to_string(arena.next_id));
  if (m.obstacles_after_placement) set(mission, "obstacles_after_placement", "true");
  if (m.placement != Placement::Uniform) set(mission, "placement", std::string(placement_name(m.placement)));
  if (m.demonstrations_hold != DemonstrationHold::Throughout)
    set(mission, "demonstrations_hold", std::string(demonstration_hold_name(m.demonstrations_hold)));

  const ArenaShape& s = arena.shape;
  auto shape = lf.append_child("arena_shape");
  if (s.kind == ShapeKind::RegularPolygon) {
    set(shape, "kind", "regular_polygon");
    set(shape, "sides", std::to_string(s.sides));
    set(shape, "side_length", format_number(s.side_length));
  } else {
    set(shape, "kind", "rectangle");
    set(shape, "width", format_number(s.width));
    set(shape, "height", format_number(s.height));
  }
  set(shape, "rotation", format_number(s.rotation_deg));
  set(shape, "wall_thickness", format_number(s.wall_thickness));
  set(shape, "wall_height", format_number(s.wall_height));

  for (const FloorPatch& p : arena.patches) {
    write_area(lf, p.area, "circle", "rectangle");
    auto node = lf.last_child();
    node.prepend_attribute("id") = std::to_string(p.id).c_str();
    set(node, "color", std::string(to_string(p.color)));
  }
  for (const SpawnArea& s2 : arena.spawns) {
    write_area(lf, s2.area, "spawnCircle", "spawnRectangle");
    lf.last_child().prepend_attribute("id") = std::to_string(s2.id).c_str();
  }
  for (const RobotPose& r : arena.placed_robots) write_pose(lf, r);
  for (const Demonstration& d : arena.demonstrations) {
    auto node = lf.append_child("demonstration");
    set(node, "id", std::to_string(d.id));
    set(node, "name", d.name);
    if (d.moment)
      set(node, "moment", d.moment->is_instant() ? format_number(d.moment->from_s) : format_number(d.moment->from_s) + "," + format_number(d.moment->to_s));
    for (const RobotPose& r : d.robots) write_pose(node, r);
    for (const Flow& f : d.flows) {
      auto flow = node.append_child("flow");
      set(flow, "from", argos_region(f.from));
      set(flow, "to", argos_region(f.to));
      set(flow, "rate", f.rate_per_minute ? format_number(*f.rate_per_minute) : std::string(kArgosAsOftenAsTheyCan));
    }
  }
}

void write_controllers(pugi::xml_node root, const ArgosExportOptions& options) {
  auto controllers = root.append_child("controllers");
  auto c = controllers.append_child("automode_controller");
  set(c, "id", "automode");
  set(c, "library", "build/src/libautomode.so");
  auto actuators = c.append_child("actuators");
  auto wheels = actuators.append_child("epuck_wheels");
  set(wheels, "implementation", "default");
  set(wheels, "noise_std_dev", "0.05");
  auto leds = actuators.append_child("epuck_rgb_leds");
  set(leds, "implementation", "default");
  set(leds, "medium", "leds");
  auto rab_a = actuators.append_child("epuck_range_and_bearing");
  set(rab_a, "implementation", "medium");
  set(rab_a, "medium", "rab");
  set(rab_a, "data_size", "4");
  set(rab_a, "range", "0.7");

  auto sensors = c.append_child("sensors");
  auto proximity = sensors.append_child("epuck_proximity");
  set(proximity, "implementation", "default");
  set(proximity, "show_rays", "false");
  set(proximity, "noise_level", "0.05");
  set(proximity, "calibrated", "true");
  auto rab_s = sensors.append_child("epuck_range_and_bearing");
  set(rab_s, "implementation", "medium");
  set(rab_s, "medium", "rab");
  set(rab_s, "data_size", "4");
  set(rab_s, "nois_std_deviation", "1.5");  // the reference's own spelling (and ignored by it)
  set(rab_s, "loss_probability", "0.85");
  set(rab_s, "calibrated", "true");
  auto light = sensors.append_child("epuck_light");
  set(light, "implementation", "default");
  set(light, "show_rays", "false");
  set(light, "noise_level", "0.05");
  set(light, "calibrated", "true");
  auto ground = sensors.append_child("epuck_ground");
  set(ground, "implementation", "rot_z_only");
  set(ground, "noise_level", "0.05");
  set(ground, "calibrated", "true");
  auto camera = sensors.append_child("epuck_omnidirectional_camera");
  set(camera, "implementation", "rot_z_only");
  set(camera, "medium", "leds");
  set(camera, "show_rays", "false");
  set(c.append_child("params"), "fsm-config", options.fsm_config);
}

void write_box(pugi::xml_node arena_node, const std::string& id, double sx, double sy, double sz, const Vec2& c,
               double yaw_deg, bool rounded) {
  auto box = arena_node.append_child("box");
  set(box, "id", id);
  set(box, "size", rounded ? rounded_triple(sx, sy, sz) : format_number(sx) + "," + format_number(sy) + "," + format_number(sz));
  set(box, "movable", "false");
  auto body = box.append_child("body");
  set(body, "position", rounded ? rounded_triple(c.x(), c.y(), 0) : pair_text(c) + ",0");
  set(body, "orientation", (rounded ? format_rounded(yaw_deg, 4) : format_number(yaw_deg)) + ",0,0");
}

// Half-open (-90, 90]: the reference lists its walls' yaws that way.
double wall_yaw_deg(double normal_angle) {
  double yaw = std::remainder(radians_to_degrees(normal_angle), 180.0);
  if (yaw <= -90) yaw += 180;
  return yaw;
}

void write_arena(pugi::xml_node root, const Arena& arena) {
  // Robots not placed by hand are parked on a grid outside the walls; the loop function moves
  // them to their start positions, but ARGoS needs every robot declared somewhere free.
  const double parking_x = outer_radius(arena.shape) + 0.3;
  const int parked = std::max(0, arena.mission.robots - static_cast<int>(arena.placed_robots.size()));
  double extent = parking_x + 1.0 + 0.1 * (parked / 10 + 1);
  for (const Light& l : arena.lights) extent = std::max({extent, std::abs(l.position.x()), std::abs(l.position.y())});
  const double size = std::max(10.0, std::ceil(2 * extent + 1));
  // The arena is centred on the floor, so it reaches half its height up; ARGoS refuses a light
  // above that (Foraging's, at 0.75 m, needs 2, as its reference scenario writes).
  double highest = 0;
  for (const Light& l : arena.lights) highest = std::max(highest, l.height);
  const double height = std::max(1.0, std::ceil(2 * (highest + 0.05) - 1e-9));

  auto node = root.append_child("arena");
  set(node, "size", format_number(size) + ", " + format_number(size) + ", " + format_number(height));
  set(node, "center", "0,0,0");
  auto floor = node.append_child("floor");
  set(floor, "id", "floor");
  set(floor, "source", "loop_functions");
  set(floor, "pixels_per_meter", "300");

  for (const Light& l : arena.lights) {
    auto light = node.append_child("light");
    set(light, "id", "light_" + std::to_string(l.id));
    set(light, "position", pair_text(l.position) + "," + format_number(l.height));
    set(light, "orientation", "0,0,0");
    set(light, "color", "yellow");
    set(light, "intensity", format_number(l.intensity));
    set(light, "medium", "leds");
  }

  int index = 1;
  for (const Wall& w : walls(arena.shape)) {
    write_box(node, "wall_" + std::to_string(index++), w.footprint.width, w.footprint.height, w.height, w.footprint.center,
              wall_yaw_deg(w.normal_angle), true);
  }
  for (const Obstacle& o : arena.obstacles) {
    write_box(node, "obstacle_" + std::to_string(o.id), o.length, o.thickness, o.height, o.center, o.orientation_deg, false);
  }

  for (int i = 0; i < arena.mission.robots; ++i) {
    auto epuck = node.append_child("e-puck");
    set(epuck, "id", "epuck" + std::to_string(i + 1));
    auto body = epuck.append_child("body");
    const std::size_t placed = arena.placed_robots.size();
    if (static_cast<std::size_t>(i) < placed) {
      const RobotPose& r = arena.placed_robots[i];
      set(body, "position", pair_text(r.position) + ",0");
      set(body, "orientation", format_number(r.heading_deg) + ",0,0");
    } else {
      const int k = i - static_cast<int>(placed);
      set(body, "position", rounded_triple(parking_x + 0.1 * (k % 10), 0.1 * (k / 10), 0));
      set(body, "orientation", "0,0,0");
    }
    set(epuck.append_child("controller"), "config", "automode");
  }
}

void write_tail(pugi::xml_node root) {
  auto engines = root.append_child("physics_engines");
  set(engines.append_child("dynamics2d"), "id", "dyn2d");
  auto media = root.append_child("media");
  auto led = media.append_child("led");
  set(led, "id", "leds");
  set(led, "grid_size", "1,1,1");
  set(media.append_child("range_and_bearing"), "id", "ircom");
  set(media.append_child("range_and_bearing"), "id", "rab");
  root.append_child("visualization");
}

}  // namespace

std::string argos_region(const FlowRegion& region) {
  switch (region.kind) {
    case FlowRegion::Kind::Patch: return "patch:" + std::to_string(region.element);
    case FlowRegion::Kind::Spawn: return "spawn:" + std::to_string(region.element);
    case FlowRegion::Kind::Color: return "color:" + std::string(to_string(region.color));
  }
  return "";
}

std::string write_arena_argos(const Arena& arena, const ArgosExportOptions& options) {
  pugi::xml_document doc;
  auto declaration = doc.append_child(pugi::node_declaration);
  declaration.append_attribute("version") = "1.0";
  auto root = doc.append_child("argos-configuration");
  root.append_child(pugi::node_comment)
      .set_value(" Written by Swarm Mission Studio. The <mission>, <arena_shape> and <demonstration> elements of "
                 "<loop_functions> are the studio's own; ARGoS ignores them. ");
  write_framework(root, arena.mission);
  write_loop_functions(root, arena);
  write_controllers(root, options);
  write_arena(root, arena);
  write_tail(root);
  std::ostringstream out;
  doc.save(out, "  ", pugi::format_default, pugi::encoding_utf8);
  return out.str();
}

}  // namespace sms
