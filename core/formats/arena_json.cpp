#include "core/formats/arena_json.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <limits>

#include "core/formats/json_fields.hpp"
#include "core/formats/json_parse.hpp"
#include "core/formats/reality_model_json.hpp"

namespace sms {

using nlohmann::json;
using ordered = nlohmann::ordered_json;

namespace {

// ---------------------------------------------------------------- writing

ordered point(const Vec2& p) { return ordered::array({p.x(), p.y()}); }

ordered area_json(const Area& area) {
  if (const auto* disk = std::get_if<Disk>(&area))
    return {{"kind", "disk"}, {"center", point(disk->center)}, {"diameter", disk->diameter}};
  const Quad& q = std::get<Quad>(area);
  return {{"kind", "quad"},      {"center", point(q.center)},        {"width", q.width},
          {"height", q.height}, {"orientation_deg", q.orientation_deg}};
}

ordered pose_json(const RobotPose& r) { return {{"position", point(r.position)}, {"heading_deg", r.heading_deg}}; }

ordered poses_json(const std::vector<RobotPose>& robots) {
  ordered list = ordered::array();
  for (const auto& r : robots) list.push_back(pose_json(r));
  return list;
}

ordered region_json(const FlowRegion& r) {
  switch (r.kind) {
    case FlowRegion::Kind::Patch: return {{"patch", r.element}};
    case FlowRegion::Kind::Spawn: return {{"spawn", r.element}};
    case FlowRegion::Kind::Color: return {{"color", std::string(to_string(r.color))}};
  }
  return {};
}

constexpr std::string_view kAsOftenAsTheyCan = "as often as they can";

ordered flows_json(const std::vector<Flow>& flows) {
  ordered list = ordered::array();
  for (const Flow& f : flows)
    list.push_back({{"from", region_json(f.from)},
                    {"to", region_json(f.to)},
                    {"rate", f.rate_per_minute ? ordered(*f.rate_per_minute) : ordered(std::string(kAsOftenAsTheyCan))}});
  return list;
}

ordered shape_json(const ArenaShape& s) {
  ordered j;
  if (s.kind == ShapeKind::RegularPolygon) {
    j = {{"kind", "regular_polygon"}, {"sides", s.sides}, {"side_length", s.side_length}};
  } else {
    j = {{"kind", "rectangle"}, {"width", s.width}, {"height", s.height}};
  }
  j["rotation_deg"] = s.rotation_deg;
  j["wall_thickness"] = s.wall_thickness;
  j["wall_height"] = s.wall_height;
  return j;
}

ordered mission_json(const MissionSettings& m) {
  ordered j{{"name", m.name},
            {"objective", m.objective},
            {"robots", m.robots},
            {"length_s", m.length_s},
            {"ticks_per_second", m.ticks_per_second},
            {"seed", m.seed}};
  if (m.obstacles_after_placement) j["obstacles_after_placement"] = true;  // written only when set
  if (m.placement != Placement::Uniform) j["placement"] = std::string(placement_name(m.placement));  // likewise
  if (m.demonstrations_hold != DemonstrationHold::Throughout)
    j["demonstrations_hold"] = std::string(demonstration_hold_name(m.demonstrations_hold));  // likewise
  j["loop_functions"] = {{"library", m.loop_functions_library}, {"label", m.loop_functions_label}};
  return j;
}

// One line with ", " and ": " separators.
void write_flat(const ordered& j, std::string& out) {
  if (!j.is_structured()) {
    out += j.dump();
    return;
  }
  const bool object = j.is_object();
  out += object ? '{' : '[';
  bool first = true;
  for (auto it = j.begin(); it != j.end(); ++it) {
    if (!first) out += ", ";
    first = false;
    if (object) out += ordered(it.key()).dump() + ": ";
    write_flat(*it, out);
  }
  out += object ? '}' : ']';
}

// Pretty-printed, but a value that fits on a line stays on one: a robot is one line.
void write_pretty(const ordered& j, std::string& out, int indent) {
  std::string flat;
  write_flat(j, flat);
  if (!j.is_structured() || j.empty() || indent + flat.size() <= 96) {
    out += flat;
    return;
  }
  const bool object = j.is_object();
  out += object ? "{\n" : "[\n";
  std::size_t i = 0;
  for (auto it = j.begin(); it != j.end(); ++it, ++i) {
    out.append(indent + 2, ' ');
    if (object) out += ordered(it.key()).dump() + ": ";
    write_pretty(*it, out, indent + 2);
    out += i + 1 < j.size() ? ",\n" : "\n";
  }
  out.append(indent, ' ');
  out += object ? '}' : ']';
}

// ---------------------------------------------------------------- reading

class Reader {
 public:
  Problems problems;

