// The desktop builder (builder_ui.hpp): the palette, the canvas, the element menu, Demo,
// Build, undo and redo. Its Design panel is builder_design_panel.cpp.
#include "studio/desktop/builder_ui.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "core/arena/arena_queries.hpp"
#include "core/arena/flows.hpp"
#include "core/arena/moments.hpp"
#include "core/formats/number_text.hpp"
#include "studio/render/scene/flow_drawing.hpp"
#include "studio/render/text_fit.hpp"
#include "core/arena/validation.hpp"
#include "studio/render/palette.hpp"
#include "studio/render/scene/arena_drawing.hpp"

namespace sms::desktop {

namespace {

constexpr float kPaletteWidth = 130, kPanelWidth = 340;
constexpr ImGuiWindowFlags kFixed = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse;

struct ShapeChoice {
  const char* name;
  ArenaShape shape;
};

std::vector<ShapeChoice> shape_choices() {
  const auto polygon = [](int sides, double side) {
    ArenaShape s = standard_dodecagon();
    s.sides = sides;
    s.side_length = side;
    return s;
  };
  ArenaShape square = standard_dodecagon(), rectangle = standard_dodecagon();
  square.kind = rectangle.kind = ShapeKind::Rectangle;
  square.width = square.height = 2.4;
  rectangle.width = 3.0;
  rectangle.height = 2.0;
  return {{"dodecagon", standard_dodecagon()}, {"decagon", polygon(10, 0.8)}, {"octagon", polygon(8, 1.0)},
          {"hexagon", polygon(6, 1.3)},        {"square", square},             {"rectangle", rectangle}};
}

double snapped(double v) { return std::round(v / 0.01) * 0.01; }

bool input_metres(const char* label, double& value, double low, double high) {
  float v = static_cast<float>(value);
  if (!ImGui::InputFloat(label, &v, 0.01f, 0.1f, "%.3f", ImGuiInputTextFlags_EnterReturnsTrue)) return false;
  value = std::clamp(static_cast<double>(v), low, high);
  return true;
}

// A flow's rate field: empty for as often as they can, else trips per robot per minute. False,
// with `message` saying why, for text that is no positive number (`rate` is then unchanged).
bool read_rate(const std::string& text, std::optional<double>& rate, std::string& message) {
  if (text.empty()) {
    rate.reset();
    return true;
  }
  const auto value = parse_number(text);
  if (!value || *value <= 0) {
    message = "the rate must be trips per robot per minute (a positive number), or empty for as often as they can, not '" + text + "'";
    return false;
  }
  rate = value;
  return true;
}

}  // namespace

const char* tool_name(Tool tool) {
  switch (tool) {
    case Tool::Select: return "Select";
    case Tool::Disk: return "Disk";
    case Tool::Quad: return "Quad";
    case Tool::SpawnDisk: return "SpawnDisk";
    case Tool::SpawnQuad: return "SpawnQuad";
    case Tool::Obstacle: return "Obstacle";
    case Tool::Light: return "Light";
    case Tool::Epuck: return "E-puck";
    case Tool::Flow: return "Flow";
  }
  return "?";
}

BuilderUi::BuilderUi(Arena arena) : arena_(std::move(arena)) {}

void BuilderUi::frame(const render::Fonts& fonts, ImVec2 display) {
  fonts_ = &fonts;
  ImGui::SetNextWindowPos(ImVec2(0, 0));
  ImGui::SetNextWindowSize(ImVec2(kPaletteWidth, display.y));
  ImGui::Begin("Palette", nullptr, kFixed);
  palette();
  ImGui::End();

  ImGui::SetNextWindowPos(ImVec2(kPaletteWidth, 0));
  ImGui::SetNextWindowSize(ImVec2(display.x - kPaletteWidth - kPanelWidth, display.y));
  ImGui::Begin("Arena", nullptr, kFixed | ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse);
  canvas();
  ImGui::End();

  ImGui::SetNextWindowPos(ImVec2(display.x - kPanelWidth, 0));
  ImGui::SetNextWindowSize(ImVec2(kPanelWidth, display.y));
  ImGui::Begin("Builder", nullptr, kFixed);
  side_panel();
  ImGui::End();
  keyboard();
}

void BuilderUi::palette() {
  for (Tool t : {Tool::Select, Tool::Disk, Tool::Quad, Tool::SpawnDisk, Tool::SpawnQuad, Tool::Obstacle, Tool::Light, Tool::Epuck, Tool::Flow}) {
    const bool active = tool_ == t;
    if (active) ImGui::PushStyleColor(ImGuiCol_Button, ImGui::GetStyleColorVec4(ImGuiCol_ButtonActive));
    if (ImGui::Button(tool_name(t), ImVec2(-1, 0))) {
      tool_ = t;
      flow_start_.reset();
    }
    if (active) ImGui::PopStyleColor();
  }
  ImGui::Separator();
  if (ImGui::Button("Undo", ImVec2(-1, 0))) undo();
  if (ImGui::Button("Redo", ImVec2(-1, 0))) redo();
}

Vec2 BuilderUi::world(ImVec2 s) const {
  return {(s.x - view_.origin.x) / view_.pixels_per_metre, (view_.origin.y - s.y) / view_.pixels_per_metre};
}

void BuilderUi::canvas() {
  const ImVec2 min = ImGui::GetCursorScreenPos();
  const ImVec2 size = ImGui::GetContentRegionAvail();
  const ImVec2 max(min.x + size.x, min.y + size.y - 24);
  const render::WorldBox box = render::world_box(arena_);
  view_ = render::ViewTransform::fit(box.half_x, box.half_y, min, max);
  ImDrawList& draw = *ImGui::GetWindowDrawList();
  draw.AddRectFilled(min, max, render::palette::kBackground);
  render::draw_arena(draw, arena_, view_);
  reward_overlay(draw);
  if (selection_) {
    const auto outline = [&](const Vec2& c, double r) { draw.AddCircle(view_.to_screen(c), std::max(8.0f, view_.length(r)), render::palette::series(0), 48, 3.0f); };
    for (const FloorPatch& p : arena_.patches) if (selection_->kind == Selection::Kind::Patch && p.id == selection_->id) outline(center(p.area), std::sqrt(area_of(p.area)) / 1.6);
    for (const SpawnArea& s : arena_.spawns) if (selection_->kind == Selection::Kind::Spawn && s.id == selection_->id) outline(center(s.area), std::sqrt(area_of(s.area)) / 1.6);
    for (const Obstacle& o : arena_.obstacles) if (selection_->kind == Selection::Kind::Obstacle && o.id == selection_->id) outline(o.center, o.length / 2);
    for (const Light& l : arena_.lights) if (selection_->kind == Selection::Kind::Light && l.id == selection_->id) outline(l.position, 0.07);
    if (selection_->kind == Selection::Kind::Pending && selection_->id < pending_.size()) outline(pending_[selection_->id].position, 0.05);
  }
  // The previewed demonstration: its robots hollow, its flows as arrows.
  std::vector<render::FlowArrow> shown_flows;
  for (const Demonstration& d : arena_.demonstrations) {
    if (!shown_ || d.id != *shown_) continue;
    for (const RobotPose& r : d.robots) draw.AddCircle(view_.to_screen(r.position), std::max(3.0f, view_.length(0.035)), render::palette::kRobot, 24, 2.0f);
    for (const Flow& f : d.flows) shown_flows.push_back({f, render::flow_rate_text(f)});
  }
  if (fonts_) render::draw_flows(draw, *fonts_, arena_, shown_flows, view_);
  // Hand-placed e-pucks waiting for "Demo", in the robots' colour.
  for (const RobotPose& r : pending_) {
    const ImVec2 c = view_.to_screen(r.position);
    const float radius = std::max(3.0f, view_.length(0.035));
    draw.AddCircleFilled(c, radius, render::palette::kRobot, 24);
    const double a = degrees_to_radians(r.heading_deg);
    draw.AddLine(c, ImVec2(c.x + radius * static_cast<float>(std::cos(a)), c.y - radius * static_cast<float>(std::sin(a))), render::palette::kRobotRim, 2.0f);
  }
  // Flows drawn and not saved yet, labelled with their rate; the Flow tool's first region outlined.
  std::vector<render::FlowArrow> arrows;
  for (const Flow& f : pending_flows_) arrows.push_back({f, render::flow_rate_text(f)});
  if (selection_ && selection_->kind == Selection::Kind::PendingFlow && selection_->id < pending_flows_.size())
    for (const Segment& s : flow_segments(arena_, pending_flows_[selection_->id]))
      draw.AddLine(view_.to_screen(s.a), view_.to_screen(s.b), render::palette::series(0), 9.0f);
  if (fonts_) render::draw_flows(draw, *fonts_, arena_, arrows, view_);
  if (flow_start_)
    for (const Area& a : region_areas(arena_, *flow_start_))
      draw.AddCircle(view_.to_screen(center(a)), std::max(8.0f, view_.length(std::sqrt(area_of(a)) / 1.6)), render::palette::series(1), 48, 3.0f);
  ImGui::InvisibleButton("canvas", ImVec2(size.x, size.y - 24));
  const Vec2 mouse = world(ImGui::GetIO().MousePos);
  if (ImGui::IsItemActivated()) {
    if (tool_ == Tool::Select) {
      select_at(mouse);
      drag_start_ = arena_;
      dragging_ = selection_.has_value();
    } else {
      place(mouse);
    }
  }
  if (dragging_ && ImGui::IsItemActive() && ImGui::IsMouseDragging(ImGuiMouseButton_Left, 2.0f)) {
    const Vec2 to(snapped(mouse.x()), snapped(mouse.y()));
    const Selection s = *selection_;
    for (FloorPatch& p : arena_.patches) if (s.kind == Selection::Kind::Patch && p.id == s.id) std::visit([&](auto& a) { a.center = to; }, p.area);
    for (SpawnArea& p : arena_.spawns) if (s.kind == Selection::Kind::Spawn && p.id == s.id) std::visit([&](auto& a) { a.center = to; }, p.area);
    for (Obstacle& o : arena_.obstacles) if (s.kind == Selection::Kind::Obstacle && o.id == s.id) o.center = to;
    for (Light& l : arena_.lights) if (s.kind == Selection::Kind::Light && l.id == s.id) l.position = to;
    if (s.kind == Selection::Kind::Pending && s.id < pending_.size()) pending_[s.id].position = to;
  }
  if (dragging_ && ImGui::IsItemDeactivated()) {
    dragging_ = false;
    if (drag_start_ && !(*drag_start_ == arena_)) {
      const Arena moved = arena_;
      arena_ = *drag_start_;
      change([&](Arena& a) { a = moved; }, "moved");
    }
    drag_start_.reset();
  }
  char where[64] = "x -, y -";
  if (ImGui::IsMousePosValid()) std::snprintf(where, sizeof where, "x %.3f m, y %.3f m", mouse.x(), mouse.y());
  ImGui::Text("%s   tool %s   %s", where, tool_name(tool_), message_.c_str());
}

void BuilderUi::change(const std::function<void(Arena&)>& edit, const std::string& what) {
  Arena next = arena_;
  edit(next);
  const Problems problems = validate(next);
  const auto error = std::find_if(problems.begin(), problems.end(), [](const Problem& p) { return p.severity == Severity::Error; });
  if (error != problems.end()) {
    message_ = "refused: " + error->path + ": " + error->message;
    return;
  }
  undo_.push_back(arena_);
  redo_.clear();
  arena_ = std::move(next);
  message_ = what;
}

void BuilderUi::place(const Vec2& raw) {
  const Vec2 at(snapped(raw.x()), snapped(raw.y()));
  switch (tool_) {
    case Tool::Disk: change([&](Arena& a) { selection_ = Selection{Selection::Kind::Patch, add_patch(a, {0, Disk{at, 0.3}, FloorColor::Black})}; }, "disk placed"); break;
    case Tool::Quad: change([&](Arena& a) { selection_ = Selection{Selection::Kind::Patch, add_patch(a, {0, Quad{at, 0.4, 0.3, 0}, FloorColor::Black})}; }, "quad placed"); break;
    case Tool::SpawnDisk: change([&](Arena& a) { selection_ = Selection{Selection::Kind::Spawn, add_spawn(a, {0, Disk{at, 0.5}})}; }, "spawn disk placed"); break;
    case Tool::SpawnQuad: change([&](Arena& a) { selection_ = Selection{Selection::Kind::Spawn, add_spawn(a, {0, Quad{at, 0.5, 0.3, 0}})}; }, "spawn quad placed"); break;
    case Tool::Obstacle: change([&](Arena& a) { selection_ = Selection{Selection::Kind::Obstacle, add_obstacle(a, {0, at, 0.3, 0, 0.01, 0.08})}; }, "obstacle placed"); break;
    case Tool::Light: change([&](Arena& a) { selection_ = Selection{Selection::Kind::Light, add_light(a, {0, at, 0.4, 1.0})}; }, "light placed"); break;
    case Tool::Epuck:
      pending_.push_back({at, 0});
      selection_ = Selection{Selection::Kind::Pending, static_cast<ElementId>(pending_.size() - 1)};
      message_ = std::to_string(pending_.size()) + " e-puck(s) placed: press Demo to save them";
      break;
    case Tool::Flow: draw_flow(raw); break;
    case Tool::Select: select_at(at); break;
  }
}

// The Flow tool: the first click names where the robots come from, the second where they go.
void BuilderUi::draw_flow(const Vec2& at) {
  const std::optional<FlowRegion> region = region_at(arena_, at, flow_by_colour_);
  if (!region) {
    message_ = "a flow goes from a patch or spawn area to another: click on one";
    return;
  }
  if (!flow_start_) {
    flow_start_ = region;
    message_ = "flow from " + describe_region(arena_, *region) + ": click where the robots should go";
    return;
  }
  const FlowRegion from = *flow_start_;
  flow_start_.reset();
  if (from == *region) {
    message_ = "a flow needs two regions: this one starts and ends at " + describe_region(arena_, from);
    return;
  }
  Flow flow{from, *region, std::nullopt};
  if (!read_rate(flow_rate_, flow.rate_per_minute, message_)) return;
  pending_flows_.push_back(flow);
  message_ = "flow " + describe_region(arena_, from) + " to " + describe_region(arena_, *region) + " drawn: press Demo to save it";
}

bool BuilderUi::set_pending_flow_rate(std::size_t index, const std::string& text) {
  return index < pending_flows_.size() && read_rate(text, pending_flows_[index].rate_per_minute, message_);
}

void BuilderUi::preview_sequence() {
  sequence_.clear();
  for (const Moment& m : demonstrated_moments(arena_))
    for (std::size_t k = 0; k < arena_.demonstrations.size(); ++k)
      if (arena_.demonstrations[k].moment == m && !arena_.demonstrations[k].robots.empty()) {
        sequence_.push_back(k);
        break;
      }
  sequence_step_ = 0;
  sequence_since_ = ImGui::GetCurrentContext() ? ImGui::GetTime() : 0;
  if (sequence_.empty()) {
    sequence_text_.clear();
    message_ = "no demonstration has a moment: type one in its 'when' field";
    return;
  }
  const Demonstration& d = arena_.demonstrations[sequence_.front()];
  shown_ = d.id;
  sequence_text_ = "1/" + std::to_string(sequence_.size()) + ": " + describe_moment(*d.moment) + ", " + d.name;
}

void BuilderUi::next_sequence_step() {
  if (sequence_.empty()) return;
  if (++sequence_step_ >= sequence_.size() || sequence_[sequence_step_] >= arena_.demonstrations.size()) {
    sequence_.clear();
    sequence_text_.clear();
    shown_.reset();
    return;
  }
  sequence_since_ = ImGui::GetCurrentContext() ? ImGui::GetTime() : 0;
  const Demonstration& d = arena_.demonstrations[sequence_[sequence_step_]];
  shown_ = d.id;
  sequence_text_ = std::to_string(sequence_step_ + 1) + "/" + std::to_string(sequence_.size()) + ": " + describe_moment(*d.moment) + ", " + d.name;
}

void BuilderUi::remove_pending_flow(std::size_t index) {
  if (index < pending_flows_.size()) pending_flows_.erase(pending_flows_.begin() + static_cast<std::ptrdiff_t>(index));
}

void BuilderUi::select_at(const Vec2& at) {
  const double slack = 6.0 / view_.pixels_per_metre;
  selection_.reset();
  for (std::size_t k = 0; k < pending_.size(); ++k)
    if ((pending_[k].position - at).norm() <= 0.035 + slack) selection_ = Selection{Selection::Kind::Pending, static_cast<ElementId>(k)};
  if (selection_) return;
  for (std::size_t k = 0; k < pending_flows_.size(); ++k)
    for (const Segment& s : flow_segments(arena_, pending_flows_[k]))
      if (distance(s, at) <= 0.02 + slack) selection_ = Selection{Selection::Kind::PendingFlow, static_cast<ElementId>(k)};
  if (selection_) return;
  for (const Light& l : arena_.lights) if ((l.position - at).norm() <= 0.06 + slack) selection_ = Selection{Selection::Kind::Light, l.id};
  if (selection_) return;
  for (const Obstacle& o : arena_.obstacles) if (distance(footprint(o), at) <= slack) selection_ = Selection{Selection::Kind::Obstacle, o.id};
  if (selection_) return;
  for (const SpawnArea& s : arena_.spawns) if (contains(s.area, at)) selection_ = Selection{Selection::Kind::Spawn, s.id};
  if (selection_) return;
  for (auto it = arena_.patches.rbegin(); it != arena_.patches.rend() && !selection_; ++it)
    if (contains(it->area, at)) selection_ = Selection{Selection::Kind::Patch, it->id};
}

void BuilderUi::remove_selection() {
  if (!selection_) return;
  const Selection s = *selection_;
  selection_.reset();
  if (s.kind == Selection::Kind::Pending) {
    if (s.id < pending_.size()) pending_.erase(pending_.begin() + s.id);
    return;
  }
  if (s.kind == Selection::Kind::PendingFlow) {
    remove_pending_flow(s.id);
    return;
  }
  change([&](Arena& a) {
    std::erase_if(a.patches, [&](const FloorPatch& p) { return s.kind == Selection::Kind::Patch && p.id == s.id; });
    std::erase_if(a.spawns, [&](const SpawnArea& p) { return s.kind == Selection::Kind::Spawn && p.id == s.id; });
    std::erase_if(a.obstacles, [&](const Obstacle& o) { return s.kind == Selection::Kind::Obstacle && o.id == s.id; });
    std::erase_if(a.lights, [&](const Light& l) { return s.kind == Selection::Kind::Light && l.id == s.id; });
  }, "deleted");
}

namespace {

// The demonstrations' indices in time order: those without a moment first, then by moment.
std::vector<std::size_t> demonstration_order(const Arena& arena) {
  std::vector<std::size_t> order(arena.demonstrations.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return arena.demonstrations[a].moment < arena.demonstrations[b].moment; });
  return order;
}

}  // namespace

