#include "studio/render/scene/arena_drawing.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include "core/arena/arena_queries.hpp"
#include "core/arena/epuck.hpp"
#include "studio/render/palette.hpp"
#include "studio/render/text_fit.hpp"

namespace sms::render {

namespace {

ImU32 floor_colour(FloorColor c) {
  switch (c) {
    case FloorColor::Black: return palette::kFloorBlack;
    case FloorColor::White: return palette::kFloorWhite;
    case FloorColor::Gray: return palette::kFloorGray;
  }
  return palette::kFloorGray;
}

int circle_segments(float radius_pixels) { return std::clamp(static_cast<int>(radius_pixels * 0.8f), 16, 128); }

std::array<ImVec2, 4> screen_corners(const OrientedRect& r, const ViewTransform& view) {
  const auto c = corners(r);
  return {view.to_screen(c[0]), view.to_screen(c[1]), view.to_screen(c[2]), view.to_screen(c[3])};
}

void fill_rect(ImDrawList& draw, const OrientedRect& r, const ViewTransform& view, ImU32 colour) {
  const auto c = screen_corners(r, view);
  draw.AddConvexPolyFilled(c.data(), 4, colour);
}

std::vector<Vec2> area_outline(const Area& area, int disc_segments) {
  std::vector<Vec2> out;
  if (const Disk* d = std::get_if<Disk>(&area)) {
    for (int k = 0; k < disc_segments; ++k) out.push_back(d->center + d->diameter / 2 * unit_vector(2 * kPi * k / disc_segments));
  } else {
    const auto c = corners(to_rect(std::get<Quad>(area)));
    out.assign(c.begin(), c.end());
    if (cross(out[1] - out[0], out[2] - out[1]) < 0) std::reverse(out.begin(), out.end());
  }
  return out;
}

// Sutherland-Hodgman: the part of a convex polygon inside the convex floor (both
// counter-clockwise), so a patch larger than the arena is painted only on its floor.
std::vector<Vec2> clipped_to(const std::vector<Vec2>& polygon, const ConvexPolygon& floor) {
  std::vector<Vec2> out = polygon;
  const auto& f = floor.vertices;
  for (std::size_t e = 0; e < f.size() && !out.empty(); ++e) {
    const Vec2 a = f[e], b = f[(e + 1) % f.size()];
    const auto inside = [&](const Vec2& p) { return cross(b - a, p - a) >= 0; };
    std::vector<Vec2> kept;
    for (std::size_t i = 0; i < out.size(); ++i) {
      const Vec2 p = out[i], q = out[(i + 1) % out.size()];
      if (inside(p)) kept.push_back(p);
      if (inside(p) != inside(q)) {
        const double t = cross(b - a, a - p) / cross(b - a, q - p);
        kept.push_back(p + t * (q - p));
      }
    }
    out = std::move(kept);
  }
  return out;
}

void fill_polygon(ImDrawList& draw, const std::vector<Vec2>& polygon, const ViewTransform& view, ImU32 colour) {
  if (polygon.size() < 3) return;
  std::vector<ImVec2> points;
  for (const Vec2& v : polygon) points.push_back(view.to_screen(v));
  draw.AddConvexPolyFilled(points.data(), static_cast<int>(points.size()), colour);
}

void fill_area(ImDrawList& draw, const Area& area, const ViewTransform& view, ImU32 colour) {
  if (const Disk* d = std::get_if<Disk>(&area)) {
    const float r = view.length(d->diameter / 2);
    draw.AddCircleFilled(view.to_screen(d->center), r, colour, circle_segments(r));
  } else {
    fill_rect(draw, to_rect(std::get<Quad>(area)), view, colour);
  }
}

// Diagonal hatching, clipped to the area: chords of a disc, or segments clipped to the
// rectangle in its own frame.
void hatch_area(ImDrawList& draw, const Area& area, const ViewTransform& view, ImU32 colour) {
  const double spacing = 9.0 / view.pixels_per_metre;  // about 9 px apart at any scale
  const Vec2 along = Vec2(1, 1).normalized(), across = Vec2(1, -1).normalized();
  if (const Disk* d = std::get_if<Disk>(&area)) {
    const double r = d->diameter / 2;
    for (double c = -r + spacing / 2; c < r; c += spacing) {
      const double half = std::sqrt(std::max(0.0, r * r - c * c));
      const Vec2 mid = d->center + c * across;
      draw.AddLine(view.to_screen(mid - half * along), view.to_screen(mid + half * along), colour, 1.0f);
    }
    return;
  }
  const OrientedRect rect = to_rect(std::get<Quad>(area));
  const double hw = rect.width / 2, hh = rect.height / 2;
  const double reach = hw + hh;
  for (double c = -reach + spacing / 2; c < reach; c += spacing) {
    // The local line {t * along + c * across}; clip t to the rectangle (Liang-Barsky).
    double t0 = -reach - 1, t1 = reach + 1;
    const Vec2 base = c * across;
    const std::array<std::pair<double, double>, 4> bounds = {std::pair{along.x(), hw - base.x()}, std::pair{-along.x(), hw + base.x()},
                                                             std::pair{along.y(), hh - base.y()}, std::pair{-along.y(), hh + base.y()}};
    for (const auto& [p, q] : bounds) {
      if (p > 0) t1 = std::min(t1, q / p);
      if (p < 0) t0 = std::max(t0, q / p);
    }
    if (t1 <= t0) continue;
    const auto world = [&](double t) { return Vec2(rect.center + rotated(base + t * along, rect.angle)); };
    draw.AddLine(view.to_screen(world(t0)), view.to_screen(world(t1)), colour, 1.0f);
  }
}

void draw_light(ImDrawList& draw, const Light& light, const ViewTransform& view) {
  const ImVec2 c = view.to_screen(light.position);
  const float r = std::max(6.0f, view.length(0.05));
  for (int k = 0; k < 8; ++k) {
    const float a = static_cast<float>(k) * 3.14159265f / 4;
    draw.AddLine(ImVec2(c.x + 1.3f * r * std::cos(a), c.y + 1.3f * r * std::sin(a)), ImVec2(c.x + 1.9f * r * std::cos(a), c.y + 1.9f * r * std::sin(a)),
                 palette::kLightRim, 2.0f);
  }
  draw.AddCircleFilled(c, r, palette::kLight, 32);
  draw.AddCircle(c, r, palette::kLightRim, 32, 2.0f);
}

double round_length(double at_most) {
  double best = 0.01;
  for (double decade = 0.01; decade <= 1000; decade *= 10)
    for (double m : {1.0, 2.0, 5.0})
      if (m * decade <= at_most) best = m * decade;
  return best;
}

std::string metres_text(double metres) {
  char text[32];
  if (metres < 1) std::snprintf(text, sizeof text, "%g cm", metres * 100);
  else std::snprintf(text, sizeof text, "%g m", metres);
  return text;
}

}  // namespace

void outline_area(ImDrawList& draw, const Area& area, const ViewTransform& view, ImU32 colour, float thickness) {
  if (const Disk* d = std::get_if<Disk>(&area)) {
    const float r = view.length(d->diameter / 2);
    draw.AddCircle(view.to_screen(d->center), r, colour, circle_segments(r), thickness);
  } else {
    const auto c = screen_corners(to_rect(std::get<Quad>(area)), view);
    draw.AddPolyline(c.data(), 4, colour, ImDrawFlags_Closed, thickness);
  }
}

WorldBox world_box(const Arena& arena) {
  double half = outer_radius(arena.shape);
  if (!std::isfinite(half) || half <= 0) half = 1;
  double hx = half, hy = half;
  const auto include = [&](const Vec2& p, double r) {
    if (!std::isfinite(p.x()) || !std::isfinite(p.y())) return;
    hx = std::max(hx, std::abs(p.x()) + r);
    hy = std::max(hy, std::abs(p.y()) + r);
  };
  // Patches and spawns show only on the floor and obstacles stand on it: the walls and the
  // lights (often outside them) are what must fit.
  for (const Light& l : arena.lights) include(l.position, 0.12);
  const double margin = 0.04 * std::max(hx, hy);
  return {hx + margin, hy + margin};
}

void draw_arena(ImDrawList& draw, const Arena& arena, const ViewTransform& view) {
  // The floor inside the walls, then the patches in order (later ones on top), spawn areas,
  // obstacles, the walls and the lights.
  const ConvexPolygon floor = inner_floor(arena.shape);
  std::vector<ImVec2> points;
  for (const Vec2& v : floor.vertices) points.push_back(view.to_screen(v));
  if (points.size() >= 3) draw.AddConvexPolyFilled(points.data(), static_cast<int>(points.size()), palette::kFloorGray);
  for (const FloorPatch& p : arena.patches) {
    const int segments = circle_segments(view.length(std::sqrt(std::max(0.0, area_of(p.area)))));
    fill_polygon(draw, clipped_to(area_outline(p.area, segments), floor), view, floor_colour(p.color));
  }
  for (const SpawnArea& s : arena.spawns) {
    fill_area(draw, s.area, view, palette::kSpawnFill);
    hatch_area(draw, s.area, view, palette::kSpawnLine);
    outline_area(draw, s.area, view, palette::kSpawnLine, 2.0f);
  }
  for (const Obstacle& o : arena.obstacles) {
    OrientedRect r = footprint(o);
    r.height = std::max(r.height, 3.0 / view.pixels_per_metre);  // 1-cm walls: at least 3 px
    fill_rect(draw, r, view, palette::kObstacle);
  }
  for (const Wall& w : walls(arena.shape)) {
    OrientedRect thick = w.footprint;
    // Walls are 1 cm thick: at least 3 px so the ring reads at any size.
    thick.width = std::max(thick.width, 3.0 / view.pixels_per_metre);
    fill_rect(draw, thick, view, palette::kWall);
  }
  for (const Light& l : arena.lights) draw_light(draw, l, view);
}

void draw_robots(ImDrawList& draw, const Fonts& fonts, const std::vector<RobotPose>& robots, const ViewTransform& view, bool with_ids,
                 ImU32 colour) {
  const float r = std::max(3.0f, view.length(epuck::kRadius));
  for (std::size_t k = 0; k < robots.size(); ++k) {
    const RobotPose& robot = robots[k];
    const ImVec2 c = view.to_screen(robot.position);
    draw.AddCircleFilled(c, r, colour, circle_segments(r));
    draw.AddCircle(c, r, palette::kRobotRim, circle_segments(r), 1.5f);
    const double a = degrees_to_radians(robot.heading_deg);
    draw.AddLine(c, ImVec2(c.x + r * static_cast<float>(std::cos(a)), c.y - r * static_cast<float>(std::sin(a))), palette::kRobotRim, 2.0f);
    if (with_ids && r >= 5) {
      const std::string id = std::to_string(k + 1);
      const ImVec2 size = fonts.small->CalcTextSizeA(fonts.small->FontSize, 1e9f, 0, id.c_str());
      draw.AddText(fonts.small, fonts.small->FontSize, ImVec2(c.x - size.x / 2, c.y - r - size.y - 1), palette::kText, id.c_str());
    }
  }
}

void draw_trajectories(ImDrawList& draw, const std::vector<std::vector<Vec2>>& paths, const ViewTransform& view) {
  for (std::size_t k = 0; k < paths.size(); ++k) {
    std::vector<ImVec2> points;
    for (const Vec2& p : paths[k]) points.push_back(view.to_screen(p));
    // Colours cycle so that neighbouring paths can be told apart; a little transparent.
    const ImU32 colour = (palette::series(k) & 0x00ffffffu) | (200u << 24);
    if (points.size() >= 2) draw.AddPolyline(points.data(), static_cast<int>(points.size()), colour, ImDrawFlags_None, 1.5f);
  }
}

void draw_scale_bar(ImDrawList& draw, const Fonts& fonts, const ViewTransform& view, ImVec2 left_bottom, float max_pixels) {
  const double metres = round_length(max_pixels / view.pixels_per_metre);
  const float length = view.length(metres);
  const float y = left_bottom.y;
  draw.AddRectFilled(ImVec2(left_bottom.x, y - 6), ImVec2(left_bottom.x + length, y), palette::kText);
  draw.AddLine(ImVec2(left_bottom.x, y - 10), ImVec2(left_bottom.x, y), palette::kText, 2.0f);
  draw.AddLine(ImVec2(left_bottom.x + length, y - 10), ImVec2(left_bottom.x + length, y), palette::kText, 2.0f);
  const std::string label = metres_text(metres);
  draw.AddText(fonts.body, fonts.body->FontSize, ImVec2(left_bottom.x + length + 8, y - fonts.body->FontSize + 2), palette::kText, label.c_str());
}

ViewTransform arena_picture_view(const Arena& arena, float width, float height, const Fonts& fonts, bool with_caption) {
  const float top = with_caption ? fonts.title->FontSize + 14 : 8.0f;
  const float bottom = height - 34;
  const WorldBox box = world_box(arena);
  return ViewTransform::fit(box.half_x, box.half_y, ImVec2(8, top), ImVec2(width - 8, std::max(top + 8, bottom)));
}

void draw_arena_picture(Canvas& canvas, const Arena& arena, const ArenaPicture& picture) {
  ImDrawList& draw = canvas.draw;
  draw.AddRectFilled(ImVec2(0, 0), ImVec2(canvas.width, canvas.height), palette::kBackground);
  const ViewTransform view = arena_picture_view(arena, canvas.width, canvas.height, canvas.fonts, !picture.caption.empty());
  draw_arena(draw, arena, view);
  draw_trajectories(draw, picture.trajectories, view);
  draw_flows(draw, canvas.fonts, arena, picture.flows, view);
  draw_robots(draw, canvas.fonts, picture.robots, view, picture.robot_ids, palette::kRobot);
  if (!picture.caption.empty())
    draw.AddText(canvas.fonts.title, canvas.fonts.title->FontSize, ImVec2(10, 6), palette::kText,
                 fit_text(canvas.fonts.title, picture.caption, canvas.width - 20).c_str());
  draw_scale_bar(draw, canvas.fonts, view, ImVec2(12, canvas.height - 12), canvas.width * 0.25f);
}

}  // namespace sms::render
