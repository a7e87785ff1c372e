#include "studio/render/scene/reward_drawing.hpp"

#include "core/design/demo_cho_features.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "core/design/demo_cho_features.hpp"
#include "core/formats/number_text.hpp"
#include "studio/render/palette.hpp"
#include "studio/render/scene/arena_drawing.hpp"
#include "studio/render/text_fit.hpp"

namespace sms::render {

namespace {

constexpr float kPanelWidth = 190;  // the colour bar and the weights, right of the arena

// Blue (negative) through white (0) to red (positive), for v in -1 .. 1.
ImU32 diverging(double v) {
  const double t = std::clamp(std::abs(v), 0.0, 1.0);
  const auto mix = [t](int from, int to) { return static_cast<int>(std::lround(from + (to - from) * t)); };
  return v >= 0 ? palette::rgb(mix(247, 178), mix(247, 24), mix(247, 43), 215) : palette::rgb(mix(247, 33), mix(247, 102), mix(247, 172), 215);
}

std::string number_text(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%+.3g", v);
  return text;
}

void draw_cells(ImDrawList& draw, const design::RewardMap& map, const ViewTransform& view) {
  const double half = map.cell / 2;
  for (int row = 0; row < map.rows; ++row)
    for (int column = 0; column < map.columns; ++column) {
      const double h = map.at(column, row);
      if (std::isnan(h)) continue;
      const Vec2 c = map.centre(column, row);
      const ImVec2 a = view.to_screen(c + Vec2(-half, half)), b = view.to_screen(c + Vec2(half, -half));
      draw.AddRectFilled(a, b, diverging(map.largest > 0 ? h / map.largest : 0));
    }
}

void draw_colour_bar(Canvas& canvas, const design::RewardMap& map, float left, float top, float bottom) {
  ImDrawList& draw = canvas.draw;
  const float width = 22;
  const int steps = 64;
  for (int k = 0; k < steps; ++k) {
    const float y0 = top + (bottom - top) * static_cast<float>(k) / steps, y1 = top + (bottom - top) * static_cast<float>(k + 1) / steps;
    draw.AddRectFilled(ImVec2(left, y0), ImVec2(left + width, y1), diverging(1 - 2 * (k + 0.5) / steps));
  }
  draw.AddRect(ImVec2(left, top), ImVec2(left + width, bottom), palette::kAxis);
  const float x = left + width + 6;
  const auto label = [&](float y, const std::string& text) {
    draw.AddText(canvas.fonts.small, canvas.fonts.small->FontSize, ImVec2(x, y - canvas.fonts.small->FontSize / 2), palette::kText, text.c_str());
  };
  if (map.largest > 0) {
    label(top, number_text(map.largest));
    label((top + bottom) / 2, "0");
    label(bottom, number_text(-map.largest));
  } else {
    label((top + bottom) / 2, "0 (w = 0)");
  }
  draw.AddText(canvas.fonts.small, canvas.fonts.small->FontSize, ImVec2(left, bottom + 6), palette::kTextMuted, "reward change, one more robot");
}

void draw_weight_groups(Canvas& canvas, const std::vector<design::WeightGroup>& groups, float left, float top) {
  ImDrawList& draw = canvas.draw;
  draw.AddText(canvas.fonts.body, canvas.fonts.body->FontSize, ImVec2(left, top), palette::kText, "weights per group");
  float y = top + canvas.fonts.body->FontSize + 4;
  for (const design::WeightGroup& g : groups) {
    // A long label (a flow's two regions) wraps; its weight always shows.
    for (const std::string& line : wrap_text(canvas.fonts.small, g.label + ": " + number_text(g.sum), kPanelWidth - 8, 3)) {
      draw.AddText(canvas.fonts.small, canvas.fonts.small->FontSize, ImVec2(left, y), palette::kText, line.c_str());
      y += canvas.fonts.small->FontSize + 1;
    }
    y += 2;
  }
}

}  // namespace

void draw_reward_overlay(ImDrawList& draw, const Fonts& fonts, const Arena& arena, const RewardPicture& picture, const ViewTransform& view) {
  draw_cells(draw, picture.map, view);
  for (const FloorPatch& p : arena.patches) outline_area(draw, p.area, view, palette::kAxis, 2.0f);
  for (const Obstacle& o : arena.obstacles) outline_area(draw, Quad{o.center, o.length, o.thickness, o.orientation_deg}, view, palette::kObstacle, 3.0f);
  draw_robots(draw, fonts, picture.robots, view, false, palette::kRobot);
}

void draw_reward_picture(Canvas& canvas, const Arena& arena, const RewardPicture& picture) {
  ImDrawList& draw = canvas.draw;
  draw.AddRectFilled(ImVec2(0, 0), ImVec2(canvas.width, canvas.height), palette::kBackground);
  const float arena_width = std::max(80.0f, canvas.width - kPanelWidth);
  const ViewTransform view = arena_picture_view(arena, arena_width, canvas.height, canvas.fonts, !picture.caption.empty());
  draw_arena(draw, arena, view);
  draw_reward_overlay(draw, canvas.fonts, arena, picture, view);
  draw_flows(draw, canvas.fonts, arena, picture.flows, view);
  if (!picture.caption.empty())
    draw.AddText(canvas.fonts.title, canvas.fonts.title->FontSize, ImVec2(10, 6), palette::kText,
                 fit_text(canvas.fonts.title, picture.caption, canvas.width - 20).c_str());
  const float top = canvas.fonts.title->FontSize + 24;
  const float bar_bottom = top + std::min(260.0f, canvas.height * 0.45f);
  // Flows alone have no map, so no colour bar: the weights are on the arrows and in the list.
  const bool map = !picture.map.values.empty();
  if (map) draw_colour_bar(canvas, picture.map, arena_width + 8, top, bar_bottom);
  draw_weight_groups(canvas, picture.groups, arena_width + 8, map ? bar_bottom + canvas.fonts.small->FontSize + 20 : top);
  draw_scale_bar(draw, canvas.fonts, view, ImVec2(12, canvas.height - 12), arena_width * 0.25f);
}

RewardPicture reward_picture(const Arena& arena, design::FeatureKind kind, const std::vector<design::DemoChoEvent>& events,
                             std::size_t iteration, int demo, const std::string& who, double cell) {
  if (demo < 1 || static_cast<std::size_t>(demo) > arena.demonstrations.size())
    throw std::invalid_argument("the arena has " + std::to_string(arena.demonstrations.size()) + " demonstration(s); there is no demonstration " +
                                std::to_string(demo));
  const design::MaxMargin margin = design::margin_after(arena, kind, events, iteration);
  RewardPicture picture;
  // The map is that of the shown demonstration's moment (the first moment's for a flow-only one).
  const std::vector<design::PositionBlock> blocks = design::position_blocks(arena);
  std::size_t block = 0;
  for (std::size_t b = 0; b < blocks.size(); ++b)
    for (const std::size_t i : blocks[b].demonstrations)
      if (i == static_cast<std::size_t>(demo - 1)) block = b;
  if (!blocks.empty()) picture.map = design::reward_map(arena, kind, margin.w, cell, block);
  picture.groups = design::weight_groups(arena, kind, margin.w);
  const design::FlowFeatures flows(arena);
  for (std::size_t k = 0; k < flows.routes().size(); ++k) {
    const Eigen::Index at = margin.w.size() - flows.size() + static_cast<Eigen::Index>(k);
    picture.flows.push_back({Flow{flows.routes()[k].from, flows.routes()[k].to, std::nullopt}, "weight " + format_rounded(margin.w[at], 3)});
  }
  picture.robots = arena.demonstrations[static_cast<std::size_t>(demo - 1)].robots;
  const std::string moment = blocks.size() > 1 && blocks[block].moment ? ", " + design::block_label(blocks[block]) : "";
  picture.caption = who + " reward after iteration " + std::to_string(iteration) + moment + " (t = " + format_rounded(margin.t, 3) +
                    (margin.t == 0 ? ", the demonstrations matched: w = 0" : "") + ")";
  return picture;
}

}  // namespace sms::render