  void error(const std::string& path, const std::string& message) { problems.push_back({path, message}); }

  bool expect_object(const json& j, const std::string& path) {
    if (j.is_object()) return true;
    error(path, std::string("must be an object, not ") + j.type_name());
    return false;
  }

  void reject_unknown(const json& j, const std::string& path, std::initializer_list<std::string_view> known) {
    for (const auto& [key, value] : j.items()) {
      if (std::find(known.begin(), known.end(), key) == known.end()) {
        std::string list;
        for (auto k : known) list += (list.empty() ? "" : ", ") + std::string(k);
        error(path + "/" + key, "unknown field '" + key + "' (expected: " + list + ")");
      }
    }
  }

  const json* field(const json& obj, const char* key, const std::string& path, bool required) {
    const auto it = obj.find(key);
    if (it == obj.end()) {
      if (required) error(path + "/" + key, std::string("missing required field '") + key + "'");
      return nullptr;
    }
    return &*it;
  }

  void number(const json& obj, const char* key, const std::string& path, double& out, bool required = false) {
    const json* j = field(obj, key, path, required);
    if (!j) return;
    if (!j->is_number()) return error(path + "/" + key, std::string("must be a number, not ") + j->type_name());
    out = j->get<double>();
  }

  template <class Int>
  void integer(const json& obj, const char* key, const std::string& path, Int& out, bool required = false) {
    const json* j = field(obj, key, path, required);
    if (!j) return;
    if (!j->is_number()) return error(path + "/" + key, std::string("must be a whole number, not ") + j->type_name());
    if (j->is_number_unsigned()) {
      const auto v = j->get<std::uint64_t>();
      if (v > static_cast<std::uint64_t>(std::numeric_limits<Int>::max())) return error(path + "/" + key, "is too large: " + j->dump());
      out = static_cast<Int>(v);
      return;
    }
    std::int64_t v = 0;
    if (j->is_number_float()) {
      const double d = j->get<double>();
      if (!(std::abs(d) < 9e18) || d != std::floor(d)) return error(path + "/" + key, "must be a whole number, not " + j->dump());
      v = static_cast<std::int64_t>(d);
    } else {
      v = j->get<std::int64_t>();
    }
    if constexpr (std::is_unsigned_v<Int>) {
      if (v < 0) return error(path + "/" + key, "must not be negative: " + j->dump());
    }
    if (v < static_cast<std::int64_t>(std::numeric_limits<Int>::min()) ||
        (v > 0 && static_cast<std::uint64_t>(v) > static_cast<std::uint64_t>(std::numeric_limits<Int>::max())))
      return error(path + "/" + key, "is out of range: " + j->dump());
    out = static_cast<Int>(v);
  }

  void boolean(const json& obj, const char* key, const std::string& path, bool& out) {
    const json* j = field(obj, key, path, false);
    if (!j) return;
    if (!j->is_boolean()) return error(path + "/" + key, std::string("must be true or false, not ") + j->dump());
    out = j->get<bool>();
  }

  void text(const json& obj, const char* key, const std::string& path, std::string& out, bool required = false) {
    const json* j = field(obj, key, path, required);
    if (!j) return;
    if (!j->is_string()) return error(path + "/" + key, std::string("must be a string, not ") + j->type_name());
    out = j->get<std::string>();
  }

  void vec2(const json& obj, const char* key, const std::string& path, Vec2& out, bool required = true) {
    const json* j = field(obj, key, path, required);
    if (!j) return;
    if (!j->is_array() || j->size() != 2 || !(*j)[0].is_number() || !(*j)[1].is_number())
      return error(path + "/" + key, "must be an array of two numbers [x, y], not " + j->dump());
    out = {(*j)[0].get<double>(), (*j)[1].get<double>()};
  }

  const json* array(const json& obj, const char* key, const std::string& path) {
    const json* j = field(obj, key, path, false);
    if (!j) return nullptr;
    if (!j->is_array()) {
      error(path + "/" + key, std::string("must be an array, not ") + j->type_name());
      return nullptr;
    }
    return j;
  }

