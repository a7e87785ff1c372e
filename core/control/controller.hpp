#pragma once
// The interface between the simulator and whatever drives a robot (PFSM, perceptron).
#include <memory>

#include "core/control/sensor_readings.hpp"
#include "core/random/rng.hpp"

namespace sms::control {

class Controller {
 public:
  virtual ~Controller() = default;
  // One control step: this tick's readings in, wheel speeds out. Randomness only from `rng`.
  virtual WheelSpeeds step(const SensorReadings& readings, Rng& rng) = 0;
  // The PFSM state that ran this tick, or -1 for controllers without states.
  virtual int active_state() const { return -1; }
  // Which of that state's transitions fired this tick (its index in the state's list), or -1.
  virtual int fired_transition() const { return -1; }
};

// Makes one fresh controller per robot for every run, so runs share no state.
class ControllerFactory {
 public:
  virtual ~ControllerFactory() = default;
  virtual std::unique_ptr<Controller> make() const = 0;
  virtual SensorNeeds needs() const { return {}; }
};

}  // namespace sms::control
