#include "core/missions/coverage_objectives.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/arena/arena_queries.hpp"
#include "core/random/rng.hpp"

namespace sms::missions {

namespace {

constexpr std::uint64_t kSampleSeed = 0x5a3b1e9d2c4f6071ULL;

std::vector<Vec2> uniform_points_in(const ConvexPolygon& polygon, int count) {
  Vec2 low = polygon.vertices.front(), high = low;
  for (const Vec2& v : polygon.vertices) {
    low = low.cwiseMin(v);
    high = high.cwiseMax(v);
  }
  Rng rng(kSampleSeed);
  std::vector<Vec2> points;
  while (static_cast<int>(points.size()) < count) {
    const Vec2 p{rng.uniform(low.x(), high.x()), rng.uniform(low.y(), high.y())};
    if (contains(polygon, p)) points.push_back(p);
  }
  return points;
}

std::vector<Vec2> uniform_points_in(const Area& area, int count) {
  Rng rng(kSampleSeed);
  std::vector<Vec2> points;
  const OrientedRect box = std::holds_alternative<Quad>(area) ? to_rect(std::get<Quad>(area))
                                                              : OrientedRect{center(area), std::get<Disk>(area).diameter,
                                                                             std::get<Disk>(area).diameter, 0};
  while (static_cast<int>(points.size()) < count) {
    const Vec2 local{rng.uniform(-box.width / 2, box.width / 2), rng.uniform(-box.height / 2, box.height / 2)};
    const Vec2 p = box.center + rotated(local, box.angle);
    if (contains(area, p)) points.push_back(p);
  }
  return points;
}

std::vector<Vec2> uniform_points_on(const Circle& circle, int count) {
  Rng rng(kSampleSeed);
  std::vector<Vec2> points;
  for (int i = 0; i < count; ++i) points.push_back(circle.center + circle.radius * unit_vector(2 * kPi * rng.uniform()));
  return points;
}

}  // namespace

double mean_closest_distance(const std::vector<Vec2>& points, const std::vector<Vec2>& robots, double none) {
  if (robots.empty() || points.empty()) return none;
  double sum = 0;
  for (const Vec2& p : points) {
    double best = std::numeric_limits<double>::infinity();
    for (const Vec2& r : robots) best = std::min(best, (r - p).squaredNorm());
    sum += std::sqrt(best);
  }
  return sum / static_cast<double>(points.size());
}

CoverageWithForbiddenAreas::CoverageWithForbiddenAreas(const ConvexPolygon& floor, std::vector<Area> forbidden, int samples)
    : points_(uniform_points_in(floor, samples)), forbidden_(std::move(forbidden)) {}

ObjectiveScore CoverageWithForbiddenAreas::finish(const std::vector<Vec2>& positions) {
  std::vector<Vec2> allowed;
  for (const Vec2& p : positions) {
    if (std::none_of(forbidden_.begin(), forbidden_.end(), [&](const Area& a) { return contains(a, p); })) allowed.push_back(p);
  }
  const double expected = mean_closest_distance(points_, allowed, 2.5);
  return {std::max(0.0, (2.5 - expected) * 100), {{"expected_distance", expected}}};
}

SurfaceAndPerimeterCoverage::SurfaceAndPerimeterCoverage(Area surface, Circle perimeter, int samples)
    : surface_(std::move(surface)),
      perimeter_(perimeter),
      surface_points_(uniform_points_in(surface_, samples)),
      perimeter_points_(uniform_points_on(perimeter_, samples)) {}

ObjectiveScore SurfaceAndPerimeterCoverage::finish(const std::vector<Vec2>& positions) {
  std::vector<Vec2> on_surface, on_perimeter;
  for (const Vec2& p : positions) {
    if (contains(surface_, p)) on_surface.push_back(p);
    if (std::abs((p - perimeter_.center).norm() - perimeter_.radius) <= 0.04) on_perimeter.push_back(p);
  }
  const double d_area = mean_closest_distance(surface_points_, on_surface, 0.85);
  const double d_perimeter = mean_closest_distance(perimeter_points_, on_perimeter, 0.6);
  return {d_area / 0.08 + d_perimeter / 0.06, {{"expected_distance_area", d_area}, {"expected_distance_perimeter", d_perimeter}}};
}

}  // namespace sms::missions
