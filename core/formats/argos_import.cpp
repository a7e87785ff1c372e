#include <pugixml.hpp>

#include <algorithm>
#include <cctype>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

#include "core/formats/arena_argos.hpp"
#include "core/formats/arena_json.hpp"
#include "core/formats/number_text.hpp"
#include "core/formats/wall_detection.hpp"
#include "core/missions/catalog.hpp"

namespace sms {

namespace {

class ArgosReader {
 public:
  explicit ArgosReader(std::string_view text) : text_(text) {}

  ArgosReadResult read() {
    ArgosReadResult result;
    pugi::xml_document doc;
    const auto parsed = doc.load_buffer(text_.data(), text_.size(), pugi::parse_default | pugi::parse_declaration);
    if (!parsed) {
      problems_.push_back({"", std::string("not well-formed XML: ") + parsed.description(), Severity::Error,
                           line_at(static_cast<std::size_t>(std::max<std::ptrdiff_t>(parsed.offset, 0)))});
      result.problems = std::move(problems_);
      return result;
    }
    const auto root = doc.child("argos-configuration");
    if (!root) {
      const auto first = doc.document_element();
      problems_.push_back({"/", std::string("not an ARGoS experiment: the root element is <") + first.name() +
                                    ">, expected <argos-configuration>",
                           Severity::Error, first ? line_of(first) : 1});
      result.problems = std::move(problems_);
      return result;
    }
    Arena arena;
    arena.mission.objective.clear();
    read_framework(root, arena);
    read_loop_functions(root, arena);
    result.fsm_config = read_fsm_config(root);
    read_arena(root, arena);
    result.problems = std::move(problems_);
    if (has_errors(result.problems)) return result;
    assign_missing_ids(arena);
    result.arena = std::move(arena);
    return result;
  }

 private:
  // ------------------------------------------------------------ locations

  int line_at(std::size_t offset) const {
    offset = std::min(offset, text_.size());
    return 1 + static_cast<int>(std::count(text_.begin(), text_.begin() + static_cast<std::ptrdiff_t>(offset), '\n'));
  }
  int line_of(pugi::xml_node node) const { return line_at(static_cast<std::size_t>(std::max<std::ptrdiff_t>(node.offset_debug(), 0))); }

  static std::string path_of(pugi::xml_node node) {
    std::vector<std::string> parts;
    for (auto n = node; n && n.type() == pugi::node_element; n = n.parent()) {
      int index = 1, count = 0;
      for (auto s = n.parent().child(n.name()); s; s = s.next_sibling(n.name())) {
        ++count;
        if (s == n) index = count;
      }
      parts.push_back(std::string(n.name()) + (count > 1 ? "[" + std::to_string(index) + "]" : ""));
    }
    std::string path;
    for (auto it = parts.rbegin(); it != parts.rend(); ++it) path += "/" + *it;
    return path;
  }

  void error(pugi::xml_node node, const std::string& message) {
    problems_.push_back({path_of(node), message, Severity::Error, line_of(node)});
  }
  void warning(pugi::xml_node node, const std::string& message) {
    problems_.push_back({path_of(node), message, Severity::Warning, line_of(node)});
  }

  // ------------------------------------------------------------ attributes

  const char* attr_text(pugi::xml_node node, const char* name, bool required) {
    const auto a = node.attribute(name);
    if (!a) {
      if (required) error(node, std::string("<") + node.name() + "> needs the attribute '" + name + "'");
      return nullptr;
    }
    return a.value();
  }

  std::optional<double> number(pugi::xml_node node, const char* name, bool required) {
    const char* text = attr_text(node, name, required);
    if (!text) return std::nullopt;
    if (auto v = parse_number(text)) return v;
    error(node, std::string("attribute '") + name + "' of <" + node.name() + "> must be a number, not '" + text + "'");
    return std::nullopt;
  }

  std::optional<long long> integer(pugi::xml_node node, const char* name, bool required) {
    const char* text = attr_text(node, name, required);
    if (!text) return std::nullopt;
    if (auto v = parse_integer(text)) return v;
    error(node, std::string("attribute '") + name + "' of <" + node.name() + "> must be a whole number, not '" + text + "'");
    return std::nullopt;
  }

