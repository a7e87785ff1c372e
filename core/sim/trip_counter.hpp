#pragma once
// Counts a run's trips on the arena's demonstrated flow routes (core/arena/flows.hpp): a trip
// is a robot that was in the route's first region and then enters its second.
#include <vector>

#include "core/arena/flows.hpp"

namespace sms::sim {

class TripCounter {
 public:
  TripCounter(const Arena& arena, std::size_t robots);
  // The swarm after placement, then after every tick.
  void observe(const std::vector<Vec2>& positions);
  // Per route, in demonstrated_routes' order.
  std::vector<int> trips() const;
  bool empty() const { return routes_.empty(); }

 private:
  struct Route {
    std::vector<Area> from, to;
    std::vector<char> armed;    // per robot: in `from` since its last trip
    std::vector<char> in_to;    // per robot: in `to` at the last observation
    int trips = 0;
  };
  std::vector<Route> routes_;
};

}  // namespace sms::sim