void BuilderUi::save_demonstration() {
  if (pending_.empty() && pending_flows_.empty()) {
    message_ = "place e-pucks first (E-puck tool) or draw a flow (Flow tool), then press Demo";
    return;
  }
  const MomentText when = parse_moment_text(demo_moment_);
  if (!when.error.empty()) {
    message_ = when.error;
    return;
  }
  const std::string name = demo_name_[0] ? demo_name_ : "demonstration " + std::to_string(arena_.demonstrations.size() + 1);
  const auto robots = pending_;
  const auto flows = pending_flows_;
  const std::size_t before = arena_.demonstrations.size();
  change([&](Arena& a) { add_demonstration(a, {0, name, robots, flows, when.moment}); }, "saved '" + name + "'");
  if (arena_.demonstrations.size() > before) {
    pending_.clear();
    pending_flows_.clear();
    demo_name_[0] = 0;
    selection_.reset();
  }
}

void BuilderUi::build() {
  if (!file_name_[0]) {
    message_ = "type a file name first";
    return;
  }
  if (on_build) on_build(file_name_, arena_);
  message_ = std::string("built ") + file_name_ + ".argos";
}

void BuilderUi::save() {
  if (!file_name_[0]) {
    message_ = "type a file name first";
    return;
  }
  if (on_save) on_save(file_name_, arena_);
  message_ = std::string("saved ") + file_name_ + ".json";
}