  void optional_id(const json& obj, const std::string& path, ElementId& out) { integer(obj, "id", path, out); }

  std::optional<Area> area(const json& j, const std::string& path) {
    std::string kind;
    text(j, "kind", path, kind, true);
    if (kind == "disk") {
      Disk disk;
      vec2(j, "center", path, disk.center);
      number(j, "diameter", path, disk.diameter, true);
      return disk;
    }
    if (kind == "quad") {
      Quad quad;
      vec2(j, "center", path, quad.center);
      number(j, "width", path, quad.width, true);
      number(j, "height", path, quad.height, true);
      number(j, "orientation_deg", path, quad.orientation_deg);
      return quad;
    }
    if (j.contains("kind") && j["kind"].is_string()) error(path + "/kind", "unknown kind '" + kind + "' (expected: disk, quad)");
    return std::nullopt;
  }

  static bool is_disk(const json& j) { return json_fields::string_or(j, "kind") == "disk"; }

  void patches(const json& root, Arena& arena) {
    const json* list = array(root, "patches", "");
    if (!list) return;
    for (std::size_t i = 0; i < list->size(); ++i) {
      const std::string path = "/patches/" + std::to_string(i);
      const json& j = (*list)[i];
      if (!expect_object(j, path)) continue;
      if (is_disk(j)) reject_unknown(j, path, {"id", "kind", "center", "diameter", "color"});
      else reject_unknown(j, path, {"id", "kind", "center", "width", "height", "orientation_deg", "color"});
      FloorPatch patch;
      optional_id(j, path, patch.id);
      std::string color;
      text(j, "color", path, color, true);
      if (j.contains("color") && j["color"].is_string()) {
        if (const auto c = parse_floor_color(color)) patch.color = *c;
        else error(path + "/color", "unknown colour '" + color + "' (expected: black, white, gray)");
      }
      if (auto a = area(j, path)) {
        patch.area = *a;
        arena.patches.push_back(patch);
      }
    }
  }

  void spawns(const json& root, Arena& arena) {
    const json* list = array(root, "spawns", "");
    if (!list) return;
    for (std::size_t i = 0; i < list->size(); ++i) {
      const std::string path = "/spawns/" + std::to_string(i);
      const json& j = (*list)[i];
      if (!expect_object(j, path)) continue;
      if (is_disk(j)) reject_unknown(j, path, {"id", "kind", "center", "diameter"});
      else reject_unknown(j, path, {"id", "kind", "center", "width", "height", "orientation_deg"});
      SpawnArea spawn;
      optional_id(j, path, spawn.id);
      if (auto a = area(j, path)) {
        spawn.area = *a;
        arena.spawns.push_back(spawn);
      }
    }
  }

  void obstacles(const json& root, Arena& arena) {
    const json* list = array(root, "obstacles", "");
    if (!list) return;
    for (std::size_t i = 0; i < list->size(); ++i) {
      const std::string path = "/obstacles/" + std::to_string(i);
      const json& j = (*list)[i];
      if (!expect_object(j, path)) continue;
      reject_unknown(j, path, {"id", "center", "length", "orientation_deg", "thickness", "height"});
      Obstacle o;
      optional_id(j, path, o.id);
      vec2(j, "center", path, o.center);
      number(j, "length", path, o.length, true);
      number(j, "orientation_deg", path, o.orientation_deg);
      number(j, "thickness", path, o.thickness);
      number(j, "height", path, o.height);
      arena.obstacles.push_back(o);
    }
  }

  void lights(const json& root, Arena& arena) {
    const json* list = array(root, "lights", "");
    if (!list) return;
    for (std::size_t i = 0; i < list->size(); ++i) {
      const std::string path = "/lights/" + std::to_string(i);
      const json& j = (*list)[i];
      if (!expect_object(j, path)) continue;
      reject_unknown(j, path, {"id", "position", "height", "intensity"});
      Light l;
      optional_id(j, path, l.id);
      vec2(j, "position", path, l.position);
      number(j, "height", path, l.height);
      number(j, "intensity", path, l.intensity);
      arena.lights.push_back(l);
    }
  }

