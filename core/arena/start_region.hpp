#pragma once
// Where robots may start: the union of the spawn areas (or, with none, the reference missions'
// disc of radius 1.2 m), clipped to places where a robot fits between the walls and clear of
// every obstacle.
#include <vector>

#include "core/arena/arena.hpp"
#include "core/geometry/convex_polygon.hpp"

namespace sms {

inline constexpr double kDefaultStartRadius = 1.2;

class StartRegion {
 public:
  explicit StartRegion(const Arena& arena);  // keeps a reference: the arena must outlive it

  bool contains(const Vec2& p) const;
  // A disc of the given radius at p fits inside the walls and touches no obstacle.
  bool robot_fits(const Vec2& p, double radius) const;
  // Area (m^2) of the region where a robot centre may be, measured on a grid of `cell` (1 cm:
  // about 1% on a region of 0.1 m^2; coarser past 5 m).
  double area(double cell = 0.01) const;
  // How many robots random sequential placement can be expected to fit there: half the
  // (body-dilated) area over one robot's footprint, since random packing of discs jams near
  // 55% coverage.
  int capacity(double cell = 0.01) const;

 private:
  // The floor as half-planes normal . p <= offset (unit outward normals): a disc of radius r
  // fits inside the convex floor exactly when normal . p <= offset - r for every wall, which
  // is a dozen dot products instead of a dozen point-to-segment distances.
  struct WallPlane {
    Vec2 normal;
    double offset = 0;
  };
  bool inside_walls(const Vec2& p, double radius) const;

  const Arena& arena_;
  std::vector<WallPlane> walls_;
};

}  // namespace sms