void BuilderUi::set_file_name(const std::string& name) { std::snprintf(file_name_, sizeof file_name_, "%s", name.c_str()); }
void BuilderUi::set_demonstration_name(const std::string& name) { std::snprintf(demo_name_, sizeof demo_name_, "%s", name.c_str()); }

void BuilderUi::set_demonstration_moment(const std::string& text) { std::snprintf(demo_moment_, sizeof demo_moment_, "%s", text.c_str()); }

bool BuilderUi::set_moment_of(ElementId demonstration, const std::string& text) {
  const MomentText when = parse_moment_text(text);
  if (!when.error.empty()) {
    message_ = when.error;
    return false;
  }
  const Arena before = arena_;
  change([&](Arena& a) {
    for (Demonstration& d : a.demonstrations)
      if (d.id == demonstration) d.moment = when.moment;
  }, when.moment ? "moment " + describe_moment(*when.moment) : std::string("no moment: as the mission says"));
  return !(arena_ == before);
}

void BuilderUi::undo() {
  if (undo_.empty()) return;
  redo_.push_back(arena_);
  arena_ = undo_.back();
  undo_.pop_back();
  selection_.reset();
  message_ = "undone";
}

void BuilderUi::redo() {
  if (redo_.empty()) return;
  undo_.push_back(arena_);
  arena_ = redo_.back();
  redo_.pop_back();
  selection_.reset();
  message_ = "redone";
}