  void poses(const json& list, const std::string& path, std::vector<RobotPose>& out) {
    for (std::size_t i = 0; i < list.size(); ++i) {
      const std::string robot_path = path + "/" + std::to_string(i);
      const json& j = list[i];
      if (!expect_object(j, robot_path)) continue;
      reject_unknown(j, robot_path, {"position", "heading_deg"});
      RobotPose r;
      vec2(j, "position", robot_path, r.position);
      number(j, "heading_deg", robot_path, r.heading_deg);
      out.push_back(r);
    }
  }

  void demonstrations(const json& root, Arena& arena) {
    const json* list = array(root, "demonstrations", "");
    if (!list) return;
    for (std::size_t i = 0; i < list->size(); ++i) {
      const std::string path = "/demonstrations/" + std::to_string(i);
      const json& j = (*list)[i];
      if (!expect_object(j, path)) continue;
      reject_unknown(j, path, {"id", "name", "robots", "flows", "moment"});
      Demonstration demo;
      optional_id(j, path, demo.id);
      demo.name = "demo " + std::to_string(i + 1);
      text(j, "name", path, demo.name);
      if (const json* robots = array(j, "robots", path)) poses(*robots, path + "/robots", demo.robots);
      else if (!j.contains("robots")) error(path + "/robots", "missing required field 'robots'");
      if (const json* list = array(j, "flows", path)) flows(*list, path + "/flows", demo.flows);
      if (const json* m = field(j, "moment", path, false)) demo.moment = moment(*m, path + "/moment");
      arena.demonstrations.push_back(std::move(demo));
    }
  }

  // {"at_s": t} or {"from_s": t1, "to_s": t2}.
  std::optional<Moment> moment(const json& j, const std::string& path) {
    if (!expect_object(j, path)) return std::nullopt;
    const std::size_t before = problems.size();
    Moment m;
    if (j.contains("at_s")) {
      reject_unknown(j, path, {"at_s"});
      number(j, "at_s", path, m.from_s, true);
      m.to_s = m.from_s;
    } else if (j.contains("from_s") || j.contains("to_s")) {
      reject_unknown(j, path, {"from_s", "to_s"});
      number(j, "from_s", path, m.from_s, true);
      number(j, "to_s", path, m.to_s, true);
    } else {
      error(path, "must be a moment {\"at_s\": seconds} or a window {\"from_s\": seconds, \"to_s\": seconds}");
    }
    if (problems.size() != before) return std::nullopt;
    return m;
  }

  // {"patch": id}, {"spawn": id} or {"color": "black"}.
  std::optional<FlowRegion> region(const json& obj, const char* key, const std::string& path) {
    const json* j = field(obj, key, path, true);
    const std::string where = path + "/" + key;
    if (!j || !expect_object(*j, where)) return std::nullopt;
    if (j->size() != 1) {
      error(where, "must name one region: {\"patch\": id}, {\"spawn\": id} or {\"color\": \"black\"}");
      return std::nullopt;
    }
    FlowRegion r;
    if (j->contains("color")) {
      r.kind = FlowRegion::Kind::Color;
      std::string name;
      text(*j, "color", where, name, true);
      const auto color = parse_floor_color(name);
      if (!color) {
        error(where + "/color", "unknown colour '" + name + "' (expected: black, white, gray)");
        return std::nullopt;
      }
      r.color = *color;
      return r;
    }
    const bool patch = j->contains("patch");
    if (!patch && !j->contains("spawn")) {
      error(where + "/" + j->begin().key(), "unknown region '" + j->begin().key() + "' (expected: patch, spawn, color)");
      return std::nullopt;
    }
    r.kind = patch ? FlowRegion::Kind::Patch : FlowRegion::Kind::Spawn;
    const std::size_t before = problems.size();
    integer(*j, patch ? "patch" : "spawn", where, r.element, true);
    if (problems.size() != before) return std::nullopt;
    return r;
  }

  void flows(const json& list, const std::string& path, std::vector<Flow>& out) {
    for (std::size_t i = 0; i < list.size(); ++i) {
      const std::string flow_path = path + "/" + std::to_string(i);
      const json& j = list[i];
      if (!expect_object(j, flow_path)) continue;
      reject_unknown(j, flow_path, {"from", "to", "rate"});
      Flow f;
      const auto from = region(j, "from", flow_path), to = region(j, "to", flow_path);
      if (const json* rate = field(j, "rate", flow_path, false); rate && !(rate->is_string() && *rate == kAsOftenAsTheyCan)) {
        if (rate->is_number()) f.rate_per_minute = rate->get<double>();
        else error(flow_path + "/rate", "must be trips per robot per minute (a number) or \"" + std::string(kAsOftenAsTheyCan) + "\", not " + rate->dump());
      }
      if (!from || !to) continue;
      f.from = *from;
      f.to = *to;
      out.push_back(f);
    }
  }

