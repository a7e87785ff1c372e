#include "core/control/behaviours.hpp"

#include <algorithm>
#include <cmath>

namespace sms::control {

WheelSpeeds wheels_toward(const Vec2& direction) {
  const double length = direction.norm();
  if (length < 0.1) return {kMaxSpeedCm, kMaxSpeedCm};
  // The angle theta of the direction is in (0, pi) exactly when y > 0; cos(theta) = x / length.
  double left = 1, right = 1;
  if (direction.y() > 0) left = direction.x() / length;
  else right = direction.x() / length;
  const double scale = kMaxSpeedCm / std::max(std::abs(left), std::abs(right));
  return {left * scale, right * scale};
}

BehaviourModule::BehaviourModule(Behaviour behaviour, double parameter) : behaviour_(behaviour), parameter_(parameter) {
  if (behaviour_ == Behaviour::Attraction || behaviour_ == Behaviour::Repulsion) parameter_ = std::floor(parameter_);
}

void BehaviourModule::reset() {
  turning_ = false;
  turn_ticks_left_ = 0;
}

WheelSpeeds BehaviourModule::step(const RobotView& view, Rng& rng) {
  const auto proximity = [&view] { return view.proximity().vector(); };
  switch (behaviour_) {
    case Behaviour::Exploration: return explore(view, rng);
    case Behaviour::Stop: return {0, 0};
    case Behaviour::Phototaxis: return wheels_toward(view.light().vector() - 5 * proximity());
    case Behaviour::AntiPhototaxis: return wheels_toward(-view.light().vector() - 5 * proximity());
    case Behaviour::Attraction: return wheels_toward(view.attraction(parameter_) - 6 * proximity());
    case Behaviour::Repulsion: return wheels_toward(-parameter_ * view.attraction(parameter_) - 5 * proximity());
  }
  return {0, 0};
}

// Straight ahead until something is in front, then on the spot for a random number of ticks
// (at least one) away from it. As in the reference, the tick that sees the obstacle still
// drives straight; the turning starts on the next one.
WheelSpeeds BehaviourModule::explore(const RobotView& view, Rng& rng) {
  if (turning_) {
    const WheelSpeeds turn = turn_left_ ? WheelSpeeds{-kMaxSpeedCm, kMaxSpeedCm} : WheelSpeeds{kMaxSpeedCm, -kMaxSpeedCm};
    if (--turn_ticks_left_ <= 0) turning_ = false;
    return turn;
  }
  const PolarReading p = view.proximity();
  if (p.value >= 0.1 && p.angle >= -kPi / 2 && p.angle <= kPi / 2) {
    const auto rwm = static_cast<std::uint64_t>(std::max(1.0, parameter_));
    turn_ticks_left_ = std::max<int>(1, static_cast<int>(rng.below(rwm)));
    turn_left_ = p.angle < 0;
    turning_ = true;
  }
  return {kMaxSpeedCm, kMaxSpeedCm};
}

}  // namespace sms::control
