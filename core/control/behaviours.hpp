#pragma once
// The six AutoMoDe-Chocolate behaviour modules (robot-and-controllers.md section 5.2).
#include "core/control/pfsm_description.hpp"
#include "core/control/robot_view.hpp"
#include "core/random/rng.hpp"

namespace sms::control {

inline constexpr double kMaxSpeedCm = 12.0;

// Wheel speeds that steer toward a direction vector, full speed on the outer wheel; a vector
// shorter than 0.1 means straight ahead.
WheelSpeeds wheels_toward(const Vec2& direction);

class BehaviourModule {
 public:
  // `parameter` is rwm, att or rep as the --fsm-config gives it (att and rep are truncated to
  // whole numbers here, as the reference stores them).
  BehaviourModule(Behaviour behaviour, double parameter);

  void reset();
  WheelSpeeds step(const RobotView& view, Rng& rng);
  Behaviour behaviour() const { return behaviour_; }

 private:
  WheelSpeeds explore(const RobotView& view, Rng& rng);

  Behaviour behaviour_;
  double parameter_;
  int turn_ticks_left_ = 0;
  bool turning_ = false;
  bool turn_left_ = false;
};

}  // namespace sms::control
