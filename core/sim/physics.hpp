#pragma once
// The state half of the simulator: Box2D bodies for one run. A fresh world per run costs
// microseconds and makes every run independent of the ones before it (Box2D's broad phase
// keeps history that would otherwise leak from run to run).
#include <array>
#include <memory>
#include <vector>

#include "core/sim/placement.hpp"
#include "core/sim/static_scene.hpp"

class b2World;
class b2Body;
class b2MotorJoint;

namespace sms::sim {

class StartOverlaps;

class PhysicsWorld {
 public:
  PhysicsWorld(const StaticScene& scene, const std::vector<Pose>& start);
  ~PhysicsWorld();
  PhysicsWorld(const PhysicsWorld&) = delete;
  PhysicsWorld& operator=(const PhysicsWorld&) = delete;

  // Wheel speeds in m/s for every robot; held for the whole control step.
  void set_wheels(std::size_t robot, double left, double right);
  // Advances one control step of `dt` seconds in `substeps` physics steps.
  void advance(double dt, int substeps);
  Pose pose(std::size_t robot) const;
  Vec2 facing(std::size_t robot) const;  // unit vector of the heading, without trigonometry
  std::size_t robots() const { return bodies_.size(); }

 private:
  void apply_wheels(float h);

  std::unique_ptr<StartOverlaps> overlaps_;  // before world_: the world, destroyed first, may still call it
  std::unique_ptr<b2World> world_;
  std::vector<b2Body*> bodies_;
  std::vector<b2MotorJoint*> servos_;
  std::vector<std::array<double, 2>> wheels_;
};

}  // namespace sms::sim
