#include "core/sim/trip_counter.hpp"

namespace sms::sim {

TripCounter::TripCounter(const Arena& arena, std::size_t robots) {
  for (const FlowRoute& r : demonstrated_routes(arena))
    routes_.push_back({region_areas(arena, r.from), region_areas(arena, r.to), std::vector<char>(robots, 0), std::vector<char>(robots, 0), 0});
}

void TripCounter::observe(const std::vector<Vec2>& positions) {
  for (Route& route : routes_) {
    for (std::size_t i = 0; i < positions.size() && i < route.armed.size(); ++i) {
      const bool in_to = in_region(route.to, positions[i]);
      // Entering the destination ends a trip begun in the origin; standing in it does not.
      if (in_to && !route.in_to[i] && route.armed[i]) {
        ++route.trips;
        route.armed[i] = 0;
      }
      route.in_to[i] = in_to;
      if (in_region(route.from, positions[i])) route.armed[i] = 1;
    }
  }
}

std::vector<int> TripCounter::trips() const {
  std::vector<int> out;
  for (const Route& r : routes_) out.push_back(r.trips);
  return out;
}

}  // namespace sms::sim
