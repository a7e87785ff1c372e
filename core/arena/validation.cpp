#include "core/arena/validation.hpp"

#include <cmath>
#include <map>
#include <string>

#include "core/arena/arena_queries.hpp"
#include "core/arena/epuck.hpp"
#include "core/arena/flows.hpp"
#include "core/arena/start_region.hpp"
#include "core/missions/catalog.hpp"

namespace sms {

namespace {

// Beyond this the arena is not one an e-puck swarm can use; it also keeps geometry finite.
constexpr double kMaxExtent = 100.0;
constexpr double kTolerance = 1e-9;

std::string fmt(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", v);
  return buffer;
}

class Checker {
 public:
  explicit Checker(const Arena& arena) : arena_(arena), floor_(inner_floor(arena.shape)) {}

  Problems run() {
    check_shape();
    check_mission();
    check_ids();
    if (shape_ok_) {
      for (std::size_t i = 0; i < arena_.patches.size(); ++i) check_patch(i);
      for (std::size_t i = 0; i < arena_.spawns.size(); ++i) check_spawn(i);
      for (std::size_t i = 0; i < arena_.obstacles.size(); ++i) check_obstacle(i);
      for (std::size_t i = 0; i < arena_.lights.size(); ++i) check_light(i);
      check_robots(arena_.placed_robots, "/placed_robots");
      for (std::size_t i = 0; i < arena_.demonstrations.size(); ++i) check_demonstration(i);
      check_start_capacity();
    }
    return std::move(problems_);
  }

 private:
  void error(std::string path, std::string message) { problems_.push_back({std::move(path), std::move(message)}); }
  void warning(std::string path, std::string message) {
    problems_.push_back({std::move(path), std::move(message), Severity::Warning});
  }

  bool positive(double value, const std::string& path, const char* what) {
    if (std::isfinite(value) && value > 0 && value <= kMaxExtent) return true;
    if (!std::isfinite(value) || value <= 0) error(path, std::string(what) + " must be a positive number, not " + fmt(value));
    else error(path, std::string(what) + " " + fmt(value) + " m exceeds the " + fmt(kMaxExtent) + " m limit");
    return false;
  }

  bool finite_point(const Vec2& p, const std::string& path) {
    if (std::isfinite(p.x()) && std::isfinite(p.y()) && std::abs(p.x()) <= kMaxExtent && std::abs(p.y()) <= kMaxExtent)
      return true;
    error(path, "coordinates must be finite numbers within " + fmt(kMaxExtent) + " m of the centre");
    return false;
  }

  bool finite_angle(double degrees, const std::string& path) {
    if (std::isfinite(degrees)) return true;
    error(path, "orientation must be a finite number of degrees");
    return false;
  }

  void check_shape() {
    const ArenaShape& s = arena_.shape;
    bool ok = true;
    if (s.kind == ShapeKind::RegularPolygon) {
      if (s.sides < 3 || s.sides > 64) {
        error("/shape/sides", "a regular polygon needs 3 to 64 sides, not " + std::to_string(s.sides));
        ok = false;
      }
      ok &= positive(s.side_length, "/shape/side_length", "side length");
    } else {
      ok &= positive(s.width, "/shape/width", "width");
      ok &= positive(s.height, "/shape/height", "height");
    }
    ok &= positive(s.wall_thickness, "/shape/wall_thickness", "wall thickness");
    ok &= positive(s.wall_height, "/shape/wall_height", "wall height");
    ok &= finite_angle(s.rotation_deg, "/shape/rotation_deg");
    if (ok && inner_floor(s).vertices.empty()) {
      error("/shape/wall_thickness", "the walls are thicker than the arena is wide");
      ok = false;
    }
    if (ok && 2 * epuck::kRadius >= inner_circle_diameter(s) - s.wall_thickness) {
      error("/shape", "the arena is too small to hold one e-puck");
      ok = false;
    }
    shape_ok_ = ok;
    if (ok) floor_ = inner_floor(s);
  }

  void check_mission() {
    const MissionSettings& m = arena_.mission;
    if (!m.objective.empty() && !missions::find_objective(m.objective)) {
      std::string known;
      for (const auto& info : missions::objective_catalog()) known += (known.empty() ? "" : ", ") + std::string(info.name);
      error("/mission/objective", "unknown objective '" + m.objective + "' (known: " + known + ")");
    }
    if (m.robots < 1 || m.robots > 1000) error("/mission/robots", "the number of robots must be 1 to 1000, not " + std::to_string(m.robots));
    if (!std::isfinite(m.length_s) || m.length_s <= 0 || m.length_s > 86400)
      error("/mission/length_s", "the length must be more than 0 and at most 86400 s, not " + fmt(m.length_s));
    if (m.ticks_per_second < 1 || m.ticks_per_second > 1000)
      error("/mission/ticks_per_second", "ticks per second must be 1 to 1000, not " + std::to_string(m.ticks_per_second));
    if (m.name.empty()) warning("/mission/name", "the mission has no name");
  }

