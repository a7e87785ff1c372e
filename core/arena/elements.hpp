#pragma once
// The builder's palette (thesis chapter 4): floor patches, spawn areas, obstacles, lights and
// e-pucks. Plain data; lengths in metres, orientations in degrees as the user edits them.
#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include "core/arena/floor_color.hpp"
#include "core/geometry/vec2.hpp"

namespace sms {

// Stable identity of an element, unique within one arena and never reused by it, so an
// editor can address "patch 3" across edits.
using ElementId = std::uint32_t;

struct Disk {
  Vec2 center{0, 0};
  double diameter = 0.6;
  bool operator==(const Disk&) const = default;
};

struct Quad {
  Vec2 center{0, 0};
  double width = 0.5;   // full extent along the local x axis
  double height = 0.3;  // full extent along the local y axis
  double orientation_deg = 0;
  bool operator==(const Quad&) const = default;
};

using Area = std::variant<Disk, Quad>;

struct FloorPatch {
  ElementId id = 0;
  Area area;
  FloorColor color = FloorColor::Black;
  bool operator==(const FloorPatch&) const = default;
};

struct SpawnArea {
  ElementId id = 0;
  Area area;
  bool operator==(const SpawnArea&) const = default;
};

// A wall segment inside the arena. orientation_deg is the direction of its length, from +x.
struct Obstacle {
  ElementId id = 0;
  Vec2 center{0, 0};
  double length = 0.3;
  double orientation_deg = 0;
  double thickness = 0.01;
  double height = 0.08;
  bool operator==(const Obstacle&) const = default;
};

struct Light {
  ElementId id = 0;
  Vec2 position{0, 0};
  double height = 0.4;
  double intensity = 1.0;
  bool operator==(const Light&) const = default;
};

struct RobotPose {
  Vec2 position{0, 0};
  double heading_deg = 0;
  bool operator==(const RobotPose&) const = default;
};

// The final robot positions the user wants the swarm to reach.
struct Demonstration {
  ElementId id = 0;
  std::string name;
  std::vector<RobotPose> robots;
  bool operator==(const Demonstration&) const = default;
};

}  // namespace sms
