#pragma once
// The six AutoMoDe-Chocolate condition modules (robot-and-controllers.md section 5.3).
#include "core/control/pfsm_description.hpp"
#include "core/control/robot_view.hpp"
#include "core/random/rng.hpp"

namespace sms::control {

// Probability that the neighbour-count condition holds with n neighbours (xi whole, as the
// reference stores it).
double neighbour_count_probability(int neighbours, double xi, double eta);

// Evaluates the transition's condition this tick (drawing its random number from `rng`).
bool condition_holds(const TransitionDescription& transition, const RobotView& view, Rng& rng);

}  // namespace sms::control
