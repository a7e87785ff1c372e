#pragma once
// The builder's palette (thesis chapter 4): floor patches, spawn areas, obstacles, lights and
// e-pucks. Plain data; lengths in metres, orientations in degrees as the user edits them.
#include <cstdint>
#include <optional>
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

// Where a demonstrated flow starts or ends: one patch, one spawn area, or every patch of one
// colour (Foraging's two black sources are one region).
struct FlowRegion {
  enum class Kind { Patch, Spawn, Color };
  Kind kind = Kind::Patch;
  ElementId element = 0;                 // Patch, Spawn: the element's id
  FloorColor color = FloorColor::Black;  // Color
  // The same region: the same element, or the same colour (what the other field holds is no part of it).
  bool operator==(const FlowRegion& o) const { return kind == o.kind && (kind == Kind::Color ? color == o.color : element == o.element); }
};

// Robots should travel from one region to another: a trip is a robot that was in `from` and
// then enters `to`. `rate_per_minute` is trips per robot per minute; none: as often as they can.
struct Flow {
  FlowRegion from, to;
  std::optional<double> rate_per_minute;
  bool operator==(const Flow&) const = default;
};

// When a demonstration's configuration should hold: at one moment of the run (from_s == to_s)
// or over a window, in seconds from the start.
struct Moment {
  double from_s = 0, to_s = 0;
  bool is_instant() const { return from_s == to_s; }
  bool operator==(const Moment&) const = default;
  auto operator<=>(const Moment&) const = default;
};

// What the user wants the swarm to do: be where its robots are placed, and make its flows.
// Either may be absent (a flow-only demonstration places no robot), not both. With a moment,
// the robots' configuration is asked for then; without, as the mission's demonstrations_hold
// says. Flows count their trips over the whole run either way.
struct Demonstration {
  ElementId id = 0;
  std::string name;
  std::vector<RobotPose> robots;
  std::vector<Flow> flows;
  std::optional<Moment> moment;
  bool operator==(const Demonstration&) const = default;
};

}  // namespace sms