void BuilderUi::side_panel() {
  ImGui::TextUnformatted("File name");
  ImGui::SetNextItemWidth(-90);
  ImGui::InputText("##file", file_name_, sizeof file_name_);
  ImGui::SameLine();
  if (ImGui::Button("Build", ImVec2(-1, 0))) build();
  if (ImGui::Button("Save JSON", ImVec2(-1, 0))) save();
  ImGui::Separator();
  arena_settings();
  ImGui::Separator();
  element_menu();
  ImGui::Separator();
  demonstrations();
  ImGui::Separator();
  design_panel();
}

void BuilderUi::arena_settings() {
  const auto choices = shape_choices();
  std::string current = "custom";
  for (const auto& c : choices) if (c.shape == arena_.shape) current = c.name;
  if (ImGui::BeginCombo("shape", current.c_str())) {
    for (const auto& c : choices)
      if (ImGui::Selectable(c.name, current == c.name)) change([&](Arena& a) { a.shape = c.shape; }, std::string("shape ") + c.name);
    ImGui::EndCombo();
  }
  ImGui::Text("%s: %d robots, %.0f s", arena_.mission.name.c_str(), arena_.mission.robots, arena_.mission.length_s);
  // What the demonstrations show: where the swarm should be throughout the run, or at its end
  // (Demonstration-Cho's default features follow it).
  int hold = arena_.mission.demonstrations_hold == DemonstrationHold::AtTheEnd ? 1 : 0;
  ImGui::TextUnformatted("Demonstrations hold");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(-1);
  if (ImGui::Combo("##demonstrations hold", &hold, "throughout the run\0at the end\0")) {
    const DemonstrationHold chosen = hold == 1 ? DemonstrationHold::AtTheEnd : DemonstrationHold::Throughout;
    change([chosen](Arena& a) { a.mission.demonstrations_hold = chosen; },
           "demonstrations hold " + std::string(demonstration_hold_name(chosen)));
  }
}