  // "x,y" or "x,y,z" (spaces allowed); at least `minimum` components.
  std::optional<std::vector<double>> numbers(pugi::xml_node node, const char* name, std::size_t minimum, bool required) {
    const char* text = attr_text(node, name, required);
    if (!text) return std::nullopt;
    std::vector<double> values;
    std::string_view rest(text);
    bool ok = true;
    while (true) {
      const auto comma = rest.find(',');
      const auto v = parse_number(rest.substr(0, comma));
      if (!v) {
        ok = false;
        break;
      }
      values.push_back(*v);
      if (comma == std::string_view::npos) break;
      rest.remove_prefix(comma + 1);
    }
    if (ok && values.size() >= minimum && values.size() <= 3) return values;
    error(node, std::string("attribute '") + name + "' of <" + node.name() + "> must be " +
                    (minimum == 2 ? "\"x,y\"" : "\"x,y,z\"") + " numbers separated by commas, not '" + text + "'");
    return std::nullopt;
  }

  std::optional<Vec2> point(pugi::xml_node node, const char* name, bool required = true) {
    const auto v = numbers(node, name, 2, required);
    if (!v) return std::nullopt;
    return Vec2{(*v)[0], (*v)[1]};
  }

  // Ids we wrote look like "prefix_N"; anything else gets a fresh id later.
  static ElementId id_after(const char* text, const char* prefix) {
    const std::size_t n = std::strlen(prefix);
    if (std::strncmp(text, prefix, n) != 0) return 0;
    const auto v = parse_integer(text + n);
    return v && *v > 0 && *v < (1LL << 31) ? static_cast<ElementId>(*v) : 0;
  }

  ElementId element_id(pugi::xml_node node) {
    const auto a = node.attribute("id");
    if (!a) return 0;
    const auto v = parse_integer(a.value());
    if (!v || *v <= 0 || *v >= (1LL << 31)) {
      warning(node, std::string("id '") + a.value() + "' is not a positive whole number; a new id is given");
      return 0;
    }
    return static_cast<ElementId>(*v);
  }

  // ------------------------------------------------------------ sections

  void read_framework(pugi::xml_node root, Arena& arena) {
    const auto experiment = root.child("framework").child("experiment");
    if (!experiment) {
      warning(root, "no <framework><experiment>: length 120 s and 10 ticks per second are assumed");
      return;
    }
    if (auto v = number(experiment, "length", false)) arena.mission.length_s = *v;
    if (auto v = integer(experiment, "ticks_per_second", false)) {
      if (*v < 1 || *v > 1000) error(experiment, "ticks_per_second must be 1 to 1000, not " + std::to_string(*v));
      else arena.mission.ticks_per_second = static_cast<int>(*v);
    }
    if (auto v = integer(experiment, "random_seed", false)) {
      if (*v < 0) error(experiment, "random_seed must not be negative");
      else arena.mission.seed = static_cast<std::uint64_t>(*v);
    }
  }

  void read_area_children(pugi::xml_node lf, Arena& arena) {
    for (auto node : lf.children()) {
      const std::string tag = node.name();
      if (tag == "circle" || tag == "spawnCircle") {
        const auto center = point(node, "position");
        const auto radius = number(node, "radius", true);
        if (!center || !radius) continue;
        add_area(node, tag == "circle", Disk{*center, 2 * *radius}, arena);
      } else if (tag == "rectangle" || tag == "spawnRectangle") {
        const auto center = point(node, "center");
        const auto width = number(node, "width", true);
        const auto height = number(node, "height", true);
        const auto angle = number(node, "angle", false);
        if (!center || !width || !height) continue;
        add_area(node, tag == "rectangle", Quad{*center, 2 * *width, 2 * *height, angle.value_or(0)}, arena);
      } else if (tag == "epuck") {
        if (auto pose = robot_pose(node)) arena.placed_robots.push_back(*pose);
      } else if (tag == "demonstration") {
        Demonstration demo;
        demo.id = element_id(node);
        demo.name = node.attribute("name") ? node.attribute("name").value()
                                           : "demo " + std::to_string(arena.demonstrations.size() + 1);
        for (auto robot : node.children("epuck")) {
          if (auto pose = robot_pose(robot)) demo.robots.push_back(*pose);
        }
        for (auto flow : node.children("flow"))
          if (auto f = read_flow(flow)) demo.flows.push_back(*f);
        demo.moment = read_moment(node);
        arena.demonstrations.push_back(std::move(demo));
      }
    }
  }

