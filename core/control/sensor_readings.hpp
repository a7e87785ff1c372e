#pragma once
// What one robot's sensors report in one tick (robot-and-controllers.md section 3), before
// any controller-side processing.
#include <array>
#include <cstdint>
#include <vector>

#include "core/geometry/vec2.hpp"

namespace sms::control {

struct RabMessage {
  std::uint32_t sender = 0;
  double range_cm = 0;  // centre distance in cm minus 7 (two body radii)
  Vec2 direction{1, 0};  // towards the sender in the receiver's frame (x ahead, y to the left): the bearing as a unit vector
};

struct SensorReadings {
  std::array<double, 8> proximity{};
  std::array<double, 8> light{};
  std::array<double, 3> ground{};  // left, centre, right
  std::vector<RabMessage> messages;
};

// Which sensors a controller reads; the simulator skips the others (they draw noise only).
struct SensorNeeds {
  bool light = true;
  bool ground = true;
  bool range_and_bearing = true;
};

struct WheelSpeeds {
  double left = 0;   // cm/s
  double right = 0;  // cm/s
};

}  // namespace sms::control
