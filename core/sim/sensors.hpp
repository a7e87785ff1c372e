#pragma once
// Every sensor of the e-puck reference model (robot-and-controllers.md section 3), with its
// noise, for the whole swarm in one tick.
#include <vector>

#include "core/control/sensor_readings.hpp"
#include "core/geometry/segment.hpp"
#include "core/random/rng.hpp"
#include "core/sim/compiled_arena.hpp"
#include "core/sim/robot_grid.hpp"

namespace sms::sim {

struct SwarmPoses {
  std::vector<Vec2> positions;
  std::vector<double> headings;  // radians
  std::vector<Vec2> facings;     // unit vectors of the headings
};

class SwarmSensing {
 public:
  explicit SwarmSensing(const CompiledArena& arena) : arena_(arena) {}

  // Fills one SensorReadings per robot. Sensors a controller does not need are left at zero
  // (no noise drawn), so skipping them changes no distribution.
  void sense(const SwarmPoses& swarm, const control::SensorNeeds& needs, Rng& rng, std::vector<control::SensorReadings>& out);

 private:
  void proximity(const SwarmPoses& swarm, std::size_t i, Rng& rng, std::array<double, 8>& out);
  void light(const SwarmPoses& swarm, std::size_t i, Rng& rng, std::array<double, 8>& out) const;
  void ground(const SwarmPoses& swarm, std::size_t i, Rng& rng, std::array<double, 3>& out) const;
  void range_and_bearing(const SwarmPoses& swarm, Rng& rng, std::vector<control::SensorReadings>& out);
  // The candidates j > i within range of i, in the candidates' order, into partners_.
  void partners_of(const SwarmPoses& swarm, std::size_t i, const std::vector<std::uint32_t>& candidates);
  // The robots that may stand in a line of sight from the robots about to be looked at (at
  // least all those within range plus a radius of them), as arrays of coordinates.
  void load_blockers(const SwarmPoses& swarm, const std::vector<std::uint32_t>& candidates);
  // Whether a loaded robot other than i and j, or an obstacle, blocks the line of sight from i to j.
  bool rab_blocked(const SwarmPoses& swarm, std::size_t i, std::size_t j) const;
  bool blocker_on_line(std::size_t k, const Segment& line, std::size_t i, std::size_t j) const;

  const CompiledArena& arena_;
  RobotGrid grid_{0.35};
  std::vector<std::uint32_t> near_;
  std::vector<std::uint32_t> partners_;
  std::vector<double> blocker_x_, blocker_y_;
  std::vector<std::uint32_t> blocker_id_;
};

// Angle wrapped to (-pi, pi].
double wrap_angle(double a);

}  // namespace sms::sim
