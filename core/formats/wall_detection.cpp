#include "core/formats/wall_detection.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace sms {

namespace {

constexpr double kRadiusTolerance = 0.01;   // m, between walls of one ring
constexpr double kLengthTolerance = 0.005;  // m, between walls of one ring
constexpr double kAngleTolerance = degrees_to_radians(1.5);

double wrap_pi(double a) { return std::remainder(a, 2 * kPi); }

// True when the box's length runs perpendicular to the direction from the origin to it.
bool tangential(const BoxEntity& box) {
  const double radial = std::atan2(box.center.y(), box.center.x());
  const double along = degrees_to_radians(as_segment(box).direction_deg);
  return std::abs(std::cos(along - radial)) < std::sin(kAngleTolerance);
}

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  return values[values.size() / 2];
}

std::optional<WallDetection> try_polygon(const std::vector<BoxEntity>& boxes, const std::vector<std::size_t>& ring) {
  const int n = static_cast<int>(ring.size());
  if (n < 3) return std::nullopt;
  std::vector<double> angles, lengths, radii, thicknesses, heights;
  for (std::size_t i : ring) {
    angles.push_back(std::atan2(boxes[i].center.y(), boxes[i].center.x()));
    const BoxSegment seg = as_segment(boxes[i]);
    lengths.push_back(seg.length);
    thicknesses.push_back(seg.thickness);
    heights.push_back(boxes[i].size_z);
    radii.push_back(boxes[i].center.norm());
  }
  // Circular mean of n * angle gives the ring's rotation; every wall must sit on that lattice.
  double sx = 0, sy = 0;
  for (double a : angles) {
    sx += std::cos(n * a);
    sy += std::sin(n * a);
  }
  const double rotation = std::atan2(sy, sx) / n;
  std::vector<int> slots;
  for (double a : angles) {
    const double k = wrap_pi(a - rotation) / (2 * kPi / n);
    const double nearest = std::round(k);
    if (std::abs(k - nearest) * 2 * kPi / n > kAngleTolerance) return std::nullopt;
    slots.push_back((static_cast<int>(nearest) % n + n) % n);
  }
  std::sort(slots.begin(), slots.end());
  if (std::adjacent_find(slots.begin(), slots.end()) != slots.end()) return std::nullopt;
  const double apothem = median(radii);
  const double side = median(lengths);
  if (std::abs(side - 2 * apothem * std::tan(kPi / n)) > 0.03 * side + 0.01) return std::nullopt;

  WallDetection detection;
  detection.shape.kind = ShapeKind::RegularPolygon;
  detection.shape.sides = n;
  detection.shape.side_length = side;
  detection.shape.rotation_deg = std::round(radians_to_degrees(rotation) * 100) / 100;
  if (detection.shape.rotation_deg == 0) detection.shape.rotation_deg = 0;  // no "-0"
  detection.shape.wall_thickness = median(thicknesses);
  detection.shape.wall_height = median(heights);
  detection.is_wall.assign(boxes.size(), false);
  for (std::size_t i : ring) detection.is_wall[i] = true;
  return detection;
}