  void shape(const json& root, Arena& arena) {
    const json* j = field(root, "shape", "", false);
    if (!j || !expect_object(*j, "/shape")) return;
    ArenaShape& s = arena.shape;
    std::string kind = "regular_polygon";
    text(*j, "kind", "/shape", kind);
    if (kind == "regular_polygon") {
      s.kind = ShapeKind::RegularPolygon;
      reject_unknown(*j, "/shape", {"kind", "sides", "side_length", "rotation_deg", "wall_thickness", "wall_height"});
      integer(*j, "sides", "/shape", s.sides);
      number(*j, "side_length", "/shape", s.side_length);
    } else if (kind == "rectangle") {
      s.kind = ShapeKind::Rectangle;
      reject_unknown(*j, "/shape", {"kind", "width", "height", "rotation_deg", "wall_thickness", "wall_height"});
      number(*j, "width", "/shape", s.width, true);
      number(*j, "height", "/shape", s.height, true);
    } else {
      error("/shape/kind", "unknown shape '" + kind + "' (expected: regular_polygon, rectangle)");
    }
    number(*j, "rotation_deg", "/shape", s.rotation_deg);
    number(*j, "wall_thickness", "/shape", s.wall_thickness);
    number(*j, "wall_height", "/shape", s.wall_height);
  }

  void mission(const json& root, Arena& arena) {
    const json* j = field(root, "mission", "", false);
    if (!j || !expect_object(*j, "/mission")) return;
    MissionSettings& m = arena.mission;
    reject_unknown(*j, "/mission",
                   {"name", "objective", "robots", "length_s", "ticks_per_second", "seed", "obstacles_after_placement", "placement",
                    "demonstrations_hold", "loop_functions"});
    text(*j, "name", "/mission", m.name);
    text(*j, "objective", "/mission", m.objective);
    integer(*j, "robots", "/mission", m.robots);
    number(*j, "length_s", "/mission", m.length_s);
    integer(*j, "ticks_per_second", "/mission", m.ticks_per_second);
    integer(*j, "seed", "/mission", m.seed);
    boolean(*j, "obstacles_after_placement", "/mission", m.obstacles_after_placement);
    std::string placement(placement_name(m.placement));
    text(*j, "placement", "/mission", placement);
    if (const auto named = placement_named(placement)) m.placement = *named;
    else error("/mission/placement", "unknown placement '" + placement + "' (expected: uniform, reference-grid)");
    std::string hold(demonstration_hold_name(m.demonstrations_hold));
    text(*j, "demonstrations_hold", "/mission", hold);
    if (const auto named = demonstration_hold_named(hold)) m.demonstrations_hold = *named;
    else error("/mission/demonstrations_hold", "unknown demonstrations_hold '" + hold + "' (expected: throughout, at-the-end)");
    if (const json* lf = field(*j, "loop_functions", "/mission", false); lf && expect_object(*lf, "/mission/loop_functions")) {
      reject_unknown(*lf, "/mission/loop_functions", {"library", "label"});
      text(*lf, "library", "/mission/loop_functions", m.loop_functions_library);
      text(*lf, "label", "/mission/loop_functions", m.loop_functions_label);
    }
  }