  void check_ids() {
    std::map<ElementId, int> seen;
    for (ElementId id : element_ids(arena_)) ++seen[id];
    for (auto [id, count] : seen) {
      if (id == 0) error("/next_id", "element id 0 is reserved; every element needs an id of 1 or more");
      else if (count > 1) error("/next_id", "element id " + std::to_string(id) + " is used " + std::to_string(count) + " times");
      if (id >= arena_.next_id) error("/next_id", "next_id " + std::to_string(arena_.next_id) + " must be greater than every element id (" + std::to_string(id) + ")");
    }
  }

  void check_area(const Area& area, const std::string& path) {
    if (const auto* disk = std::get_if<Disk>(&area)) {
      finite_point(disk->center, path + "/center");
      positive(disk->diameter, path + "/diameter", "diameter");
    } else {
      const Quad& quad = std::get<Quad>(area);
      finite_point(quad.center, path + "/center");
      positive(quad.width, path + "/width", "width");
      positive(quad.height, path + "/height", "height");
      finite_angle(quad.orientation_deg, path + "/orientation_deg");
    }
  }

  void check_center_inside(const Area& area, const std::string& path, const char* what) {
    const Vec2 c = center(area);
    if (std::isfinite(c.x()) && std::isfinite(c.y()) && !contains(floor_, c))
      error(path + "/center", std::string(what) + " centre (" + fmt(c.x()) + ", " + fmt(c.y()) + ") lies outside the arena");
  }

  void check_patch(std::size_t i) {
    const std::string path = "/patches/" + std::to_string(i);
    check_area(arena_.patches[i].area, path);
    check_center_inside(arena_.patches[i].area, path, "the patch");
  }

  void check_spawn(std::size_t i) {
    const std::string path = "/spawns/" + std::to_string(i);
    check_area(arena_.spawns[i].area, path);
    check_center_inside(arena_.spawns[i].area, path, "the spawn area");
  }

  void check_obstacle(std::size_t i) {
    const Obstacle& o = arena_.obstacles[i];
    const std::string path = "/obstacles/" + std::to_string(i);
    const bool ok = finite_point(o.center, path + "/center") & positive(o.length, path + "/length", "length") &
                    positive(o.thickness, path + "/thickness", "thickness") &
                    positive(o.height, path + "/height", "height") & finite_angle(o.orientation_deg, path + "/orientation_deg");
    if (!ok) return;
    if (o.length < o.thickness) error(path + "/length", "an obstacle must be at least as long (" + fmt(o.length) + ") as it is thick (" + fmt(o.thickness) + ")");
    for (const Vec2& corner : corners(footprint(o))) {
      if (!contains(floor_, corner)) {
        error(path + "/center", "the obstacle reaches outside the arena");
        break;
      }
    }
  }

  void check_light(std::size_t i) {
    const Light& l = arena_.lights[i];
    const std::string path = "/lights/" + std::to_string(i);
    finite_point(l.position, path + "/position");
    if (!std::isfinite(l.height) || l.height < 0 || l.height > kMaxExtent) error(path + "/height", "height must be 0 to " + fmt(kMaxExtent) + " m, not " + fmt(l.height));
    if (!std::isfinite(l.intensity) || l.intensity < 0 || l.intensity > 1000) error(path + "/intensity", "intensity must be 0 to 1000, not " + fmt(l.intensity));
  }

  void check_robots(const std::vector<RobotPose>& robots, const std::string& path) {
    const StartRegion region(arena_);
    // Robots are numbered from 1 in messages, as the builders list them; the paths count from 0.
    const auto robot = [](std::size_t i) { return "robot " + std::to_string(i + 1); };
    for (std::size_t i = 0; i < robots.size(); ++i) {
      const std::string robot_path = path + "/" + std::to_string(i);
      const RobotPose& r = robots[i];
      if (!finite_point(r.position, robot_path + "/position") || !finite_angle(r.heading_deg, robot_path + "/heading_deg")) continue;
      if (!contains(floor_, r.position) || distance_to_boundary(floor_, r.position) < epuck::kRadius - kTolerance) {
        error(robot_path + "/position", robot(i) + " at (" + fmt(r.position.x()) + ", " + fmt(r.position.y()) + ") is not inside the arena");
        continue;
      }
      if (!region.robot_fits(r.position, epuck::kRadius - kTolerance))
        error(robot_path + "/position", robot(i) + " overlaps an obstacle");
      for (std::size_t j = 0; j < i; ++j) {
        if ((robots[j].position - r.position).norm() < 2 * epuck::kRadius - kTolerance) {
          error(robot_path + "/position", robot(i) + " overlaps " + robot(j) + " (centres closer than 0.07 m)");
          break;
        }
      }
    }
  }