std::optional<WallDetection> try_rectangle(const std::vector<BoxEntity>& boxes, const std::vector<std::size_t>& candidates) {
  // Two opposite pairs at distances a and b whose lengths span the other pair's distance.
  for (std::size_t i : candidates) {
    for (std::size_t j : candidates) {
      if (j <= i) continue;
      const Vec2 ci = boxes[i].center, cj = boxes[j].center;
      if ((ci + cj).norm() > kRadiusTolerance) continue;
      for (std::size_t k : candidates) {
        if (k == i || k == j) continue;
        for (std::size_t l : candidates) {
          if (l <= k || l == i || l == j) continue;
          const Vec2 ck = boxes[k].center, cl = boxes[l].center;
          if ((ck + cl).norm() > kRadiusTolerance) continue;
          if (std::abs(ci.normalized().dot(ck.normalized())) > std::sin(kAngleTolerance)) continue;
          const double a = (ci.norm() + cj.norm()) / 2, b = (ck.norm() + cl.norm()) / 2;
          const double li = as_segment(boxes[i]).length, lk = as_segment(boxes[k]).length;
          if (std::abs(li - as_segment(boxes[j]).length) > kLengthTolerance ||
              std::abs(lk - as_segment(boxes[l]).length) > kLengthTolerance)
            continue;
          if (std::abs(li - 2 * b) > 0.05 * li + 0.02 || std::abs(lk - 2 * a) > 0.05 * lk + 0.02) continue;
          WallDetection detection;
          detection.shape.kind = ShapeKind::Rectangle;
          detection.shape.width = 2 * a;
          detection.shape.height = 2 * b;
          double rotation = radians_to_degrees(std::atan2(ci.y(), ci.x()));
          rotation = std::remainder(rotation, 180.0);
          detection.shape.rotation_deg = std::round(rotation * 100) / 100;
          if (detection.shape.rotation_deg == 0) detection.shape.rotation_deg = 0;
          detection.shape.wall_thickness = as_segment(boxes[i]).thickness;
          detection.shape.wall_height = boxes[i].size_z;
          detection.is_wall.assign(boxes.size(), false);
          for (std::size_t w : {i, j, k, l}) detection.is_wall[w] = true;
          return detection;
        }
      }
    }
  }
  return std::nullopt;
}

}  // namespace

BoxSegment as_segment(const BoxEntity& box) {
  if (box.size_x >= box.size_y) return {box.size_x, box.size_y, box.yaw_deg};
  return {box.size_y, box.size_x, box.yaw_deg + 90};
}

std::optional<WallDetection> detect_walls(const std::vector<BoxEntity>& boxes) {
  std::vector<std::size_t> candidates;
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    if (boxes[i].center.norm() > 0.05 && tangential(boxes[i])) candidates.push_back(i);
  }
  // Rings: boxes at the same distance with the same length, tried from the outside in.
  std::sort(candidates.begin(), candidates.end(),
            [&](std::size_t a, std::size_t b) { return boxes[a].center.norm() > boxes[b].center.norm(); });
  std::vector<bool> used(boxes.size(), false);
  for (std::size_t seed : candidates) {
    if (used[seed]) continue;
    std::vector<std::size_t> ring;
    for (std::size_t other : candidates) {
      if (std::abs(boxes[other].center.norm() - boxes[seed].center.norm()) <= kRadiusTolerance &&
          std::abs(as_segment(boxes[other]).length - as_segment(boxes[seed]).length) <= kLengthTolerance) {
        ring.push_back(other);
      }
    }
    for (std::size_t i : ring) used[i] = true;
    if (auto polygon = try_polygon(boxes, ring)) return polygon;
  }
  return try_rectangle(boxes, candidates);
}

std::vector<bool> match_walls(const std::vector<BoxEntity>& boxes, const ArenaShape& shape) {
  std::vector<bool> flags(boxes.size(), false);
  for (const Wall& wall : walls(shape)) {
    for (std::size_t i = 0; i < boxes.size(); ++i) {
      if (flags[i] || (boxes[i].center - wall.footprint.center).norm() >= 0.002) continue;
      // The box's extent along the wall, whichever of its sides is the longer: a wall may be
      // thicker than it is long, and the box then reads as a segment across it.
      const double yaw_from_normal = degrees_to_radians(boxes[i].yaw_deg) - wall.normal_angle;
      const bool x_along_normal = std::abs(std::sin(yaw_from_normal)) < 0.01;
      const bool y_along_normal = std::abs(std::cos(yaw_from_normal)) < 0.01;
      const double length = x_along_normal ? boxes[i].size_y : y_along_normal ? boxes[i].size_x : -1;
      if (std::abs(length - wall.footprint.height) < 0.002) {
        flags[i] = true;
        break;
      }
    }
  }
  return flags;
}

}  // namespace sms