  // moment="60" (seconds) or moment="30,60" (a window).
  std::optional<Moment> read_moment(pugi::xml_node node) {
    const char* text = attr_text(node, "moment", false);
    if (!text) return std::nullopt;
    std::string_view t(text);
    const auto comma = t.find(',');
    const auto from = parse_number(t.substr(0, comma));
    const auto to = comma == std::string_view::npos ? from : parse_number(t.substr(comma + 1));
    if (from && to) return Moment{*from, *to};
    error(node, std::string("attribute 'moment' of <demonstration> must be seconds (\"60\") or a window (\"30,60\"), not '") + text + "'");
    return std::nullopt;
  }

  std::optional<Flow> read_flow(pugi::xml_node node) {
    Flow f;
    for (auto [name, region] : {std::pair{"from", &f.from}, std::pair{"to", &f.to}}) {
      const char* text = attr_text(node, name, true);
      if (!text) return std::nullopt;
      const auto parsed = parse_argos_region(text);
      if (!parsed) {
        error(node, std::string("attribute '") + name + "' of <flow> must be patch:ID, spawn:ID or color:COLOUR, not '" + text + "'");
        return std::nullopt;
      }
      *region = *parsed;
    }
    if (const char* rate = attr_text(node, "rate", false); rate && std::string_view(rate) != kArgosAsOftenAsTheyCan) {
      const auto v = number(node, "rate", true);
      if (!v) return std::nullopt;
      f.rate_per_minute = *v;
    }
    return f;
  }

  void add_area(pugi::xml_node node, bool is_patch, Area area, Arena& arena) {
    if (!is_patch) {
      arena.spawns.push_back(SpawnArea{element_id(node), area});
      return;
    }
    FloorColor color = FloorColor::Black;
    if (const char* text = attr_text(node, "color", true)) {
      if (const auto c = parse_floor_color(text)) color = *c;
      else return error(node, std::string("attribute 'color' of <") + node.name() + "> must be black, white or gray, not '" + text + "'");
    } else {
      return;
    }
    arena.patches.push_back(FloorPatch{element_id(node), area, color});
  }

  std::optional<RobotPose> robot_pose(pugi::xml_node node) {
    const auto position = point(node, "position");
    const auto heading = number(node, "heading", false);
    if (!position) return std::nullopt;
    return RobotPose{*position, heading.value_or(0)};
  }

  void read_shape_metadata(pugi::xml_node node, Arena& arena) {
    ArenaShape& s = arena.shape;
    const char* kind = attr_text(node, "kind", true);
    if (!kind) return;
    if (std::string_view(kind) == "regular_polygon") {
      s.kind = ShapeKind::RegularPolygon;
      if (auto v = integer(node, "sides", true)) s.sides = static_cast<int>(std::clamp<long long>(*v, -1, 1000));
      if (auto v = number(node, "side_length", true)) s.side_length = *v;
    } else if (std::string_view(kind) == "rectangle") {
      s.kind = ShapeKind::Rectangle;
      if (auto v = number(node, "width", true)) s.width = *v;
      if (auto v = number(node, "height", true)) s.height = *v;
    } else {
      return error(node, std::string("attribute 'kind' of <arena_shape> must be regular_polygon or rectangle, not '") + kind + "'");
    }
    if (auto v = number(node, "rotation", false)) s.rotation_deg = *v;
    if (auto v = number(node, "wall_thickness", false)) s.wall_thickness = *v;
    if (auto v = number(node, "wall_height", false)) s.wall_height = *v;
    has_shape_metadata_ = true;
  }

