#pragma once
// End-time coverage objectives measured on fixed sample points: CFA and SPC. The points are
// drawn once per objective from a constant seed, so every run of a design is judged on the
// same points and a score is a pure function of the final positions.
#include <vector>

#include "core/geometry/circle.hpp"
#include "core/geometry/convex_polygon.hpp"
#include "core/missions/objective.hpp"

namespace sms::missions {

// Mean distance from each sample point to the closest of the robots, or `none` without robots.
double mean_closest_distance(const std::vector<Vec2>& points, const std::vector<Vec2>& robots, double none);

// CFA: E = mean distance from points uniform over the floor to the closest robot that is not
// on a forbidden (black) patch; score max(0, (2.5 - E) * 100).
class CoverageWithForbiddenAreas final : public Objective {
 public:
  CoverageWithForbiddenAreas(const ConvexPolygon& floor, std::vector<Area> forbidden, int samples = 10000);
  ObjectiveScore finish(const std::vector<Vec2>& positions) override;

 private:
  std::vector<Vec2> points_;
  std::vector<Area> forbidden_;
};

// SPC: E[d_area]/0.08 + E[d_perimeter]/0.06, to minimise. The area is a white patch, the
// perimeter the circle of a black disc; a robot is "on the perimeter" within 0.04 m of it.
class SurfaceAndPerimeterCoverage final : public Objective {
 public:
  SurfaceAndPerimeterCoverage(Area surface, Circle perimeter, int samples = 1000);
  ObjectiveScore finish(const std::vector<Vec2>& positions) override;

 private:
  Area surface_;
  Circle perimeter_;
  std::vector<Vec2> surface_points_, perimeter_points_;
};

}  // namespace sms::missions
