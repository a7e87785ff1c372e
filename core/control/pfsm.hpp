#pragma once
// The AutoMoDe-Chocolate probabilistic finite state machine as a running controller
// (robot-and-controllers.md section 5.1).
#include <vector>

#include "core/control/behaviours.hpp"
#include "core/control/controller.hpp"
#include "core/control/pfsm_description.hpp"

namespace sms::control {

class Pfsm final : public Controller {
 public:
  explicit Pfsm(const PfsmDescription& description);

  WheelSpeeds step(const SensorReadings& readings, Rng& rng) override;
  // The state whose behaviour drove the last tick (on a transition tick, the one left).
  int active_state() const override { return ran_; }
  int fired_transition() const override { return fired_; }

 private:
  // Shuffles the current state's transitions and returns the index of the first that holds,
  // or -1.
  int first_holding_transition(Rng& rng);

  const PfsmDescription& description_;
  std::vector<BehaviourModule> behaviours_;
  std::vector<int> order_;
  RobotView view_;
  int current_ = 0;
  int ran_ = 0;
  int fired_ = -1;
  bool entering_ = true;
};

class PfsmFactory final : public ControllerFactory {
 public:
  explicit PfsmFactory(PfsmDescription description);
  std::unique_ptr<Controller> make() const override;
  SensorNeeds needs() const override;
  const PfsmDescription& description() const { return description_; }

 private:
  PfsmDescription description_;
};

}  // namespace sms::control