  void check_demonstration(std::size_t i) {
    const Demonstration& demo = arena_.demonstrations[i];
    const std::string path = "/demonstrations/" + std::to_string(i);
    if (demo.robots.empty() && demo.flows.empty()) error(path + "/robots", "the demonstration has no robots and no flow");
    else if (!demo.robots.empty() && static_cast<int>(demo.robots.size()) != arena_.mission.robots)
      warning(path + "/robots", "the demonstration places " + std::to_string(demo.robots.size()) + " robots but the mission uses " + std::to_string(arena_.mission.robots));
    check_robots(demo.robots, path + "/robots");
    if (demo.moment) check_moment(demo, path + "/moment");
    for (std::size_t k = 0; k < demo.flows.size(); ++k) check_flow(demo.flows[k], path + "/flows/" + std::to_string(k));
  }

  void check_moment(const Demonstration& demo, const std::string& path) {
    const Moment& m = *demo.moment;
    const double length = arena_.mission.length_s;
    if (!std::isfinite(m.from_s) || !std::isfinite(m.to_s)) {
      error(path, "the moment must be a number of seconds");
      return;
    }
    const std::string what = m.is_instant() ? "the moment " + fmt(m.from_s) + " s" : "the window " + fmt(m.from_s) + " - " + fmt(m.to_s) + " s";
    if (m.from_s > m.to_s) error(path + "/to_s", "the window ends at " + fmt(m.to_s) + " s, before it starts at " + fmt(m.from_s) + " s");
    else if (m.from_s < 0 || m.to_s > length + kTolerance) error(path, what + " is outside the run, which lasts " + fmt(length) + " s");
    if (demo.robots.empty())
      error(path, "a moment says when the robots' configuration should hold, and this demonstration places none (its flows count over the whole run)");
  }

  bool check_region(const FlowRegion& region, const std::string& path) {
    if (!region_areas(arena_, region).empty()) return true;
    if (region.kind == FlowRegion::Kind::Color) error(path + "/color", "there is no " + std::string(to_string(region.color)) + " patch");
    else error(path, std::string("the arena has no ") + (region.kind == FlowRegion::Kind::Patch ? "patch" : "spawn area") + " with id " +
                         std::to_string(region.element));
    return false;
  }

  void check_flow(const Flow& flow, const std::string& path) {
    const bool regions = check_region(flow.from, path + "/from") & check_region(flow.to, path + "/to");
    if (flow.rate_per_minute && !(std::isfinite(*flow.rate_per_minute) && *flow.rate_per_minute > 0))
      error(path + "/rate", "the rate must be a positive number of trips per robot per minute, not " + fmt(*flow.rate_per_minute));
    if (!regions) return;
    if (flow.from == flow.to) {
      error(path + "/to", "the flow goes from " + describe_region(arena_, flow.from) + " to the same region: a trip needs two");
      return;
    }
    const double d = region_distance(arena_, flow.from, flow.to);
    if (flow.rate_per_minute && std::isfinite(*flow.rate_per_minute) && *flow.rate_per_minute > max_rate_per_minute(d) + kTolerance)
      error(path + "/rate", fmt(*flow.rate_per_minute) + " trips per robot per minute between " + describe_region(arena_, flow.from) + " and " +
                                describe_region(arena_, flow.to) + " is more than the robots can make: at most " + fmt(max_rate_per_minute(d)) +
                                " at the e-puck's top speed over " + fmt(d) + " m");
  }

  void check_start_capacity() {
    const int placed = static_cast<int>(arena_.placed_robots.size());
    if (placed > arena_.mission.robots) {
      error("/placed_robots", std::to_string(placed) + " robots are placed by hand but the mission uses only " + std::to_string(arena_.mission.robots));
      return;
    }
    const int needed = arena_.mission.robots - placed;
    if (needed <= 0 || arena_.mission.robots > 1000) return;
    const StartRegion region(arena_);
    // Every `studio simulate` validates its arena: a count on 4 cm cells (a sixteenth of the
    // probes) settles the usual case of a region far larger than needed; only a close one is
    // measured on the fine grid.
    if (region.capacity(0.04) - placed >= needed + needed / 4 + 5) return;
    const int capacity = region.capacity() - placed;
    if (capacity < needed) {
      const std::string where = arena_.spawns.empty() ? "/mission/robots" : "/spawns";
      error(where, std::string(arena_.spawns.empty() ? "the default start disc (r 1.2 m)" : "the spawn areas") + " can hold about " + std::to_string(std::max(capacity, 0)) + " robots but " + std::to_string(needed) + " must start there");
    }
  }

  const Arena& arena_;
  ConvexPolygon floor_;
  bool shape_ok_ = false;
  Problems problems_;
};

}  // namespace

Problems validate(const Arena& arena) { return Checker(arena).run(); }

}  // namespace sms