void BuilderUi::element_menu() {
  if (!selection_) {
    ImGui::TextWrapped("Click an element to edit it; pick a tool to place one.");
    return;
  }
  const Selection s = *selection_;
  const auto area_fields = [&](Area& area, bool& changed) {
    if (Disk* d = std::get_if<Disk>(&area)) changed |= input_metres("diameter", d->diameter, 0.01, 10);
    if (Quad* q = std::get_if<Quad>(&area)) {
      changed |= input_metres("width", q->width, 0.01, 10);
      changed |= input_metres("height", q->height, 0.01, 10);
      changed |= input_metres("orientation", q->orientation_deg, -360, 360);
    }
  };
  Arena edited = arena_;
  bool changed = false;
  for (FloorPatch& p : edited.patches) {
    if (s.kind != Selection::Kind::Patch || p.id != s.id) continue;
    ImGui::Text("patch %u", p.id);
    int colour = static_cast<int>(p.color);
    if (ImGui::Combo("colour", &colour, "black\0white\0gray\0")) p.color = static_cast<FloorColor>(colour), changed = true;
    area_fields(p.area, changed);
  }
  for (SpawnArea& a : edited.spawns) {
    if (s.kind != Selection::Kind::Spawn || a.id != s.id) continue;
    ImGui::Text("spawn area %u", a.id);
    area_fields(a.area, changed);
  }
  for (Obstacle& o : edited.obstacles) {
    if (s.kind != Selection::Kind::Obstacle || o.id != s.id) continue;
    ImGui::Text("obstacle %u", o.id);
    changed |= input_metres("length", o.length, 0.01, 10);
    changed |= input_metres("orientation", o.orientation_deg, -360, 360);
  }
  for (Light& l : edited.lights) {
    if (s.kind != Selection::Kind::Light || l.id != s.id) continue;
    ImGui::Text("light %u", l.id);
    changed |= input_metres("intensity", l.intensity, 0, 1000);
    changed |= input_metres("height", l.height, 0, 10);
  }
  if (s.kind == Selection::Kind::Pending && s.id < pending_.size()) {
    ImGui::Text("e-puck %u (press Demo to save)", s.id + 1);
    input_metres("heading", pending_[s.id].heading_deg, -360, 360);
  }
  if (s.kind == Selection::Kind::PendingFlow && s.id < pending_flows_.size()) {
    const Flow& f = pending_flows_[s.id];
    ImGui::TextWrapped("flow %u (press Demo to save): %s -> %s", s.id + 1, describe_region(arena_, f.from).c_str(), describe_region(arena_, f.to).c_str());
    char rate[16];
    std::snprintf(rate, sizeof rate, "%s", f.rate_per_minute ? format_number(*f.rate_per_minute).c_str() : "");
    ImGui::SetNextItemWidth(90);
    if (ImGui::InputTextWithHint("rate (trips a robot a minute)", "as often", rate, sizeof rate, ImGuiInputTextFlags_EnterReturnsTrue))
      set_pending_flow_rate(s.id, rate);
  }
  if (changed) change([&](Arena& a) { a = edited; }, "changed");
  if (ImGui::Button("Delete")) remove_selection();
}

