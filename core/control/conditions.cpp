#include "core/control/conditions.hpp"

#include <cmath>

namespace sms::control {

double neighbour_count_probability(int neighbours, double xi, double eta) {
  return 1.0 / (1.0 + std::exp(eta * (std::floor(xi) - neighbours)));
}

bool condition_holds(const TransitionDescription& t, const RobotView& view, Rng& rng) {
  const double ground = view.ground();
  switch (t.condition) {
    case Condition::BlackFloor: return ground <= 0.1 && rng.bernoulli(t.p);
    case Condition::GreyFloor: return ground > 0.1 && ground < 0.95 && rng.bernoulli(t.p);
    case Condition::WhiteFloor: return ground >= 0.95 && rng.bernoulli(t.p);
    case Condition::NeighbourCount:
      return rng.bernoulli(neighbour_count_probability(view.neighbours(), t.p, t.w.value_or(0)));
    case Condition::InvertedNeighbourCount:
      return rng.bernoulli(1 - neighbour_count_probability(view.neighbours(), t.p, t.w.value_or(0)));
    case Condition::FixedProbability: return rng.bernoulli(t.p);
  }
  return false;
}

}  // namespace sms::control