  void read_loop_functions(pugi::xml_node root, Arena& arena) {
    const auto lf = root.child("loop_functions");
    if (!lf) {
      warning(root, "no <loop_functions>: no floor patches, spawn areas or demonstrations");
      return;
    }
    MissionSettings& m = arena.mission;
    m.loop_functions_library = lf.attribute("library").value();
    m.loop_functions_label = lf.attribute("label").value();
    if (const auto params = lf.child("params")) {
      if (auto v = integer(params, "number_robots", false)) {
        if (*v < 1 || *v > 1000) error(params, "number_robots must be 1 to 1000, not " + std::to_string(*v));
        else robots_from_params_ = static_cast<int>(*v);
      }
      if (auto v = number(params, "dist_radius", false); v && *v != 1.2)
        warning(params, "dist_radius " + format_number(*v) + " is ignored: without spawn areas robots start within 1.2 m");
    }
    if (const auto mission = lf.child("mission")) {
      if (const char* name = attr_text(mission, "name", false)) m.name = name;
      if (const char* later = attr_text(mission, "obstacles_after_placement", false)) {
        if (std::string_view(later) == "true") m.obstacles_after_placement = true;
        else if (std::string_view(later) != "false")
          error(mission, std::string("attribute 'obstacles_after_placement' of <mission> must be true or false, not '") + later + "'");
      }
      if (const char* placement = attr_text(mission, "placement", false)) {
        if (const auto named = placement_named(placement)) m.placement = *named;
        else error(mission, std::string("attribute 'placement' of <mission> must be uniform or reference-grid, not '") + placement + "'");
      }
      if (const char* hold = attr_text(mission, "demonstrations_hold", false)) {
        if (const auto named = demonstration_hold_named(hold)) m.demonstrations_hold = *named;
        else error(mission, std::string("attribute 'demonstrations_hold' of <mission> must be throughout or at-the-end, not '") + hold + "'");
      }
      if (const char* objective = attr_text(mission, "objective", false)) m.objective = objective;
      if (auto v = integer(mission, "next_id", false); v && *v > 0 && *v < (1LL << 31)) arena.next_id = static_cast<ElementId>(*v);
    } else {
      m.name = m.loop_functions_label.empty() ? "imported" : m.loop_functions_label;
      m.objective = objective_in_label(m.loop_functions_label);
    }
    if (const auto shape = lf.child("arena_shape")) read_shape_metadata(shape, arena);
    read_area_children(lf, arena);
  }

  // "chocolate_aac_loop_functions" names the AAC objective: a word of the label that is a
  // catalogue name, in any case.
  static std::string objective_in_label(const std::string& label) {
    std::string word;
    for (std::size_t i = 0; i <= label.size(); ++i) {
      if (i < label.size() && label[i] != '_' && label[i] != '-') {
        word += static_cast<char>(std::tolower(static_cast<unsigned char>(label[i])));
        continue;
      }
      for (const auto& info : missions::objective_catalog()) {
        std::string name(info.name);
        for (auto& c : name) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        if (name == word) return std::string(info.name);
      }
      word.clear();
    }
    return {};
  }

  static std::string read_fsm_config(pugi::xml_node root) {
    for (auto controller : root.child("controllers").children()) {
      if (const auto a = controller.child("params").attribute("fsm-config")) return a.value();
    }
    return {};
  }

  void read_light(pugi::xml_node node, Arena& arena) {
    const auto position = numbers(node, "position", 3, true);
    const auto intensity = number(node, "intensity", false);
    if (!position) return;
    Light light;
    light.id = id_after(node.attribute("id").value(), "light_");
    light.position = {(*position)[0], (*position)[1]};
    light.height = (*position)[2];
    light.intensity = intensity.value_or(1.0);
    arena.lights.push_back(light);
  }

