#pragma once
// The EvoStick controller (robot-and-controllers.md section 6): a perceptron from 25 inputs
// to the two wheel speeds, no hidden layer.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "core/control/controller.hpp"
#include "core/control/robot_view.hpp"

namespace sms::control {

inline constexpr int kEvostickInputs = 25;
inline constexpr int kEvostickOutputs = 2;
inline constexpr int kEvostickWeights = kEvostickInputs * kEvostickOutputs;
inline constexpr double kEvostickWeightLimit = 5.0;

// Weights: left wheel first (inputs 0..24), then the right wheel. Inputs in order: 8
// proximity, 8 light, 3 ground, the squashed neighbour count, 4 attraction projections, bias.
using EvostickWeights = std::array<double, kEvostickWeights>;

std::array<double, kEvostickInputs> evostick_inputs(const RobotView& view);
WheelSpeeds evostick_outputs(const EvostickWeights& weights, const std::array<double, kEvostickInputs>& inputs);

// Reads 50 numbers separated by spaces or commas; an error message names the bad one.
struct EvostickParse {
  std::optional<EvostickWeights> weights;
  std::string error;
};
EvostickParse parse_evostick_weights(const std::string& text);
std::string write_evostick_weights(const EvostickWeights& weights);

class Evostick final : public Controller {
 public:
  explicit Evostick(const EvostickWeights& weights) : weights_(weights) {}
  WheelSpeeds step(const SensorReadings& readings, Rng& rng) override;

 private:
  const EvostickWeights& weights_;
  RobotView view_;
};

class EvostickFactory final : public ControllerFactory {
 public:
  explicit EvostickFactory(const EvostickWeights& weights) : weights_(weights) {}
  std::unique_ptr<Controller> make() const override { return std::make_unique<Evostick>(weights_); }

 private:
  EvostickWeights weights_;
};

}  // namespace sms::control
