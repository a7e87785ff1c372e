#pragma once
#include <optional>

#include "core/geometry/circle.hpp"
#include "core/geometry/oriented_rect.hpp"
#include "core/geometry/vec2.hpp"

namespace sms {

struct Segment {
  Vec2 a{0, 0};
  Vec2 b{0, 0};
};

double distance(const Segment& s, const Vec2& p);

// True when the two closed segments share at least one point.
bool intersects(const Segment& s, const Segment& t);

// True when the segment touches the (filled) rectangle: crosses it or lies inside it.
bool intersects(const Segment& s, const OrientedRect& r);

// The part of a segment inside a shape, as fractions along it (0 at a, 1 at b).
struct SegmentSpan {
  double enter = 0;
  double leave = 0;
};

// Where the segment runs inside the filled rectangle; empty when they do not meet.
std::optional<SegmentSpan> clip(const Segment& s, const OrientedRect& r);

// Fraction along s of the first point inside the filled disc; 0 when a is inside.
std::optional<double> first_hit(const Segment& s, const Circle& c);

// Fraction along s (0 at a, 1 at b) of the first point where s enters the filled rectangle;
// 0 when a is inside. Empty when they do not meet. Used by ray casts.
std::optional<double> first_hit(const Segment& s, const OrientedRect& r);

}  // namespace sms
