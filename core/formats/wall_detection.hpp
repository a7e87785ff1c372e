#pragma once
// Which boxes of an .argos file are the arena's outer walls, and what shape they make.
#include <optional>
#include <vector>

#include "core/arena/arena_shape.hpp"

namespace sms {

struct BoxEntity {
  Vec2 center{0, 0};
  double size_x = 0, size_y = 0, size_z = 0;
  double yaw_deg = 0;
};

// The box's long axis as a segment footprint: length, thickness and direction of the length.
struct BoxSegment {
  double length = 0;
  double thickness = 0;
  double direction_deg = 0;
};
BoxSegment as_segment(const BoxEntity& box);

struct WallDetection {
  ArenaShape shape;
  std::vector<bool> is_wall;  // one flag per input box
};

// Finds a ring of boxes forming a regular polygon or a rectangle around the origin (the
// outermost one when there are several). Empty when the boxes form no such ring.
std::optional<WallDetection> detect_walls(const std::vector<BoxEntity>& boxes);

// Flags the boxes that coincide (within 2 mm) with a wall of the known shape.
std::vector<bool> match_walls(const std::vector<BoxEntity>& boxes, const ArenaShape& shape);

}  // namespace sms
