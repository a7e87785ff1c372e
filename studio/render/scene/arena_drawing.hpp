#pragma once
// The arena as the builder shows it, to scale: floor, patches in their colours, hatched spawn
// areas, obstacles, lights, the wall ring; e-pucks as discs with a heading mark; a metre bar.
// Pure drawing into an ImDrawList: the off-screen renderer and the desktop window share it.
#include <string>
#include <vector>

#include "core/arena/arena.hpp"
#include "studio/render/canvas.hpp"
#include "studio/render/scene/flow_drawing.hpp"
#include "studio/render/scene/view_transform.hpp"

namespace sms::render {

// The world box that shows the arena, its lights and its elements, with a small margin.
struct WorldBox {
  double half_x = 1, half_y = 1;
};
WorldBox world_box(const Arena& arena);

void draw_arena(ImDrawList& draw, const Arena& arena, const ViewTransform& view);
void outline_area(ImDrawList& draw, const Area& area, const ViewTransform& view, ImU32 colour, float thickness);
void draw_robots(ImDrawList& draw, const Fonts& fonts, const std::vector<RobotPose>& robots, const ViewTransform& view,
                 bool with_ids, ImU32 colour);
void draw_trajectories(ImDrawList& draw, const std::vector<std::vector<Vec2>>& paths, const ViewTransform& view);
// A bar of a round length (0.1, 0.2, 0.5, 1, 2 m ...) no longer than max_pixels, at `left_bottom`.
void draw_scale_bar(ImDrawList& draw, const Fonts& fonts, const ViewTransform& view, ImVec2 left_bottom, float max_pixels);

// One picture: the arena fitted to the canvas under a caption, robots and paths on it.
struct ArenaPicture {
  std::string caption;
  std::vector<RobotPose> robots;
  std::vector<std::vector<Vec2>> trajectories;
  std::vector<FlowArrow> flows;
  bool robot_ids = true;
};
void draw_arena_picture(Canvas& canvas, const Arena& arena, const ArenaPicture& picture);
// Where draw_arena_picture puts the arena on a canvas of this size.
ViewTransform arena_picture_view(const Arena& arena, float width, float height, const Fonts& fonts, bool with_caption);

}  // namespace sms::render