void BuilderUi::demonstrations() {
  ImGui::Text("%zu e-puck(s) placed", pending_.size());
  ImGui::SetNextItemWidth(-150);
  ImGui::InputText("##demo", demo_name_, sizeof demo_name_);
  ImGui::SameLine();
  ImGui::SetNextItemWidth(75);
  ImGui::InputTextWithHint("##demo moment", "when (s)", demo_moment_, sizeof demo_moment_);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("When the configuration should hold: 60, or a window 0 - 60; empty: as the mission says");
  ImGui::SameLine();
  if (ImGui::Button("Demo", ImVec2(-1, 0))) save_demonstration();
  flow_tool_panel();
  std::optional<ElementId> doomed;
  std::optional<std::pair<ElementId, std::string>> moment_typed;
  // In time order (demonstration_order): those without a moment, then the sequence.
  for (const std::size_t k : demonstration_order(arena_)) {
    const Demonstration& d = arena_.demonstrations[k];
    ImGui::PushID(static_cast<int>(d.id));
    char when[32];
    std::snprintf(when, sizeof when, "%s", d.moment ? moment_field_text(*d.moment).c_str() : "");
    ImGui::SetNextItemWidth(70);
    if (ImGui::InputTextWithHint("##moment", "when", when, sizeof when, ImGuiInputTextFlags_EnterReturnsTrue)) moment_typed.emplace(d.id, when);
    ImGui::SameLine();
    // A flow demonstration (the browser's Flow tool, or a file) says how many flows it holds.
    const std::string counts = d.flows.empty() ? std::to_string(d.robots.size())
                                               : std::to_string(d.robots.size()) + ", " + std::to_string(d.flows.size()) + (d.flows.size() == 1 ? " flow" : " flows");
    const float room = ImGui::GetContentRegionMax().x - 118 - ImGui::GetCursorPosX();
    ImGui::TextUnformatted(render::fit_text(ImGui::GetFont(), std::to_string(k + 1) + ". " + d.name + " (" + counts + ")", room).c_str());
    ImGui::SameLine(ImGui::GetContentRegionMax().x - 112);
    if (ImGui::SmallButton(shown_ == d.id ? "Hide" : "Show")) shown_ = shown_ == d.id ? std::nullopt : std::optional<ElementId>(d.id);
    ImGui::SameLine(ImGui::GetContentRegionMax().x - 60);
    if (ImGui::SmallButton("Delete")) doomed = d.id;
    ImGui::PopID();
  }
  if (demonstrated_moments(arena_).size() >= 2) {
    if (ImGui::SmallButton(sequence_.empty() ? "Preview sequence" : "Stop")) {
      if (sequence_.empty()) preview_sequence();
      else sequence_.clear(), sequence_text_.clear(), shown_.reset();
    }
    ImGui::SameLine();
    ImGui::TextUnformatted(sequence_text_.c_str());
    if (!sequence_.empty() && ImGui::GetTime() - sequence_since_ > 1.5) next_sequence_step();
  }
  if (moment_typed) set_moment_of(moment_typed->first, moment_typed->second);
  if (doomed) change([&](Arena& a) { std::erase_if(a.demonstrations, [&](const Demonstration& d) { return d.id == *doomed; }); }, "demonstration deleted");
}