  std::optional<BoxEntity> read_box(pugi::xml_node node) {
    const auto size = numbers(node, "size", 3, true);
    const auto body = node.child("body");
    if (!body) {
      error(node, "<box> needs a <body> child with its position");
      return std::nullopt;
    }
    const auto position = numbers(body, "position", 3, true);
    const auto orientation = numbers(body, "orientation", 1, false);
    if (!size || !position) return std::nullopt;
    if (std::string_view(node.attribute("movable").value()) == "true")
      warning(node, "a movable box becomes a fixed obstacle (the studio's obstacles do not move)");
    BoxEntity box;
    box.size_x = (*size)[0];
    box.size_y = (*size)[1];
    box.size_z = (*size)[2];
    box.center = {(*position)[0], (*position)[1]};
    box.yaw_deg = orientation ? (*orientation)[0] : 0;
    return box;
  }

  void read_arena(pugi::xml_node root, Arena& arena) {
    const auto node = root.child("arena");
    std::vector<BoxEntity> boxes;
    std::vector<ElementId> box_ids;
    int epucks = 0;
    if (!node) warning(root, "no <arena>: no walls, obstacles or lights");
    for (auto child : node.children()) {
      const std::string tag = child.name();
      if (tag == "light") {
        read_light(child, arena);
      } else if (tag == "box") {
        if (auto box = read_box(child)) {
          boxes.push_back(*box);
          box_ids.push_back(id_after(child.attribute("id").value(), "obstacle_"));
        }
      } else if (tag == "e-puck") {
        ++epucks;
      } else if (tag == "distribute") {
        const auto entity = child.child("entity");
        if (entity.child("e-puck")) {
          if (auto q = integer(entity, "quantity", true); q && *q > 0) epucks += static_cast<int>(std::min<long long>(*q, 100000));
        } else if (entity.child("box")) {
          warning(child, "boxes placed by <distribute> are random in ARGoS and are not imported");
        }
      }
    }
    classify_boxes(node, boxes, box_ids, arena);
    if (robots_from_params_ > 0) arena.mission.robots = robots_from_params_;
    else if (epucks > 0) arena.mission.robots = std::min(epucks, 1000);
    else warning(root, "the file declares no e-pucks and no number_robots: 20 robots are assumed");
  }

  void classify_boxes(pugi::xml_node arena_node, const std::vector<BoxEntity>& boxes, const std::vector<ElementId>& ids, Arena& arena) {
    std::vector<bool> is_wall;
    if (has_shape_metadata_) {
      is_wall = match_walls(boxes, arena.shape);
    } else if (auto detection = detect_walls(boxes)) {
      arena.shape = detection->shape;
      is_wall = detection->is_wall;
    } else {
      is_wall.assign(boxes.size(), false);
      if (arena_node) warning(arena_node, "no ring of boxes forms the arena's outer walls: the standard dodecagon is assumed");
    }
    for (std::size_t i = 0; i < boxes.size(); ++i) {
      if (is_wall[i]) continue;
      const BoxSegment seg = as_segment(boxes[i]);
      Obstacle o;
      o.id = ids[i];
      o.center = boxes[i].center;
      o.length = seg.length;
      o.thickness = seg.thickness;
      o.height = boxes[i].size_z;
      o.orientation_deg = seg.direction_deg;
      arena.obstacles.push_back(o);
    }
  }

  std::string_view text_;
  Problems problems_;
  bool has_shape_metadata_ = false;
  int robots_from_params_ = 0;
};

}  // namespace

std::optional<FlowRegion> parse_argos_region(std::string_view text) {
  const auto colon = text.find(':');
  if (colon == std::string_view::npos) return std::nullopt;
  const std::string_view kind = text.substr(0, colon), value = text.substr(colon + 1);
  FlowRegion r;
  if (kind == "color") {
    const auto color = parse_floor_color(value);
    if (!color) return std::nullopt;
    r.kind = FlowRegion::Kind::Color;
    r.color = *color;
    return r;
  }
  if (kind != "patch" && kind != "spawn") return std::nullopt;
  const auto id = parse_integer(value);
  if (!id || *id <= 0 || *id >= (1LL << 31)) return std::nullopt;
  r.kind = kind == "patch" ? FlowRegion::Kind::Patch : FlowRegion::Kind::Spawn;
  r.element = static_cast<ElementId>(*id);
  return r;
}

ArgosReadResult read_arena_argos(std::string_view text) { return ArgosReader(text).read(); }

}  // namespace sms
