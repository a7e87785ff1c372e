#pragma once
// Demonstrated flows as geometry (docs/design.md, "Flows"): the areas of a region, the routes
// a run counts trips on, and the normalisation that turns trips into a feature in [0, 1].
#include <optional>
#include <string>
#include <vector>

#include "core/arena/arena.hpp"
#include "core/geometry/segment.hpp"

namespace sms {

// The areas a region covers: one element's, or every patch of its colour (none when it names
// nothing in the arena).
std::vector<Area> region_areas(const Arena& arena, const FlowRegion& region);
// "patch 2", "spawn area 1", "the black patches": the region as the element lists name it.
std::string describe_region(const Arena& arena, const FlowRegion& region);
// The region a builder's click at p names: the top-most spawn area there, else the top-most
// patch (or, with by_colour, every patch of its colour); none on the bare floor.
std::optional<FlowRegion> region_at(const Arena& arena, const Vec2& p, bool by_colour);
// Where a flow is drawn: from each area of its first region to the nearest area of its second,
// across the gap between them (centre to centre where they touch), in the first region's order.
std::vector<Segment> flow_segments(const Arena& arena, const Flow& flow);
// Whether a robot whose centre is at p is in the region.
bool in_region(const std::vector<Area>& areas, const Vec2& p);

// A flow's two regions: what a run counts trips on, whatever rate is asked of it.
struct FlowRoute {
  FlowRegion from, to;
  bool operator==(const FlowRoute&) const = default;
};
// The routes of the arena's demonstrations, each once, in the order they first appear.
std::vector<FlowRoute> demonstrated_routes(const Arena& arena);

// The shortest distance between two regions' areas (0 where they touch or overlap).
double region_distance(const Arena& arena, const FlowRegion& a, const FlowRegion& b);

// The most trips one robot can make on a route: back and forth at the e-puck's top speed,
// length_s * v_max / (2 d), with d at least the e-puck's diameter (regions that touch still
// need a robot to cross from one to the other).
double max_trips_per_robot(double distance, double length_s);
// The same as a rate, trips per robot per minute (independent of the run's length).
double max_rate_per_minute(double distance);
// A run's trips on a route as a feature: trips / (robots x max_trips_per_robot), at most 1.
double flow_feature(double trips, int robots, double distance, double length_s);
// A demonstrated flow's feature: its rate as a share of the top rate, or 1 for "as often as
// they can".
double demonstrated_flow_feature(const std::optional<double>& rate_per_minute, double distance);

}  // namespace sms