  void header(const json& root) {
    std::string format;
    text(root, "format", "", format, true);
    if (root.contains("format") && root["format"].is_string() && format != kArenaFormatName)
      error("/format", "not a studio arena file: format is '" + format + "', expected '" + std::string(kArenaFormatName) + "'");
    int version = 0;
    integer(root, "version", "", version, true);
    if (root.contains("version") && root["version"].is_number_integer() && (version < kArenaFormatFirstVersion || version > kArenaFormatVersion))
      error("/version", "version " + std::to_string(version) + " is not supported (this studio reads versions " + std::to_string(kArenaFormatFirstVersion) +
                            " to " + std::to_string(kArenaFormatVersion) + ")");
  }
};

}  // namespace

int arena_format_version(const Arena& arena) {
  const bool over_time = std::any_of(arena.demonstrations.begin(), arena.demonstrations.end(),
                                     [](const Demonstration& d) { return !d.flows.empty() || d.moment; });
  return over_time || !arena.reality_model_json.empty() ? 2 : kArenaFormatFirstVersion;
}

std::string write_arena_json(const Arena& arena) {
  ordered root;
  root["format"] = kArenaFormatName;
  root["version"] = arena_format_version(arena);
  root["mission"] = mission_json(arena.mission);
  root["shape"] = shape_json(arena.shape);
  ordered patches = ordered::array(), spawns = ordered::array(), obstacles = ordered::array(),
          lights = ordered::array(), demos = ordered::array();
  for (const auto& p : arena.patches) {
    ordered j = {{"id", p.id}};
    j.update(area_json(p.area));
    j["color"] = std::string(to_string(p.color));
    patches.push_back(j);
  }
  for (const auto& s : arena.spawns) {
    ordered j = {{"id", s.id}};
    j.update(area_json(s.area));
    spawns.push_back(j);
  }
  for (const auto& o : arena.obstacles) {
    obstacles.push_back({{"id", o.id},
                         {"center", point(o.center)},
                         {"length", o.length},
                         {"orientation_deg", o.orientation_deg},
                         {"thickness", o.thickness},
                         {"height", o.height}});
  }
  for (const auto& l : arena.lights) {
    lights.push_back({{"id", l.id}, {"position", point(l.position)}, {"height", l.height}, {"intensity", l.intensity}});
  }
  for (const auto& d : arena.demonstrations) {
    ordered demo{{"id", d.id}, {"name", d.name}, {"robots", poses_json(d.robots)}};
    if (!d.flows.empty()) demo["flows"] = flows_json(d.flows);
    if (d.moment) demo["moment"] = d.moment->is_instant() ? ordered{{"at_s", d.moment->from_s}} : ordered{{"from_s", d.moment->from_s}, {"to_s", d.moment->to_s}};
    demos.push_back(demo);
  }
  root["patches"] = patches;
  root["spawns"] = spawns;
  root["obstacles"] = obstacles;
  root["lights"] = lights;
  root["placed_robots"] = poses_json(arena.placed_robots);
  root["demonstrations"] = demos;
  if (!arena.reality_model_json.empty()) root["reality_model"] = ordered::parse(arena.reality_model_json);
  root["next_id"] = arena.next_id;
  std::string out;
  write_pretty(root, out, 0);
  return out + "\n";
}

ArenaReadResult read_arena_json(std::string_view text) {
  ArenaReadResult result;
  auto parsed = json_parse::parse(text);
  if (!parsed.value) {
    // nlohmann reports a syntax error's line and column; a number too large, its pointer.
    result.problems.push_back({parsed.pointer, parsed.out_of_range ? parsed.error : "not valid JSON: " + parsed.error});
    return result;
  }
  json root = std::move(*parsed.value);
  Reader reader;
  if (!reader.expect_object(root, "")) {
    result.problems = std::move(reader.problems);
    return result;
  }
  reader.reject_unknown(root, "", {"format", "version", "mission", "shape", "patches", "spawns", "obstacles", "lights",
                                   "placed_robots", "demonstrations", "reality_model", "next_id"});
  reader.header(root);
  Arena arena;
  arena.mission.objective.clear();
  reader.mission(root, arena);
  reader.shape(root, arena);
  reader.patches(root, arena);
  reader.spawns(root, arena);
  reader.obstacles(root, arena);
  reader.lights(root, arena);
  if (const json* placed = reader.array(root, "placed_robots", "")) reader.poses(*placed, "/placed_robots", arena.placed_robots);
  reader.demonstrations(root, arena);
  reader.integer(root, "next_id", "", arena.next_id);
  if (const auto it = root.find("reality_model"); it != root.end()) {
    // The model's own reader checks it; its errors start with their pointer inside the model.
    const RealityModelRead model = read_reality_model_json(it->dump());
    for (const std::string& e : model.errors)
      reader.problems.push_back({"/reality_model" + (e.rfind('/', 0) == 0 ? e.substr(0, e.find(':')) : std::string()),
                                 "the reality model: " + (e.rfind('/', 0) == 0 ? e.substr(e.find(':') + 2) : e)});
    if (model.model) arena.reality_model_json = write_reality_model_json(*model.model);
  }
  result.problems = std::move(reader.problems);
  if (has_errors(result.problems)) return result;
  assign_missing_ids(arena);
  result.arena = std::move(arena);
  return result;
}

}  // namespace sms
