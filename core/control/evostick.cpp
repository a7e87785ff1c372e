#include "core/control/evostick.hpp"

#include <cmath>
#include <sstream>

#include "core/formats/number_text.hpp"

namespace sms::control {

std::array<double, kEvostickInputs> evostick_inputs(const RobotView& view) {
  std::array<double, kEvostickInputs> in{};
  const SensorReadings& raw = view.raw();
  std::size_t k = 0;
  for (double v : raw.proximity) in[k++] = v;
  for (double v : raw.light) in[k++] = v;
  for (double v : raw.ground) in[k++] = v;
  in[k++] = 1 - 2 / (1 + std::exp(static_cast<double>(view.neighbours())));
  Vec2 attraction = view.attraction(1.0);
  const double length = attraction.norm();
  if (length > 0) attraction *= (2 / (1 + std::exp(-length)) - 1) / length;
  for (double degrees : {45.0, 135.0, 225.0, 315.0}) in[k++] = std::max(0.0, attraction.dot(unit_vector(degrees_to_radians(degrees))));
  in[k++] = 1;
  return in;
}

WheelSpeeds evostick_outputs(const EvostickWeights& weights, const std::array<double, kEvostickInputs>& inputs) {
  std::array<double, 2> wheel{};
  for (std::size_t o = 0; o < 2; ++o) {
    double x = 0;
    for (std::size_t i = 0; i < inputs.size(); ++i) x += weights[o * kEvostickInputs + i] * inputs[i];
    const double y = 1 / (1 + std::exp(-4.924273 * x));
    wheel[o] = -12 + 24 * y;
  }
  return {wheel[0], wheel[1]};
}

WheelSpeeds Evostick::step(const SensorReadings& readings, Rng&) {
  view_.update(readings);
  return evostick_outputs(weights_, evostick_inputs(view_));
}

EvostickParse parse_evostick_weights(const std::string& text) {
  std::string normalised = text;
  for (char& c : normalised) c = c == ',' ? ' ' : c;
  std::istringstream in(normalised);
  EvostickWeights weights{};
  std::string token;
  int count = 0;
  while (in >> token) {
    const auto v = parse_number(token);
    if (!v) return {std::nullopt, "weight " + std::to_string(count + 1) + " '" + token + "' is not a number"};
    if (std::abs(*v) > kEvostickWeightLimit)
      return {std::nullopt, "weight " + std::to_string(count + 1) + " is " + token + ", outside [-5, 5]"};
    if (count == kEvostickWeights) return {std::nullopt, "more than 50 weights"};
    weights[static_cast<std::size_t>(count++)] = *v;
  }
  if (count != kEvostickWeights) return {std::nullopt, "50 weights are needed, not " + std::to_string(count)};
  return {weights, {}};
}

std::string write_evostick_weights(const EvostickWeights& weights) {
  std::string out;
  for (double w : weights) out += (out.empty() ? "" : " ") + format_number(w);
  return out;
}

}  // namespace sms::control
