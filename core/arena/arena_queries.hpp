#pragma once
// Geometric questions about an arena that the simulator, the features and validation ask.
#include "core/arena/arena.hpp"
#include "core/geometry/circle.hpp"
#include "core/geometry/oriented_rect.hpp"
#include "core/geometry/segment.hpp"

namespace sms {

Circle to_circle(const Disk& disk);
OrientedRect to_rect(const Quad& quad);
OrientedRect footprint(const Obstacle& obstacle);

bool contains(const Area& area, const Vec2& p);
// Distance from p to the nearest point of the area (0 inside).
double distance(const Area& area, const Vec2& p);
Vec2 closest_point(const Area& area, const Vec2& p);
Vec2 center(const Area& area);
double area_of(const Area& area);

// Floor colour at p: the last patch containing p, grey where there is none.
FloorColor floor_color_at(const Arena& arena, const Vec2& p);
// Whether a ground sensor can ever read this colour on the floor: black or white where a patch
// of it has an area; grey always (it is the floor between patches). It may say yes for a patch
// that others cover, never no for a colour that shows.
bool floor_may_show(const Arena& arena, FloorColor color);

// True when p lies on the floor inside the walls' inner faces.
bool inside_arena(const Arena& arena, const Vec2& p);
// True when a disc of the given radius centred at p fits inside the walls.
bool disc_inside_arena(const Arena& arena, const Vec2& p, double radius);

// True when the segment crosses an obstacle or a wall.
bool blocked_by_obstacle_or_wall(const Arena& arena, const Segment& s);

}  // namespace sms