// The Flow tool's rate and by-colour setting, and the flows drawn and not saved yet.
void BuilderUi::flow_tool_panel() {
  ImGui::SetNextItemWidth(90);
  ImGui::InputTextWithHint("flow rate (trips a robot a minute)", "as often", flow_rate_, sizeof flow_rate_);
  ImGui::Checkbox("a patch stands for every patch of its colour", &flow_by_colour_);
  std::optional<std::size_t> dropped;
  for (std::size_t k = 0; k < pending_flows_.size(); ++k) {
    ImGui::PushID(static_cast<int>(k) + 100000);
    const Flow& f = pending_flows_[k];
    ImGui::Text("flow %zu: %s -> %s, %s", k + 1, describe_region(arena_, f.from).c_str(), describe_region(arena_, f.to).c_str(), render::flow_rate_text(f).c_str());
    ImGui::SameLine(ImGui::GetContentRegionMax().x - 60);
    if (ImGui::SmallButton("Delete")) dropped = k;
    ImGui::PopID();
  }
  if (dropped) remove_pending_flow(*dropped);
}

void BuilderUi::keyboard() {
  const ImGuiIO& io = ImGui::GetIO();
  if (io.WantTextInput) return;
  if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Delete))) remove_selection();
  if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) {
    tool_ = Tool::Select;
    selection_.reset();
    flow_start_.reset();
  }
  if (io.KeyCtrl && ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Z))) {
    if (io.KeyShift) redo();
    else undo();
  }
}

}  // namespace sms::desktop
